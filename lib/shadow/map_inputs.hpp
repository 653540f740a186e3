// What a shadow map's texels depend on, apart from the light's projection: when these and
// the technique's projection are as they were at the last draw, prepare reuses the map
// (stats->cached = 1).
#pragma once

#include "shadow/params.hpp"
#include "shadow/shadow_scene.hpp"

#include <antumbra/plugin.h>

namespace antumbra::shadow {

struct MapInputs {
    uint64_t scene_uid = 0, geometry_generation = 0;
    uint32_t light_id = 0;
    uint64_t light_generation = 0;
    int resolution = 0;
    DepthFormat format = DepthFormat::depth32f;
    BiasMode bias_mode = BiasMode::constant;
    double slope_factor = 0.0;  // the only bias amount applied when the map is drawn

    static MapInputs of(const antumbra_call& call, const MapSettings& settings);
    bool operator==(const MapInputs& o) const;
};

// Whether the light needs a map at all: it casts shadows and something in the scene casts.
bool needs_map(const antumbra_plugin_light& light, const ShadowScene& scene);

}  // namespace antumbra::shadow
