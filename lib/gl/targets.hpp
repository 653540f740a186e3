// Describing host-owned GL images without binding them (direct state access queries only),
// so the library can check a host's targets and give a precise error before using them.
#pragma once

#include <glad/gl.h>

#include <string>

namespace antumbra::gl {

struct ImageInfo {
    bool exists = false;         // the name is a texture (or renderbuffer) object
    GLenum target = 0;           // GL_TEXTURE_2D, GL_RENDERBUFFER, ...
    int width = 0;
    int height = 0;
    GLenum internal_format = 0;
    int depth_bits = 0;
    int stencil_bits = 0;
    bool color_renderable = false;
};

ImageInfo describe_texture(const GladGLContext& gl, GLuint name);
ImageInfo describe_renderbuffer(const GladGLContext& gl, GLuint name);

// "GL_DEPTH24_STENCIL8" or "0x88F0".
std::string format_name(GLenum internal_format);

}  // namespace antumbra::gl
