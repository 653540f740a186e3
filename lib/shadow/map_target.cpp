#include "shadow/map_target.hpp"

namespace antumbra::shadow {

bool attach_depth_only(const GladGLContext& gl, GLuint fbo, GLuint texture) {
    gl.NamedFramebufferTexture(fbo, GL_DEPTH_ATTACHMENT, texture, 0);
    gl.NamedFramebufferDrawBuffer(fbo, GL_NONE);
    gl.NamedFramebufferReadBuffer(fbo, GL_NONE);
    return gl.CheckNamedFramebufferStatus(fbo, GL_DRAW_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
}

void begin_depth_pass(const GladGLContext& gl, GLuint fbo, int resolution, bool reversed, bool clear) {
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
    gl.ViewportIndexedf(0, 0.0f, 0.0f, float(resolution), float(resolution));
    gl.ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(reversed ? GL_GREATER : GL_LESS);
    gl.DepthMask(GL_TRUE);
    gl.Disablei(GL_SCISSOR_TEST, 0);
    if (!clear) return;
    const GLfloat far_depth = reversed ? 0.0f : 1.0f;
    gl.ClearNamedFramebufferfv(fbo, GL_DEPTH, 0, &far_depth);
}

gl::Sampler make_nearest_sampler(const GladGLContext& gl) {
    gl::Sampler sampler = gl::make_sampler(gl);
    for (const GLenum filter : {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER})
        gl.SamplerParameteri(sampler.get(), filter, GL_NEAREST);
    gl.SamplerParameteri(sampler.get(), GL_TEXTURE_COMPARE_MODE, GL_NONE);
    return sampler;
}

gl::Sampler make_compare_sampler(const GladGLContext& gl, GLenum func, GLenum wrap, float border) {
    gl::Sampler sampler = gl::make_sampler(gl);
    const GLuint s = sampler.get();
    gl.SamplerParameteri(s, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.SamplerParameteri(s, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.SamplerParameteri(s, GL_TEXTURE_WRAP_S, GLint(wrap));
    gl.SamplerParameteri(s, GL_TEXTURE_WRAP_T, GLint(wrap));
    const GLfloat colour[4] = {border, border, border, border};
    gl.SamplerParameterfv(s, GL_TEXTURE_BORDER_COLOR, colour);
    gl.SamplerParameteri(s, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    gl.SamplerParameteri(s, GL_TEXTURE_COMPARE_FUNC, GLint(func));
    return sampler;
}

}  // namespace antumbra::shadow
