// Light descriptions the tests build by hand. Pure CPU (the public header and glm only),
// so the reference tests can use them without GL or the sample host.
#pragma once

#include <antumbra/antumbra.h>

#include <glm/vec3.hpp>

namespace antumbra::test_support {

// A description of `type` with every other field zero.
antumbra_light_desc blank_light(antumbra_light_type type);
void set3(double out[3], const glm::dvec3& v);

antumbra_light_desc point_light(const glm::dvec3& position, double range = 0.0);
// `direction` (the way the light travels) is normalized.
antumbra_light_desc directional_light(const glm::dvec3& direction);
// Aimed from `position` at `target` (the direction normalized), cone half angle in radians.
antumbra_light_desc spot_light(const glm::dvec3& position, const glm::dvec3& target, double half_angle,
                               double range = 0.0);

}  // namespace antumbra::test_support
