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

// The size-normalised predictor of a soft technique's error: the fraction of the view the
// penumbrae cover. Per shadowing caster, its box's silhouette as the light's centre sees it
// (the corners on the hull of their projection): each silhouette corner's ray meets the
// first visible receiver beyond it at dr, where the penumbra is s (dr - dc) / dc wide (dc
// the corner's distance); each silhouette edge's shadow, the segment between its corners'
// shadow points, is a band of the mean width, counted by the part of it inside the view
// over the area the view spans there. A light beside or inside a caster's box extent (no
// silhouette) falls back to one ray through the box centre and the box diagonal magnified
// onto the receiver. The bands of all casters are united on a coarse screen grid (48 x 48
// cells; per cell 1 - prod(1 - a_i) of the fractions a_i the bands cover), at most 1; 1 when casters shadow visible receivers but no ray
// gives an estimate; -1 for punctual lights. A soft technique's error
// is made in penumbrae (and along the shadow outlines), so the MAE over the view grows with
// this fraction, independent of the resolution; it carries a calibration measured on one
// scene's light over to another light and scene. Unlike penumbra_pixels_bound it is no
// bound (shadow points hidden behind other surfaces count; within a cell the bands are taken as
// placed independently, neither as disjoint nor as the same).
double penumbra_screen_fraction(const antumbra_scene_data& scene, const antumbra_plugin_light_desc& light,
                                const LightCull& cull, const double view[16], const double projection[16]);

}  // namespace antumbra::core::plan
