#include "plugin/screen_frame.hpp"

#include "plugin/frame_math.hpp"

namespace antumbra::plugin {

void ScreenFrame::bind(const GladGLContext& gl, GLuint program, const antumbra_plugin_frame& frame) {
    if (!nearest_) {
        nearest_ = gl::make_sampler(gl);
        const GLuint s = nearest_.get();
        gl.SamplerParameteri(s, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl.SamplerParameteri(s, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        gl.SamplerParameteri(s, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        gl.SamplerParameteri(s, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        // Overrides a host texture whose compare mode is on (sampler state wins when bound).
        gl.SamplerParameteri(s, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    }
    gl.BindTextureUnit(kUnitSceneDepth, frame.depth_texture);
    gl.BindSampler(kUnitSceneDepth, nearest_.get());
    int normal_source = 0;
    if (frame.normal_texture != 0) {
        gl.BindTextureUnit(kUnitSceneNormals, frame.normal_texture);
        gl.BindSampler(kUnitSceneNormals, nearest_.get());
        normal_source = frame.normal_encoding == ANTUMBRA_NORMALS_UNSIGNED ? 2 : 1;
    }
    const glm::dmat4 projection = to_dmat4(frame.projection);
    const glm::dmat4 view = to_dmat4(frame.view);
    set_uniform(gl, program, "u_clip_to_view", glm::inverse(projection));
    // Normals take the inverse transpose (the rotation itself for a rigid view).
    set_uniform(gl, program, "u_world_to_view", glm::transpose(glm::inverse(glm::dmat3(view))));
    gl.ProgramUniform4i(program, gl.GetUniformLocation(program, "u_viewport"), frame.viewport[0], frame.viewport[1],
                        frame.viewport[2], frame.viewport[3]);
    set_uniform(gl, program, "u_depth_zero_to_one", frame.depth_range == ANTUMBRA_DEPTH_ZERO_TO_ONE ? 1 : 0);
    set_uniform(gl, program, "u_background_depth", is_reversed_depth(projection) ? 0.0 : 1.0);
    set_uniform(gl, program, "u_camera_orthographic", is_orthographic(projection) ? 1 : 0);
    set_uniform(gl, program, "u_normal_source", normal_source);
}

}  // namespace antumbra::plugin
