// An upper bound on an area light's penumbra width on screen, in pixels: by similar
// triangles a caster at distance dc from an emitter of size s throws a penumbra of width
// s (dr - dc) / dc on a receiver at distance dr. Bounded with the nearest shadowing caster
// and the farthest visible receiver, and divided by the smallest pixel footprint (at the
// nearest visible receiver), it cannot be exceeded anywhere on screen.
#pragma once

#include "core/light_culling.hpp"

namespace antumbra::core::plan {

// -1 for punctual lights. `cull` must come from cull_light for the same light and camera.
double penumbra_pixels_bound(const antumbra_scene_data& scene, const antumbra_plugin_light_desc& light,
                             const LightCull& cull, const double view[16], const double projection[16],
                             int viewport_height);

}  // namespace antumbra::core::plan
