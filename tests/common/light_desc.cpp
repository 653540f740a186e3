#include "light_desc.hpp"

#include <glm/geometric.hpp>

namespace antumbra::test_support {

antumbra_light_desc blank_light(antumbra_light_type type) {
    antumbra_light_desc d{};
    d.struct_size = sizeof d;
    d.type = type;
    return d;
}

void set3(double out[3], const glm::dvec3& v) {
    out[0] = v.x;
    out[1] = v.y;
    out[2] = v.z;
}

antumbra_light_desc point_light(const glm::dvec3& position, double range) {
    antumbra_light_desc d = blank_light(ANTUMBRA_LIGHT_POINT);
    set3(d.position, position);
    d.range = range;
    return d;
}

antumbra_light_desc directional_light(const glm::dvec3& direction) {
    antumbra_light_desc d = blank_light(ANTUMBRA_LIGHT_DIRECTIONAL);
    set3(d.direction, glm::normalize(direction));
    return d;
}

antumbra_light_desc spot_light(const glm::dvec3& position, const glm::dvec3& target, double half_angle,
                               double range) {
    antumbra_light_desc d = blank_light(ANTUMBRA_LIGHT_SPOT);
    set3(d.position, position);
    set3(d.direction, glm::normalize(target - position));
    d.spot_angle = half_angle;
    d.range = range;
    return d;
}

}  // namespace antumbra::test_support
