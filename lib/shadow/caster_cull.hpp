// Casters that cannot shadow any receiver from any point of a light, so a map need not
// draw them. The test is a separating face: when one face plane of a caster's world box
// has the whole light strictly on its outer side and every receiver on its closed outer
// side, no segment from a point of the light to a receiver enters the caster (a receiver
// lying in the plane is touched there only at itself, which occludes nothing). The caster
// counts among the receivers unless it lies in that plane itself (a floor, a wall, a quad:
// flat along the face's axis). The typical case is a ground plane under a lit scene: most
// of every map's texels, and no shadow on anything.
#pragma once

#include "shadow/shadow_scene.hpp"

#include <cstdint>
#include <vector>

namespace antumbra::shadow {

// One flag per scene instance (ShadowScene order): true where the instance casts and may
// shadow some receiver from some point of `light` (a box holding the whole light).
std::vector<bool> casters_that_may_shadow(const ShadowScene& scene, const Box& light);

// A signature of such flags for a map's cache key: equal flags, equal signatures; any
// change of a flag changes it (up to a 64-bit hash's collisions).
uint64_t flags_signature(const std::vector<bool>& flags);

}  // namespace antumbra::shadow
