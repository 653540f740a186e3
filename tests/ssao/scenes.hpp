// The scenes the ssao tests use beyond tests/shadow's (default scene, models on a ground
// plane, the Cornell box): planes whose accessibility is known in closed form, and the
// halo scene.
#pragma once

#include "host/scene.hpp"

namespace ssaotest {

// The plane y = 0, 100 units wide.
antumbra::host::Scene open_plane();
// The floor y = 0 over x >= 0 and the wall x = 0 facing +x, 40 units each way.
antumbra::host::Scene floor_and_wall();
// The corner of three planes: floor y = 0, walls x = 0 and z = 0, over x, y, z >= 0.
antumbra::host::Scene three_plane_corner();
// The halo scene: spot (the cow) standing in a room corner (three_plane_corner), more
// than a metre from each wall, so it stands in front of a wall and of the corner.
antumbra::host::Scene halo_scene();

}  // namespace ssaotest
