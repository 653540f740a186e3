#include "core/skipped_output.hpp"

#include "gl/objects.hpp"
#include "gl/state.hpp"

namespace antumbra::core {

antumbra_status write_visibility_one(antumbra_context& ctx, const antumbra_frame_desc& frame, const char* function) {
    const GladGLContext& gl = ctx.gl;
    gl::StateScope scope;
    scope.texture_units = 0;
    scope.image_units = 0;
    scope.buffer_slots = 0;
    scope.draw_buffers = 1;
    const gl::StateSnapshot host = gl::StateSnapshot::capture(gl, scope);
    gl::set_default_render_state(gl);  // no scissor of the host's, no rasterizer discard
    antumbra_status status = ANTUMBRA_OK;
    {
        gl::Framebuffer fbo = gl::make_framebuffer(gl);
        gl.NamedFramebufferTexture(fbo.get(), GL_COLOR_ATTACHMENT0, frame.output_texture, 0);
        gl.NamedFramebufferDrawBuffer(fbo.get(), GL_COLOR_ATTACHMENT0);
        if (gl.CheckNamedFramebufferStatus(fbo.get(), GL_DRAW_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            status = ctx.fail(ANTUMBRA_ERROR_GL, std::string(function) + ": frame->output_texture " +
                                                     std::to_string(frame.output_texture) +
                                                     " cannot be a framebuffer colour attachment");
        } else {
            gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo.get());
            gl.Disable(GL_FRAMEBUFFER_SRGB);
            gl.ColorMaski(0, GL_TRUE, GL_FALSE, GL_FALSE, GL_FALSE);  // red only: the contract
            gl.Enable(GL_SCISSOR_TEST);
            gl.Scissor(frame.viewport[0], frame.viewport[1], frame.viewport[2], frame.viewport[3]);
            const GLfloat one[4] = {1.0f, 1.0f, 1.0f, 1.0f};
            gl.ClearBufferfv(GL_COLOR, 0, one);
        }
    }
    host.restore(gl);
    return status;
}

}  // namespace antumbra::core
