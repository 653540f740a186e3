#include "plugin/second_depth_layer.hpp"

#include "plugin/frame_math.hpp"

#include "gl/shader.hpp"

namespace antumbra::plugin {

namespace {

const char* const kLayerVertex = R"(
layout(location = 0) in vec3 a_position;
uniform mat4 u_model_view_projection;   // formed in double, per instance
void main() { gl_Position = u_model_view_projection * vec4(a_position, 1.0); }
)";

const char* const kLayerFragment = R"(
uniform int u_scale;
uniform float u_min_separation;
out vec4 o_depth;
void main() {
    ivec2 px = u_viewport.xy + ivec2(gl_FragCoord.xy) * u_scale;
    float host = scene_depth(px);
    if (is_background(host)) discard;
    vec2 centre = vec2(px) + 0.5;
    // Both positions lie on the same pixel ray: the separation is their view-depth gap.
    float gap = view_position(centre, host).z - view_position(centre, gl_FragCoord.z).z;
    if (!(gap >= u_min_separation)) discard;
    o_depth = vec4(gl_FragCoord.z);
}
)";

}  // namespace

GLuint SecondDepthLayer::render(const GladGLContext& gl, gl::PassProfiler& profiler, const antumbra_scene_data& scene,
                                const antumbra_plugin_frame& frame, int scale, double min_separation,
                                bool front_faces_only, std::string& error) {
    if (!program_) {
        program_ = gl::build_program(
            gl, {{GL_VERTEX_SHADER, kLayerVertex}, {GL_FRAGMENT_SHADER, std::string(kGlslScreenFrame) + kLayerFragment}},
            "", error);
        if (!program_) return 0;
    }
    const int w = frame.viewport[2], h = frame.viewport[3];
    const int gw = (w + scale - 1) / scale, gh = (h + scale - 1) / scale;
    if (!target_.ensure(gl, gw, gh, GL_R32F, true)) {
        error = "the second depth layer's framebuffer is incomplete";
        return 0;
    }
    const GLuint program = program_.get();
    const glm::dmat4 projection = to_dmat4(frame.projection);
    const glm::dmat4 view = to_dmat4(frame.view);
    const bool reversed = is_reversed_depth(projection);
    const bool zero_to_one = frame.depth_range == ANTUMBRA_DEPTH_ZERO_TO_ONE;

    profiler.begin_pass("second depth layer");
    target_.bind(gl);
    // Grid pixel i's centre falls on the host pixel s * i + 0.5: a viewport of w / s pixels
    // (exact, fractional) whose origin is moved by 0.5 - 0.5 / s.
    const float origin = 0.5f - 0.5f / float(scale);
    gl.ViewportIndexedf(0, origin, origin, float(w) / float(scale), float(h) / float(scale));
    gl.ClipControl(GL_LOWER_LEFT, zero_to_one ? GL_ZERO_TO_ONE : GL_NEGATIVE_ONE_TO_ONE);
    const float background = reversed ? 0.0f : 1.0f;
    const GLfloat clear_colour[4] = {background, background, background, background};
    gl.ClearNamedFramebufferfv(target_.framebuffer(), GL_COLOR, 0, clear_colour);
    gl.ClearNamedFramebufferfv(target_.framebuffer(), GL_DEPTH, 0, &background);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(reversed ? GL_GREATER : GL_LESS);
    gl.DepthMask(GL_TRUE);
    if (front_faces_only) {
        gl.Enable(GL_CULL_FACE);
        gl.CullFace(GL_BACK);
    }

    screen_frame_.bind(gl, program, frame);
    set_uniform(gl, program, "u_scale", scale);
    set_uniform(gl, program, "u_min_separation", min_separation);
    gl.UseProgram(program);
    const GLint mvp_location = gl.GetUniformLocation(program, "u_model_view_projection");
    for (uint32_t i = 0; i < scene.instance_count; ++i) {
        const antumbra_instance_data& instance = scene.instances[i];
        if (instance.mesh_index >= scene.mesh_count) continue;
        const antumbra_mesh_data& mesh = scene.meshes[instance.mesh_index];
        if (mesh.triangle_count == 0) continue;
        const glm::dmat4 model_view = view * to_dmat4(instance.model);
        const glm::mat4 mvp(projection * model_view);
        gl.ProgramUniformMatrix4fv(program, mvp_location, 1, GL_FALSE, &mvp[0][0]);
        // A mirroring transform turns counter-clockwise front faces clockwise on screen.
        gl.FrontFace(glm::determinant(glm::dmat3(model_view)) < 0.0 ? GL_CW : GL_CCW);
        geometry_.bind(gl, mesh);
        geometry_.draw(gl, mesh, profiler);
    }
    gl.FrontFace(GL_CCW);
    gl.Disable(GL_CULL_FACE);
    gl.Disable(GL_DEPTH_TEST);
    gl.ClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
    profiler.end_pass();
    return target_.texture();
}

}  // namespace antumbra::plugin
