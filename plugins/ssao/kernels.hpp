// The sample patterns of the occlusion pass: fixed point sets (low-discrepancy, the same
// every run), turned per pixel in the shader by interleaved gradient noise. Fixed
// patterns make the output deterministic; the per-pixel turn trades banding for noise
// that the bilateral blur removes.
#pragma once

#include "settings.hpp"

#include <glm/glm.hpp>

#include <vector>

namespace ssao {

// `count` points for `method`: crytek, the unit ball; hemisphere, the +z half ball with
// cosine-distributed directions; thesis_disc, the unit disc (z = 0). Horizon uses none.
// Radii grow quadratically from 0.1 to 1, so more points lie near the centre, where
// contact occlusion is.
std::vector<glm::vec3> sample_kernel(Method method, int count);

}  // namespace ssao
