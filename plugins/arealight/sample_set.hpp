// The points an area light is sampled at for one frame, and the map frustum of each.
#pragma once

#include "shadow/area_light.hpp"
#include "shadow/array_lookup.hpp"
#include "shadow/params.hpp"

#include <antumbra/plugin.h>

#include <cstdint>
#include <vector>

namespace antumbra::arealight {

struct SampleSettings {
    int count = 16;
    shadow::SamplePattern pattern = shadow::SamplePattern::stratified;
    uint32_t seed = 0;
    bool coarse_first = false;  // order the layers so every prefix spreads over the light
};

// One layer per light point: a rect or disc point lights the half-space in front of the
// light, so its map is a perspective frustum about the receivers there (at most
// kMaxHalfAngle wide); a sphere point is a point light, but the reference counts it only
// for receivers its outward normal faces, so it gets the same one-sided frustum about its
// normal (half the sphere's points then see nothing of a scene below it and are empty).
// When the sphere's points may leave some receiver faced by none of them (few points, or
// points bunched on one side), each point also stands in for such receivers (its segment
// to p enters the sphere at a point p sees), so every sphere map then looks at the
// receivers all around.
std::vector<shadow::MapLayerInfo> sample_layers(const antumbra_plugin_light_desc& light, const shadow::ShadowScene& scene,
                                                const SampleSettings& samples, const shadow::MapSettings& map);

}  // namespace antumbra::arealight
