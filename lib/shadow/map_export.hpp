// antumbra.shadow_map_export/1 for techniques with a 2D map: what a host shader needs to
// sample the map exactly as the screen pass does (include/antumbra/ext/shadow_map_export.h).
#pragma once

#include "shadow/params.hpp"
#include "shadow/shadow_map_2d.hpp"

#include <antumbra/ext/shadow_map_export.h>
#include <antumbra/plugin.h>

namespace antumbra::shadow {

// The export of `map` as drawn for `light` with `settings` in `call` (map null: none drawn).
antumbra_shadow_map_export_info export_2d(const ShadowMap2D* map, const LightSpace& light,
                                          const MapSettings& settings, const antumbra_call& call);

// The world size of one map texel at a receiver, per unit of light clip w (the screen
// pass's u_texel_scale).
double texel_scale(const LightSpace& light);

}  // namespace antumbra::shadow
