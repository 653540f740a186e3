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
// `all_around`, when given, tells whether the sphere case above applied (refit_layers needs it).
std::vector<shadow::MapLayerInfo> sample_layers(const antumbra_plugin_light_desc& light, const shadow::ShadowScene& scene,
                                                const SampleSettings& samples, const shadow::MapSettings& map,
                                                bool* all_around = nullptr);

// Adaptive refinement: refits layers [first, end) to the receivers inside `receivers` (a
// world box: where the coarse layers disagreed and the maps are read) instead of every
// receiver of the scene. The casters flagged in `may_cast` (one per scene instance) bound
// the near plane as before. A map's texels then cover only what its lookups read, and
// the shadow map array's per-layer frustum test leaves out the casters that cannot fall
// there. `all_around` as sample_layers gave it.
void refit_layers(std::vector<shadow::MapLayerInfo>& layers, size_t first, const shadow::ShadowScene& scene,
                  const std::vector<bool>& may_cast, const shadow::Box& receivers, double range,
                  const shadow::MapSettings& map, bool all_around);

// Whether the light casts hard shadows at this map resolution: its extent (2 extent())
// is below one map texel at the nearest caster that may shadow (flagged in `may_cast`).
// A caster at distance d_b from the light shadows a receiver at d_r > d_b with a
// penumbra L (d_r - d_b) / d_b wide, and a map texel there is 2 d_r tan_half / resolution
// wide; the ratio is below L resolution / (2 d_b tan_half), so under this rule every
// penumbra is narrower than a texel at its receiver and the N maps hold the same hard
// shadow to within a texel: their average is a hard shadow map's, with its edge error.
// `layers` give tan_half (the narrowest is taken: its texels are the finest).
bool casts_hard_shadows(const shadow::AreaLight& light, const std::vector<shadow::MapLayerInfo>& layers,
                        const shadow::ShadowScene& scene, const std::vector<bool>& may_cast, int resolution);

}  // namespace antumbra::arealight
