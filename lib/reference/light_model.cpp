#include "reference/light_model.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

#include "reference/sampling.hpp"

namespace antumbra::reference {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool finite3(const double v[3]) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

[[noreturn]] void refuse(const std::string& why) { throw std::invalid_argument("reference light: " + why); }

}  // namespace

bool LightModel::is_area() const {
    return type == ANTUMBRA_LIGHT_AREA_RECT || type == ANTUMBRA_LIGHT_AREA_DISC || type == ANTUMBRA_LIGHT_AREA_SPHERE;
}

glm::dvec3 LightModel::surface_point(glm::dvec2 uv) const {
    switch (type) {
    case ANTUMBRA_LIGHT_AREA_RECT:
        return position + (uv.x - 0.5) * width * right + (uv.y - 0.5) * height * up;
    case ANTUMBRA_LIGHT_AREA_DISC: {
        const glm::dvec2 d = concentric_disc(uv);
        return position + radius * (d.x * right + d.y * up);
    }
    case ANTUMBRA_LIGHT_AREA_SPHERE:
        return position + radius * uniform_sphere(uv);
    default:
        return position;
    }
}

LightModel make_light_model(const antumbra_light_desc& desc) {
    if (desc.type == ANTUMBRA_LIGHT_NONE || desc.type >= ANTUMBRA_LIGHT_TYPE_COUNT)
        refuse("unknown type " + std::to_string(desc.type));
    if (desc.flags & ~uint32_t(ANTUMBRA_LIGHT_NO_SHADOWS)) refuse("unknown bits in flags");
    if (!finite3(desc.position) || !finite3(desc.direction) || !finite3(desc.up) || !std::isfinite(desc.range) ||
        !std::isfinite(desc.spot_angle) || !std::isfinite(desc.size[0]) || !std::isfinite(desc.size[1]))
        refuse("a field is NaN or Inf");
    if (desc.range < 0.0) refuse("range is negative");

    LightModel light;
    light.type = desc.type;
    light.casts_shadows = (desc.flags & ANTUMBRA_LIGHT_NO_SHADOWS) == 0;
    light.position = glm::dvec3(desc.position[0], desc.position[1], desc.position[2]);
    light.range = desc.range;

    const bool uses_direction = desc.type == ANTUMBRA_LIGHT_DIRECTIONAL || desc.type == ANTUMBRA_LIGHT_SPOT ||
                                desc.type == ANTUMBRA_LIGHT_AREA_RECT || desc.type == ANTUMBRA_LIGHT_AREA_DISC;
    if (uses_direction) {
        const glm::dvec3 direction(desc.direction[0], desc.direction[1], desc.direction[2]);
        const double length = glm::length(direction);
        if (!(length > 0.0)) refuse("direction is zero");
        light.direction = direction / length;
    }
    if (desc.type == ANTUMBRA_LIGHT_SPOT) {
        if (!(desc.spot_angle > 0.0 && desc.spot_angle < kPi / 2)) refuse("spot_angle is not in (0, pi/2)");
        light.cos_spot_angle = std::cos(desc.spot_angle);
    }
    if (light.is_area() && !(desc.size[0] > 0.0)) refuse("an area light needs size[0] > 0");
    if (desc.type == ANTUMBRA_LIGHT_AREA_RECT && !(desc.size[1] > 0.0)) refuse("a rect light needs size[1] > 0");
    light.width = desc.size[0];
    light.height = desc.size[1];
    light.radius = desc.size[0];

    if (desc.type == ANTUMBRA_LIGHT_AREA_RECT || desc.type == ANTUMBRA_LIGHT_AREA_DISC) {
        // A disc is symmetric about its normal, so its frame only orders the samples and
        // always follows the fixed rule; a rect's up is the host's.
        glm::dvec3 up(desc.up[0], desc.up[1], desc.up[2]);
        if (desc.type == ANTUMBRA_LIGHT_AREA_DISC || glm::length(up) == 0.0)
            up = std::fabs(light.direction.y) > 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
        up -= glm::dot(up, light.direction) * light.direction;
        const double length = glm::length(up);
        if (!(length > 1e-12)) refuse("up is parallel to direction");
        light.up = up / length;
        light.right = glm::cross(light.up, light.direction);
    }
    return light;
}

}  // namespace antumbra::reference
