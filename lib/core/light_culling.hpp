// Light culling in the library's render path (so every technique gets it): which lights
// need no shadow work for this camera, and which instances a light's passes need at all.
//
// Visible receivers are the receiving instances (not NO_RECEIVE) whose world box meets the
// camera frustum and the light's reach, clipped to both. A light is skipped when
//  - it has ANTUMBRA_LIGHT_NO_SHADOWS (ANTUMBRA_SKIP_NO_SHADOWS);
//  - its reach (range sphere, spot cone, the lit side of a rect/disc) meets no visible
//    receiver (ANTUMBRA_SKIP_OUT_OF_VIEW);
//  - no caster meets the shaft between the light's source and a visible receiver
//    (ANTUMBRA_SKIP_NO_CASTER); a flat caster is not counted against itself.
// The instances handed to a light's passes are those whose box meets its reach: a caster
// outside it cannot stand on a segment from the light to a point it lights (range sphere,
// cone and half-space are convex). This set does not depend on the camera, so a light's
// cached map stays valid while only the camera moves; see docs/planner.md for why the
// camera-dependent caster set is used to skip, not to filter.
#pragma once

#include "core/cull_geometry.hpp"
#include "core/internal.hpp"

#include <cstdint>
#include <vector>

namespace antumbra::core {

class VisibleDepth;  // depth_bounds.hpp

struct LightCull {
    antumbra_skip_reason reason = ANTUMBRA_SKIP_NONE;
    uint32_t visible_receivers = 0;  // receivers in view and in reach
    uint32_t casters_in_reach = 0;
    uint32_t casters_shadowing = 0;  // casters standing in some visible receiver's shaft
    bool all_in_reach = true;        // every instance meets the reach (the view is the scene's)
    std::vector<uint32_t> in_reach;  // indices into scene.instances meeting the reach
    std::vector<cull::Box> receiver_boxes;  // the visible receivers, clipped to view and reach
    std::vector<uint32_t> shadowing;        // indices of the casters standing in their shafts
    // Receivers in view and reach of which the depth buffer's bounds show no part: behind
    // every surface the camera sees (only with `depth`).
    std::vector<uint32_t> hidden_receivers;
};

// Decides for one light and camera. Pure CPU, no GL. With `depth` (the planner's
// ANTUMBRA_PLAN_DEPTH_BOUNDS), a visible receiver is only the part of its box the depth
// buffer's tiles may show (VisibleDepth::visible_part), and one with no such part is hidden:
// so the shafts, and the skips they decide, are to what the camera sees.
LightCull cull_light(const antumbra_scene_data& scene, const antumbra_plugin_light_desc& light, const double view[16],
                     const double projection[16], uint32_t depth_range, const VisibleDepth* depth = nullptr);

// A skipped light under ANTUMBRA_CULLING_REACH goes to the plugin as a light that casts no
// shadow, under another generation: the technique's own cheapest path writes its exact
// reach mask, and no cache of the shadowing light is taken for it.
inline void as_reach_only(antumbra_plugin_light& light) {
    light.desc.flags |= ANTUMBRA_LIGHT_NO_SHADOWS;
    light.generation ^= 1ull << 62;
}

// The scene as one light's passes see it: only the instances in its reach, bounds
// recomputed, and a geometry generation that changes exactly when one of those instances
// (or a mesh) changes, so moving an instance elsewhere keeps this light's cache. A hidden
// receiver (cull.hidden_receivers) is marked ANTUMBRA_INSTANCE_NO_RECEIVE, so what a plugin
// culls by the visible receivers (cube faces, a directional fit) leaves it out; it still
// casts. The generation hashes the instance's own flags: the marking changes no map.
struct LightSceneView {
    std::vector<antumbra_instance_data> instances;
    antumbra_scene_data data{};
};
void build_light_view(const antumbra_scene_data& scene, uint64_t mesh_generation, const LightCull& cull,
                      LightSceneView& out);

}  // namespace antumbra::core
