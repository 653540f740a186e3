#include "gl/targets.hpp"

#include <cstdio>

namespace antumbra::gl {

namespace {
void fill_format(const GladGLContext& gl, GLenum target, ImageInfo& info) {
    GLint renderable = GL_NONE;
    gl.GetInternalformativ(target, info.internal_format, GL_COLOR_RENDERABLE, 1, &renderable);
    info.color_renderable = renderable == GL_TRUE;
}
}  // namespace

ImageInfo describe_texture(const GladGLContext& gl, GLuint name) {
    ImageInfo info;
    // glIsTexture is false for names never bound or created; asking a DSA query about such a
    // name would raise GL_INVALID_OPERATION in the host's context, so check first.
    if (name == 0 || !gl.IsTexture(name)) return info;
    info.exists = true;
    GLint v = 0;
    gl.GetTextureParameteriv(name, GL_TEXTURE_TARGET, &v);
    info.target = static_cast<GLenum>(v);
    if (info.target != GL_TEXTURE_2D) return info;  // only 2D level 0 is described further
    gl.GetTextureLevelParameteriv(name, 0, GL_TEXTURE_WIDTH, &info.width);
    gl.GetTextureLevelParameteriv(name, 0, GL_TEXTURE_HEIGHT, &info.height);
    gl.GetTextureLevelParameteriv(name, 0, GL_TEXTURE_INTERNAL_FORMAT, &v);
    info.internal_format = static_cast<GLenum>(v);
    gl.GetTextureLevelParameteriv(name, 0, GL_TEXTURE_DEPTH_SIZE, &info.depth_bits);
    gl.GetTextureLevelParameteriv(name, 0, GL_TEXTURE_STENCIL_SIZE, &info.stencil_bits);
    fill_format(gl, GL_TEXTURE_2D, info);
    return info;
}

ImageInfo describe_renderbuffer(const GladGLContext& gl, GLuint name) {
    ImageInfo info;
    if (name == 0 || !gl.IsRenderbuffer(name)) return info;
    info.exists = true;
    info.target = GL_RENDERBUFFER;
    GLint v = 0;
    gl.GetNamedRenderbufferParameteriv(name, GL_RENDERBUFFER_WIDTH, &info.width);
    gl.GetNamedRenderbufferParameteriv(name, GL_RENDERBUFFER_HEIGHT, &info.height);
    gl.GetNamedRenderbufferParameteriv(name, GL_RENDERBUFFER_INTERNAL_FORMAT, &v);
    info.internal_format = static_cast<GLenum>(v);
    gl.GetNamedRenderbufferParameteriv(name, GL_RENDERBUFFER_DEPTH_SIZE, &info.depth_bits);
    gl.GetNamedRenderbufferParameteriv(name, GL_RENDERBUFFER_STENCIL_SIZE, &info.stencil_bits);
    fill_format(gl, GL_RENDERBUFFER, info);
    return info;
}

std::string format_name(GLenum f) {
    switch (f) {
#define N(x) case x: return #x;
    N(GL_DEPTH_COMPONENT16) N(GL_DEPTH_COMPONENT24) N(GL_DEPTH_COMPONENT32)
    N(GL_DEPTH_COMPONENT32F) N(GL_DEPTH24_STENCIL8) N(GL_DEPTH32F_STENCIL8) N(GL_STENCIL_INDEX8)
    N(GL_R8) N(GL_R16) N(GL_R16F) N(GL_R32F) N(GL_RG8) N(GL_RG16F) N(GL_RG32F) N(GL_RGB8)
    N(GL_RGBA8) N(GL_RGBA16F) N(GL_RGBA32F) N(GL_R32UI) N(GL_RG32UI) N(GL_RGB10_A2)
    N(GL_SRGB8_ALPHA8) N(GL_R11F_G11F_B10F)
#undef N
    default: {
        char buf[16];
        std::snprintf(buf, sizeof buf, "0x%04X", f);
        return buf;
    }
    }
}

}  // namespace antumbra::gl
