#include "cube_resolve.hpp"

#include "plugin/frame_math.hpp"
#include "shadow/glsl.hpp"

#include <algorithm>

namespace antumbra::cubemap {

const char* const kCubeResolveSurface = R"(
LIGHT_UNIFORM float u_range;  // 0 = unlimited

// The receiver plane's normal. The map stores facets, so the depth-derived (geometric)
// normal is the one to extrapolate along, but its error (depth rounding over a pixel's
// footprint) tilts the plane by some 1e-4 rad on a far floor: with a light 1e-4 above
// it, 10 units off, that moves the plane past the light and every tap reads it wrong.
// Where the host's normal agrees with it to within that error's order the surface is
// flat there as far as depth can tell, and the host's normal (exact on a flat mesh) is
// the better estimate of the same facet.
const float kFlatAgreement = 0.99985;  // cos 1 degree
vec3 receiver_plane_normal(ivec2 px, vec3 p_view) {
    vec3 facet = geometric_normal(px, p_view);
    vec3 host = receiver_normal(px, p_view);
    return dot(facet, host) > kFlatAgreement ? host : facet;
}

float surface_visibility(ivec2 px, float depth) {
    vec3 p_view = view_position(gl_FragCoord.xy, depth);
    vec3 p = (u_view_to_light * vec4(p_view, 1.0)).xyz;
    float dist = length(p);
    if (!(dist > 0.0)) return 1.0;
    if (u_range > 0.0 && dist > u_range) return 0.0;
    if (u_has_map == 0) return 1.0;
    vec3 n = mat3(u_view_to_light) * offset_normal(px, p_view);
    vec3 to_light = -p / dist;
    vec3 q = offset_receiver(p, n, to_light, texel_world_size_cube(p));
    g_center = lookup_position(q);
#if SHADOW_OFF_CENTRE_TAPS
    g_plane_normal = band_receiver_normal(normalize(mat3(u_view_to_light) * receiver_plane_normal(px, p_view)));
#else
    g_plane_normal = vec3(0.0);
#endif
    g_plane_offset = dot(g_plane_normal, q);
    g_center_ref = length(q) / u_far_distance;
    return clamp(shadow_filter(g_center), 0.0, 1.0);
}

// False only where surface_visibility() surely returns 0: beyond the range by more than
// float rounding of the same test (a batch's per-pixel light list, batch_resolve.hpp,
// leaves such lights out of the pixel's loop; the split resolve's sort pass,
// screen_split.hpp, settles such pixels without a map).
bool surface_in_reach(ivec2 px, float depth) {
    vec3 p_view = view_position(gl_FragCoord.xy, depth);
    float dist = length((u_view_to_light * vec4(p_view, 1.0)).xyz);
    return !(dist > 0.0) || !(u_range > 0.0) || !(dist > u_range * 1.0001);
}
)";

const std::vector<shadow::LightUniform> kCubeResolveLightUniforms = {{"float", "u_range"}};

void set_cube_resolve_uniforms(const GladGLContext& gl, GLuint program, const antumbra_call& call,
                               const shadow::MapSettings& settings, const shadow::CubeLight& light,
                               const shadow::CubeShadowMap* map, int light_index) {
    auto set_uniform = [&](const char* name, const auto& value) {
        plugin::set_uniform(gl, program, shadow::light_uniform_name(name, light_index).c_str(), value);
    };
    const antumbra_plugin_frame& frame = *call.frame;
    if (map) map->bind_for_lookup(gl, GLuint(shadow::kUnitShadowMap + std::max(light_index, 0)));
    // A batch's program has no band (its lights with one are resolved alone).
    if (light_index < 0 && map) map->set_band_for_lookup(gl, program);
    // Camera view space -> world relative to the light, in double: small even far from the
    // origin.
    glm::dmat4 light_from_world(1.0);
    light_from_world[3] = glm::dvec4(-light.position, 1.0);
    set_uniform("u_view_to_light", light_from_world * glm::inverse(plugin::to_dmat4(frame.view)));
    set_uniform("u_map_resolution", double(settings.resolution));
    set_uniform("u_far_distance", light.range.far_plane);
    set_uniform("u_range", call.light->desc.range);
}

}  // namespace antumbra::cubemap
