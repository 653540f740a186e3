// Test-only plugin `scene_echo`: logs, as one JSON message per render, what the library
// handed it (the frame, the validated light, every instance and mesh, parameter values),
// and writes a visibility that depends on every depth and normal bit it reads (1 on the
// background). The Python binding's tests read the message back to prove that matrices,
// lights and targets arrive as the Python caller meant them, and compare the mask with a
// C++ host's to prove both hosts hand over the same depth and normals.
#include "gl/shader.hpp"
#include "plugin/negotiation.hpp"
#include "plugin/technique_base.hpp"

#include <nlohmann/json.hpp>

namespace {

using namespace antumbra::plugin;
using nlohmann::json;

template <class T>
json numbers(const T* values, size_t n) {
    json out = json::array();
    for (size_t i = 0; i < n; ++i) out.push_back(values[i]);
    return out;
}

const char* const kMaskShader = R"(
layout(binding = 0) uniform sampler2D u_depth;
layout(binding = 1) uniform sampler2D u_normals;
uniform bool u_has_normals;
uniform float u_background;
uniform float u_gain;
out vec4 o_visibility;
void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float depth = texelFetch(u_depth, pixel, 0).r;
    if (depth == u_background) { o_visibility = vec4(1.0); return; }
    float v = fract(depth * 4096.0 * u_gain);
    if (u_has_normals) v = 0.5 * v + 0.5 * clamp(texelFetch(u_normals, pixel, 0).y, 0.0, 1.0);
    o_visibility = vec4(v);
}
)";

constexpr Param<double> kGain{7};
const antumbra_param_info kParams[] = {
    param_float(kGain, "gain", "Scales the depth pattern of the mask.", 0.125, 8.0, 1.0),
};

class SceneEcho final : public Technique {
public:
    using Technique::Technique;

protected:
    antumbra_status prepare(const antumbra_call&) override { return ANTUMBRA_OK; }

    antumbra_status render(const antumbra_call& call) override {
        const antumbra_plugin_frame& f = *call.frame;
        json message = {
            {"frame", {{"depth_range", f.depth_range}, {"view", numbers(f.view, 16)},
                       {"projection", numbers(f.projection, 16)}, {"viewport", numbers(f.viewport, 4)},
                       {"depth_texture", f.depth_texture}, {"normal_texture", f.normal_texture},
                       {"normal_encoding", f.normal_encoding}, {"stencil_mask", f.stencil_mask},
                       {"depth_stencil", {f.depth_stencil.name, f.depth_stencil.target}},
                       {"output_texture", f.output_texture}}},
            {"params", json::array({param(call, kGain)})},
            {"light", nullptr},
            {"instances", json::array()},
            {"meshes", json::array()},
        };
        if (call.light) {
            const antumbra_plugin_light_desc& d = call.light->desc;
            message["light"] = {{"id", call.light->id}, {"type", d.type}, {"flags", d.flags},
                                {"position", numbers(d.position, 3)}, {"direction", numbers(d.direction, 3)},
                                {"up", numbers(d.up, 3)}, {"range", d.range}, {"spot_angle", d.spot_angle},
                                {"size", numbers(d.size, 2)}};
        }
        const antumbra_scene_data& s = *call.scene;
        for (uint32_t i = 0; i < s.instance_count; ++i) {
            const antumbra_instance_data& inst = s.instances[i];
            message["instances"].push_back({{"id", inst.id}, {"mesh_index", inst.mesh_index},
                                            {"flags", inst.flags}, {"model", numbers(inst.model, 16)},
                                            {"world_min", numbers(inst.world_min, 3)},
                                            {"world_max", numbers(inst.world_max, 3)}});
        }
        for (uint32_t i = 0; i < s.mesh_count; ++i) {
            const antumbra_mesh_data& m = s.meshes[i];
            message["meshes"].push_back({{"id", m.id}, {"flags", m.flags}, {"vertex_count", m.vertex_count},
                                         {"triangle_count", m.triangle_count},
                                         {"positions", numbers(m.positions, size_t(m.vertex_count) * 3)},
                                         {"indices", numbers(m.indices, size_t(m.triangle_count) * 3)}});
        }
        log(ANTUMBRA_LOG_INFO, "echo " + message.dump());  // the library prefixes "scene_echo: "

        if (!program_) {
            std::string error;
            program_ = antumbra::gl::build_program(
                gl(), {{GL_VERTEX_SHADER, antumbra::gl::kFullscreenVertexShader}, {GL_FRAGMENT_SHADER, kMaskShader}},
                "", error);
            if (!program_) return fail(ANTUMBRA_ERROR_GL, error);
            vao_ = antumbra::gl::make_vertex_array(gl());
        }
        if (antumbra_status st = bind_output(f, false)) return st;
        const GLuint program = program_.get();
        gl().UseProgram(program);
        gl().Uniform1i(gl().GetUniformLocation(program, "u_has_normals"), f.normal_texture != 0);
        gl().Uniform1f(gl().GetUniformLocation(program, "u_background"),
                       f.depth_range == ANTUMBRA_DEPTH_ZERO_TO_ONE ? 0.0f : 1.0f);
        gl().Uniform1f(gl().GetUniformLocation(program, "u_gain"), float(param(call, kGain)));
        gl().BindTextureUnit(0, f.depth_texture);
        gl().BindTextureUnit(1, f.normal_texture);
        gl().BindVertexArray(vao_.get());
        profiler().begin_pass("mask");
        gl().DrawArrays(GL_TRIANGLES, 0, 3);
        profiler().count_draw(1);
        profiler().end_pass();
        return ANTUMBRA_OK;
    }

private:
    antumbra::gl::Program program_;
    antumbra::gl::VertexArray vao_;
};

const Description kDescription = {
    "scene_echo", "Test plugin: logs what the library hands it as JSON.", "0.0.1",
    ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_DIRECTIONAL) | ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_SPOT) |
        ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_POINT) | ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_AREA_RECT) |
        ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_AREA_DISC) | ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_AREA_SPHERE),
    ANTUMBRA_OUTPUT_VISIBILITY, ANTUMBRA_TECHNIQUE_USES_NORMALS, kParams};

}  // namespace

ANTUMBRA_PLUGIN(SceneEcho, kDescription)
