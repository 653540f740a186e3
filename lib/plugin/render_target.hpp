// A colour target a plugin owns (a 2D texture of any colour-renderable format, with an
// optional depth attachment of its own), sized on demand: the intermediate images of
// multi-pass screen techniques (SSAO's occlusion and blur images, the second depth layer).
#pragma once

#include "gl/objects.hpp"

#include <cstdint>

namespace antumbra::plugin {

class RenderTarget {
public:
    // Makes the texture (and, with `with_depth`, a GL_DEPTH_COMPONENT32F renderbuffer)
    // when the size or format differ from the last call; keeps it otherwise. False when
    // the framebuffer is incomplete.
    bool ensure(const GladGLContext& gl, int width, int height, GLenum format, bool with_depth);

    // Binds the framebuffer for drawing with viewport 0 over the whole target and the
    // scissor test off.
    void bind(const GladGLContext& gl) const;

    GLuint texture() const { return texture_.get(); }
    GLuint framebuffer() const { return fbo_.get(); }
    int width() const { return width_; }
    int height() const { return height_; }
    // GPU memory the target holds (texture and depth), for antumbra_stats.
    uint64_t bytes() const;

private:
    gl::Texture texture_;
    gl::Renderbuffer depth_;
    gl::Framebuffer fbo_;
    int width_ = 0, height_ = 0;
    GLenum format_ = 0;
    bool with_depth_ = false;
};

}  // namespace antumbra::plugin
