#include "resolve_pass.hpp"

#include "plugin/frame_math.hpp"
#include "shadow/glsl.hpp"
#include "shadow/map_export.hpp"

#include <algorithm>
#include <cmath>

namespace antumbra::shadowmap {

const char* const kResolveSurface = R"(
LIGHT_UNIFORM int u_spot;
LIGHT_UNIFORM vec3 u_light_position;   // view space (spot)
LIGHT_UNIFORM vec3 u_light_direction;  // view space: the direction light travels
LIGHT_UNIFORM float u_cos_cone;
LIGHT_UNIFORM float u_range;           // 0 = unlimited

float surface_visibility(ivec2 px, float depth) {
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
    float texel = texel_world_size(light_clip(p));
    vec3 q = offset_receiver(p, offset_normal(px, p), to_light, texel);
    vec4 clip = light_clip(q);
    if (!(clip.w > 0.0)) return 1.0;
    g_receiver = map_position(clip);
#if SHADOW_OFF_CENTRE_TAPS
    g_depth_gradient = receiver_depth_gradient(q, geometric_normal(px, p), to_light, texel);
#else
    g_depth_gradient = vec2(0.0);
#endif
    return clamp(shadow_filter(g_receiver.xy), 0.0, 1.0);
}

// False only where surface_visibility() surely returns 0: outside the spot's range or cone
// by more than float rounding of the same test (a batch's per-pixel light list,
// batch_resolve.hpp, leaves such lights out of the pixel's loop).
bool surface_in_reach(ivec2 px, float depth) {
    if (u_spot == 0) return true;
    vec3 l = view_position(gl_FragCoord.xy, depth) - u_light_position;
    float dist = length(l);
    if (!(dist > 0.0)) return true;
    if (u_range > 0.0 && dist > u_range * 1.0001) return false;
    return dot(l / dist, u_light_direction) >= u_cos_cone - 1e-4;
}
)";

const std::vector<shadow::LightUniform> kResolveLightUniforms = {
    {"int", "u_spot"}, {"vec3", "u_light_position"}, {"vec3", "u_light_direction"}, {"float", "u_cos_cone"},
    {"float", "u_range"}};

void set_resolve_uniforms(const GladGLContext& gl, GLuint program, const antumbra_call& call,
                          const shadow::LightSpace& light, const shadow::ShadowMap2D* map, int light_index) {
    auto set_uniform = [&](const char* name, const auto& value) {
        plugin::set_uniform(gl, program, shadow::light_uniform_name(name, light_index).c_str(), value);
    };
    const antumbra_plugin_frame& frame = *call.frame;
    const antumbra_plugin_light_desc& desc = call.light->desc;
    const glm::dmat4 view = plugin::to_dmat4(frame.view);
    const glm::dmat4 inv_view = glm::inverse(view);

    if (map) map->bind_for_lookup(gl, GLuint(shadow::kUnitShadowMap + std::max(light_index, 0)));
    // Camera view space -> light clip in double, then float: the product is small even when
    // the world coordinates are not.
    set_uniform("u_view_to_light_clip", light.view_proj * inv_view);
    set_uniform("u_map_resolution", double(light.resolution));
    set_uniform("u_texel_scale", shadow::texel_scale(light));
    set_uniform("u_depth_towards_light", light.reversed_depth ? 1.0 : -1.0);

    const bool spot = desc.type == ANTUMBRA_LIGHT_SPOT;
    set_uniform("u_spot", spot ? 1 : 0);
    const glm::dvec3 direction(desc.direction[0], desc.direction[1], desc.direction[2]);
    const glm::dvec3 position(desc.position[0], desc.position[1], desc.position[2]);
    set_uniform("u_light_direction", glm::normalize(glm::dmat3(view) * direction));
    set_uniform("u_light_position", glm::dvec3(view * glm::dvec4(position, 1.0)));
    set_uniform("u_cos_cone", spot ? std::cos(desc.spot_angle) : -2.0);
    set_uniform("u_range", spot ? desc.range : 0.0);
}

}  // namespace antumbra::shadowmap
