#include "plugin/screen_split.hpp"

#include <algorithm>

namespace antumbra::plugin {

// The marked depth, 1, lies behind the full pass's triangle (window depth 0.5 at z = 0
// under the start state's depth range, or 0 with a zero-to-one clip control), the decided
// one, 0, in front of it: a LESS test passes exactly the marked pixels either way.
const char* const kGlslScreenSplit = R"(
void mark_full_shading(bool full) { gl_FragDepth = full ? 1.0 : 0.0; }
)";

bool ScreenSplit::begin_sort(const GladGLContext& gl, const antumbra_plugin_frame& frame) {
    // The pass's target is what the caller bound: colour 0 of its draw framebuffer, which
    // must be one level of a plain (unlayered) texture drawn through draw buffer 0.
    GLint bound = 0, type = 0, texture = 0, level = 0, layered = 0, draw_buffer = 0;
    gl.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &bound);
    if (bound == 0) return false;
    gl.GetIntegerv(GL_DRAW_BUFFER0, &draw_buffer);
    if (draw_buffer != GL_COLOR_ATTACHMENT0) return false;
    const GLuint fbo = GLuint(bound);
    gl.GetNamedFramebufferAttachmentParameteriv(fbo, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    if (type != GL_TEXTURE) return false;
    gl.GetNamedFramebufferAttachmentParameteriv(fbo, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &texture);
    gl.GetNamedFramebufferAttachmentParameteriv(fbo, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL, &level);
    gl.GetNamedFramebufferAttachmentParameteriv(fbo, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_LAYERED, &layered);
    if (layered) return false;

    const int32_t* vp = frame.viewport;
    const int width = std::max(width_, int(vp[0] + vp[2])), height = std::max(height_, int(vp[1] + vp[3]));
    if (!fbo_) fbo_ = gl::make_framebuffer(gl);
    if (!depth_ || width != width_ || height != height_) {
        depth_ = gl::make_renderbuffer(gl);
        gl.NamedRenderbufferStorage(depth_.get(), GL_DEPTH_COMPONENT16, width, height);
        gl.NamedFramebufferRenderbuffer(fbo_.get(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.get());
        width_ = width;
        height_ = height;
    }
    gl.NamedFramebufferTexture(fbo_.get(), GL_COLOR_ATTACHMENT0, GLuint(texture), level);
    gl.NamedFramebufferDrawBuffer(fbo_.get(), GL_COLOR_ATTACHMENT0);
    if (gl.CheckNamedFramebufferStatus(fbo_.get(), GL_DRAW_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        gl.NamedFramebufferTexture(fbo_.get(), GL_COLOR_ATTACHMENT0, 0, 0);
        return false;
    }
    previous_fbo_ = bound;
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_.get());
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_ALWAYS);
    gl.DepthMask(GL_TRUE);
    return true;
}

void ScreenSplit::begin_full(const GladGLContext& gl) const {
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_FALSE);
}

void ScreenSplit::end(const GladGLContext& gl) const {
    gl.Disable(GL_DEPTH_TEST);
    gl.DepthMask(GL_TRUE);
    gl.DepthFunc(GL_LESS);
    // Nothing of the host's stays attached between calls.
    gl.NamedFramebufferTexture(fbo_.get(), GL_COLOR_ATTACHMENT0, 0, 0);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(previous_fbo_));
}

}  // namespace antumbra::plugin
