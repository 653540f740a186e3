// A batch's cube maps gathered into one cube-map array (cube_map_array.hpp), so its screen
// pass reads every point light's map from one unit by layer (map_technique.hpp:
// wants_maps_gathered / gather_maps_in_array, used by cubemap).
//
// What it keeps, copies and leaves:
//   - maps that already are distinct cubes of one array (the same lights frame after
//     frame, or a subset of them) stay there: nothing is allocated or copied;
//   - otherwise a new array of exactly the batch's count is made; a map about to be
//     re-drawn only moves (its old texels are not needed), a cached one is copied there
//     GPU-side (glCopyImageSubData, 6 faces), so a light whose map is cached is never
//     re-rendered for the move. Its old storage is released when no map uses it any more
//     (an array lives while one of its cubes is some light's map), so for the length of
//     the call both exist;
//   - a map's horizon band (horizon_band.hpp) stays its own: such a light is resolved by
//     its single render's program anyway (resolve_alone).
//
// Context rule: gather_cube_maps runs inside a plugin call's state scope on the thread of
// the current context; it leaves only state that scope restores.
#pragma once

#include "shadow/shadow_map_cube.hpp"

#include "gl/profiler.hpp"

#include <string>
#include <vector>

namespace antumbra::shadow {

// True when `maps` (allocated, one resolution and format) are at least two and not all
// distinct cubes of one array.
bool cube_maps_need_gathering(const std::vector<const CubeShadowMap*>& maps);

// Makes maps[k] cube k of a new array, copying the texels of those with !queued[k]; counts
// one pass ("cube_map_array") with one draw per copy. When GL cannot make the array (too
// many layers, no memory) nothing is moved: `gathered` false, `why` says why, and the
// batch resolves each light over its own rectangle as before. False with `error` only
// when a map's view of the array fails (that map then holds nothing and is never reused).
bool gather_cube_maps(const GladGLContext& gl, const std::vector<CubeShadowMap*>& maps,
                      const std::vector<bool>& queued, gl::PassProfiler& profiler, bool& gathered, std::string& why,
                      std::string& error);

}  // namespace antumbra::shadow
