#include "shadow/array_lookup.hpp"

#include <glm/gtc/type_ptr.hpp>

namespace antumbra::shadow {

namespace {

// std430 layout of MapLayer below.
struct GpuLayer {
    glm::mat4 view_to_clip;
    glm::vec4 origin;   // xyz view space, w = texel scale
    glm::vec4 facing;   // xyz view space, w = 1 perspective, 0 orthographic
    glm::vec4 depth;    // near, far, reversed (0/1), unused
};
static_assert(sizeof(GpuLayer) == 112, "GpuLayer must match MapLayer's std430 layout");

}  // namespace

const char* const kGlslLookupArray = R"(
layout(binding = 2) uniform sampler2DArrayShadow u_shadow_maps;
layout(binding = 3) uniform sampler2DArray u_shadow_depths;
struct MapLayer { mat4 view_to_clip; vec4 origin; vec4 facing; vec4 depth; };
layout(std430, binding = 1) readonly buffer MapLayers { MapLayer u_map_layers[]; };
uniform float u_map_resolution;

vec4 layer_clip(int i, vec3 p) { return u_map_layers[i].view_to_clip * vec4(p, 1.0); }
vec3 layer_map_position(int i, vec4 clip) {
    vec3 s = clip.xyz / clip.w;
    return vec3((s.xy * 0.5 + 0.5) * u_map_resolution, s.z);
}
float layer_texel_world(int i, vec4 clip) {
    return u_map_layers[i].facing.w > 0.0 ? u_map_layers[i].origin.w * clip.w : u_map_layers[i].origin.w;
}
float layer_compare(int i, vec2 texel, float ref) {
    return texture(u_shadow_maps, vec4(texel / u_map_resolution, float(i), clamp(ref, 0.0, 1.0)));
}
float layer_stored_depth(int i, vec2 texel) {
    return texture(u_shadow_depths, vec3(texel / u_map_resolution, float(i))).r;
}
// Inverts the perspective depth of fit_spot: f (d - n) / (d (f - n)), or n (f - d) / (d (f - n))
// reversed; orthographic depth is linear between near and far.
float layer_distance(int i, float depth) {
    float n = u_map_layers[i].depth.x, f = u_map_layers[i].depth.y;
    bool reversed = u_map_layers[i].depth.z > 0.0;
    if (u_map_layers[i].facing.w == 0.0) return reversed ? mix(f, n, depth) : mix(n, f, depth);
    return reversed ? f * n / (n + depth * (f - n)) : f * n / (f - depth * (f - n));
}
)";

void MapLayerBuffer::upload(const GladGLContext& gl, const std::vector<MapLayerInfo>& layers,
                            const glm::dmat4& camera_view) {
    const glm::dmat4 inv_view = glm::inverse(camera_view);
    const glm::dmat3 rotation(camera_view);
    std::vector<GpuLayer> data(std::max<size_t>(layers.size(), 1));
    for (size_t i = 0; i < layers.size(); ++i) {
        const LightSpace& l = layers[i].light;
        const bool perspective = l.projection == LightProjection::perspective;
        const double texel_scale =
            perspective ? 2.0 * l.tan_half / double(l.resolution) : std::max(l.texel_x, l.texel_y);
        GpuLayer& g = data[i];
        g.view_to_clip = glm::mat4(l.view_proj * inv_view);
        g.origin = glm::vec4(glm::vec3(camera_view * glm::dvec4(layers[i].origin, 1.0)), float(texel_scale));
        g.facing = glm::vec4(glm::vec3(rotation * layers[i].facing), perspective ? 1.0f : 0.0f);
        g.depth = glm::vec4(float(l.near_plane), float(l.far_plane), l.reversed_depth ? 1.0f : 0.0f, 0.0f);
    }
    latest_ = stream_.write(gl, data.data(), data.size() * sizeof(GpuLayer));
}

void MapLayerBuffer::bind(const GladGLContext& gl) const {
    gl::StreamBuffer::bind(gl, GL_SHADER_STORAGE_BUFFER, kBindingMapLayers, latest_);
}

}  // namespace antumbra::shadow
