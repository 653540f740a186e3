#include "core/skipped_output.hpp"

#include "gl/objects.hpp"
#include "gl/state.hpp"

namespace antumbra::core {

antumbra_status write_visibility_one(antumbra_context& ctx, const antumbra_frame_desc& frame, const char* function) {
    const GladGLContext& gl = ctx.gl;
    // The plugins' scope: set_default_render_state resets indexed state (every draw
    // buffer's colour mask and blend) that a narrower capture would not put back.
    const gl::StateSnapshot host = gl::StateSnapshot::capture(gl, gl::StateScope{});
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
            // Index 0 only: glScissor and glEnable would set every viewport index's, which the
            // snapshot (one viewport index) would not put back.
            gl.Enablei(GL_SCISSOR_TEST, 0);
            gl.ScissorIndexed(0, frame.viewport[0], frame.viewport[1], frame.viewport[2], frame.viewport[3]);
            const GLfloat one[4] = {1.0f, 1.0f, 1.0f, 1.0f};
            gl.ClearBufferfv(GL_COLOR, 0, one);
        }
    }
    host.restore(gl);
    return status;
}

}  // namespace antumbra::core
