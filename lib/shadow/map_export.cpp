#include "shadow/map_export.hpp"

#include <algorithm>

namespace antumbra::shadow {

double texel_scale(const LightSpace& light) {
    return light.projection == LightProjection::orthographic ? std::max(light.texel_x, light.texel_y)
                                                             : 2.0 * light.tan_half / double(light.resolution);
}

antumbra_shadow_map_export_info export_2d(const ShadowMap2D* map, const LightSpace& light,
                                          const MapSettings& settings, const antumbra_call& call) {
    antumbra_shadow_map_export_info info{};
    if (!map || !map->allocated()) return info;
    info.has_map = 1;
    info.texture = map->texture();
    info.sampler = map->sampler();
    info.resolution = uint32_t(map->resolution());
    info.reversed_depth = light.reversed_depth ? 1u : 0u;
    const double* m = &light.view_proj[0][0];
    std::copy(m, m + 16, info.world_to_light_clip);
    info.texel_scale = texel_scale(light);
    const ReceiverOffset offset = receiver_offset(settings.bias);
    info.offset_towards_light = offset.towards_light;
    info.offset_along_normal = offset.along_normal;
    info.light_generation = call.light ? call.light->generation : 0;
    info.geometry_generation = call.scene->geometry_generation;
    return info;
}

}  // namespace antumbra::shadow
