// Many 2D shadow maps filled by one layered caster pass: what a batch of lights whose maps
// must all be re-made (every light moved) draws instead of one caster pass per map.
//
// The maps stay separate ShadowMap2D objects (a technique's per-light cache keeps one per
// light), but the ones drawn together become layers of one shared GL_TEXTURE_2D_ARRAY
// (ShadowMap2D::use_layer) so that gl_Layer can route each caster instance to its map. A
// set of maps already in one array is drawn into it again (a frame later, the same lights
// moving: no allocation); otherwise a new array of exactly their count is made, and each
// map's previous storage is released once nothing uses it.
#pragma once

#include "shadow/shadow_map_2d.hpp"

#include <string>
#include <vector>

namespace antumbra::shadow {

// One map of a layered pass: the map (ensured for the pass's resolution and format), the
// light frustum it is drawn from and, optionally, its own caster flags (one per scene
// instance, caster_cull.hpp). All three must outlive the call.
struct LayeredMapDraw {
    ShadowMap2D* map = nullptr;
    const LightSpace* light = nullptr;
    const std::vector<bool>* may_cast = nullptr;
};

// Draws every map of `draws` with the depth its own ShadowMap2D::render would give, bit for
// bit: the same float matrices, caster culling per layer (frustum and flags), caster
// raster state, clears and depth clamp. Perspective and orthographic maps are drawn in
// separate passes (an orthographic map clamps depth); a group of one map is drawn by its
// own render(). Returns the number of caster passes issued, or -1 with `error` set when GL
// cannot make the array (the maps drawn by then are valid, the others hold nothing).
// Leaves GL state for the caller's state guard to restore (SSBO binding 0 included).
int render_layered(const GladGLContext& gl, const antumbra_scene_data& scene,
                   const std::vector<LayeredMapDraw>& draws, const BiasSettings& bias, gl::PassProfiler& profiler,
                   std::string& error);

}  // namespace antumbra::shadow
