#include "resolve_pass.hpp"

#include "shadow/frame_math.hpp"
#include "shadow/glsl.hpp"

#include "gl/shader.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <cmath>

namespace antumbra::shadowmap {

namespace {

const char* const kResolveMain = R"(
layout(location = 0) out vec4 o_visibility;
uniform int u_has_map;
uniform int u_spot;
uniform vec3 u_light_position;   // view space (spot)
uniform vec3 u_light_direction;  // view space: the direction light travels
uniform float u_cos_cone;
uniform float u_range;           // 0 = unlimited

float visibility() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    float depth = scene_depth(px);
    if (is_background(depth)) return 1.0;
    vec3 p = view_position(gl_FragCoord.xy, depth);
    vec3 to_light = -u_light_direction;
    if (u_spot != 0) {
        vec3 l = p - u_light_position;
        float dist = length(l);
        if (!(dist > 0.0)) return 1.0;
        if (u_range > 0.0 && dist > u_range) return 0.0;
        if (dot(l / dist, u_light_direction) < u_cos_cone) return 0.0;
        to_light = -l / dist;
    }
    if (u_has_map == 0) return 1.0;
    vec3 n = receiver_normal(px, p);
    float texel = texel_world_size(light_clip(p));
    vec3 q = offset_receiver(p, n, to_light, texel);
    vec4 clip = light_clip(q);
    if (!(clip.w > 0.0)) return 1.0;
    g_receiver = map_position(clip);
    g_depth_gradient = receiver_depth_gradient(q, geometric_normal(px, p), to_light, texel);
    return clamp(shadow_filter(g_receiver.xy), 0.0, 1.0);
}

void main() { o_visibility = vec4(visibility(), 0.0, 0.0, 1.0); }
)";

}  // namespace

GLuint ResolvePass::program_for(const GladGLContext& gl, shadow::Filter filter, int poisson_samples,
                                std::string& error) {
    if (filter != shadow::Filter::poisson) poisson_samples = 0;
    const auto key = std::make_pair(int(filter), poisson_samples);
    auto it = programs_.find(key);
    if (it != programs_.end()) return it->second.get();
    const std::string fragment = std::string(shadow::kGlslScreenFrame) + shadow::kGlslReceiverOffset +
                                 shadow::kGlslLookup2D + shadow::kGlslFilterKernels + kResolveMain;
    gl::Program program = gl::build_program(
        gl, {{GL_VERTEX_SHADER, gl::kFullscreenVertexShader}, {GL_FRAGMENT_SHADER, fragment}},
        shadow::filter_defines(filter, poisson_samples), error);
    if (!program) return 0;
    if (filter == shadow::Filter::poisson) {
        const std::vector<glm::vec2> disc = shadow::poisson_disc(poisson_samples);
        gl.ProgramUniform2fv(program.get(), gl.GetUniformLocation(program.get(), "u_poisson"), GLsizei(disc.size()),
                             glm::value_ptr(disc[0]));
    }
    const GLuint name = program.get();
    programs_.emplace(key, std::move(program));
    return name;
}

bool ResolvePass::draw(const GladGLContext& gl, const antumbra_call& call, const shadow::MapSettings& settings,
                       const shadow::LightSpace& light, const shadow::ShadowMap2D* map, std::string& error) {
    using shadow::set_uniform;
    const GLuint program = program_for(gl, settings.filter, settings.poisson_samples, error);
    if (!program) return false;
    const antumbra_frame_desc& frame = *call.frame;
    const antumbra_light_desc& desc = call.light->desc;
    const glm::dmat4 view = shadow::to_dmat4(frame.view);
    const glm::dmat4 inv_view = glm::inverse(view);

    frame_.bind(gl, program, frame);
    if (map) map->bind_for_lookup(gl, shadow::kUnitShadowMap);
    set_uniform(gl, program, "u_has_map", map ? 1 : 0);
    // Camera view space -> light clip in double, then float: the product is small even when
    // the world coordinates are not.
    set_uniform(gl, program, "u_view_to_light_clip", light.view_proj * inv_view);
    set_uniform(gl, program, "u_map_resolution", double(light.resolution));
    const double texel_scale = light.projection == shadow::LightProjection::orthographic
                                   ? std::max(light.texel_x, light.texel_y)
                                   : 2.0 * light.tan_half / double(light.resolution);
    set_uniform(gl, program, "u_texel_scale", texel_scale);
    set_uniform(gl, program, "u_depth_towards_light", light.reversed_depth ? 1.0 : -1.0);

    const bool spot = desc.type == ANTUMBRA_LIGHT_SPOT;
    set_uniform(gl, program, "u_spot", spot ? 1 : 0);
    const glm::dvec3 direction(desc.direction[0], desc.direction[1], desc.direction[2]);
    const glm::dvec3 position(desc.position[0], desc.position[1], desc.position[2]);
    set_uniform(gl, program, "u_light_direction", glm::normalize(glm::dmat3(view) * direction));
    set_uniform(gl, program, "u_light_position", glm::dvec3(view * glm::dvec4(position, 1.0)));
    set_uniform(gl, program, "u_cos_cone", spot ? std::cos(desc.spot_angle) : -2.0);
    set_uniform(gl, program, "u_range", spot ? desc.range : 0.0);

    const shadow::ReceiverOffset offset = shadow::receiver_offset(settings.bias);
    set_uniform(gl, program, "u_offset_towards_light", offset.towards_light);
    set_uniform(gl, program, "u_offset_along_normal", offset.along_normal);
    if (settings.filter == shadow::Filter::poisson) set_uniform(gl, program, "u_filter_radius", settings.filter_radius);

    if (!empty_vao_) empty_vao_ = gl::make_vertex_array(gl);
    gl.UseProgram(program);
    gl.BindVertexArray(empty_vao_.get());
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    return true;
}

}  // namespace antumbra::shadowmap
