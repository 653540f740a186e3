#include "shadow/map_inputs.hpp"

namespace antumbra::shadow {

MapInputs MapInputs::of(const antumbra_call& call, const MapSettings& settings) {
    MapInputs k;
    k.scene_uid = call.scene->uid;
    k.geometry_generation = call.scene->geometry_generation;
    k.light_id = call.light->id;
    k.light_generation = call.light->generation;
    k.resolution = settings.resolution;
    k.format = settings.format;
    k.bias_mode = settings.bias.mode;
    k.slope_factor = settings.bias.slope_factor;
    return k;
}

bool MapInputs::operator==(const MapInputs& o) const {
    return scene_uid == o.scene_uid && geometry_generation == o.geometry_generation && light_id == o.light_id &&
           light_generation == o.light_generation && resolution == o.resolution && format == o.format &&
           bias_mode == o.bias_mode && slope_factor == o.slope_factor;
}

bool needs_map(const antumbra_plugin_light& light, const ShadowScene& scene) {
    return !(light.desc.flags & ANTUMBRA_LIGHT_NO_SHADOWS) && !scene.casters.empty();
}

}  // namespace antumbra::shadow
