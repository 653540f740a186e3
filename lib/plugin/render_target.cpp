#include "plugin/render_target.hpp"

namespace antumbra::plugin {

namespace {
uint64_t bytes_per_texel(GLenum format) {
    switch (format) {
    case GL_R8: return 1;
    case GL_R16F: case GL_RG8: return 2;
    case GL_R32F: case GL_RG16F: case GL_RGBA8: return 4;
    case GL_RG32F: case GL_RGBA16F: return 8;
    case GL_RGBA32F: return 16;
    default: return 4;
    }
}
}  // namespace

bool RenderTarget::ensure(const GladGLContext& gl, int width, int height, GLenum format, bool with_depth) {
    if (texture_ && width == width_ && height == height_ && format == format_ && with_depth == with_depth_)
        return true;
    texture_ = gl::make_texture(gl, GL_TEXTURE_2D);
    gl.TextureStorage2D(texture_.get(), 1, format, width, height);
    // Read with texelFetch only, but a complete texture needs non-mipmap filtering.
    gl.TextureParameteri(texture_.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TextureParameteri(texture_.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.TextureParameteri(texture_.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TextureParameteri(texture_.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    if (!fbo_) fbo_ = gl::make_framebuffer(gl);
    gl.NamedFramebufferTexture(fbo_.get(), GL_COLOR_ATTACHMENT0, texture_.get(), 0);
    gl.NamedFramebufferDrawBuffer(fbo_.get(), GL_COLOR_ATTACHMENT0);
    if (with_depth) {
        depth_ = gl::make_renderbuffer(gl);
        gl.NamedRenderbufferStorage(depth_.get(), GL_DEPTH_COMPONENT32F, width, height);
        gl.NamedFramebufferRenderbuffer(fbo_.get(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.get());
    } else {
        gl.NamedFramebufferRenderbuffer(fbo_.get(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, 0);
        depth_.reset();
    }
    width_ = width;
    height_ = height;
    format_ = format;
    with_depth_ = with_depth;
    return gl.CheckNamedFramebufferStatus(fbo_.get(), GL_DRAW_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
}

void RenderTarget::bind(const GladGLContext& gl) const {
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_.get());
    gl.ViewportIndexedf(0, 0.0f, 0.0f, float(width_), float(height_));
    gl.Disablei(GL_SCISSOR_TEST, 0);
}

uint64_t RenderTarget::bytes() const {
    if (!texture_) return 0;
    const uint64_t texels = uint64_t(width_) * uint64_t(height_);
    return texels * (bytes_per_texel(format_) + (with_depth_ ? 4 : 0));
}

}  // namespace antumbra::plugin
