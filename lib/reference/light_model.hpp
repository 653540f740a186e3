// An antumbra_light_desc as the reference uses it: checked, normalized, with the frame
// of an area light's emitting surface and a map from the unit square onto that surface.
#ifndef ANTUMBRA_REFERENCE_LIGHT_MODEL_HPP
#define ANTUMBRA_REFERENCE_LIGHT_MODEL_HPP

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <antumbra/antumbra.h>

namespace antumbra::reference {

struct LightModel {
    antumbra_light_type type = ANTUMBRA_LIGHT_NONE;
    bool casts_shadows = true;
    glm::dvec3 position{0.0};   // world; centre of area lights
    glm::dvec3 direction{0.0};  // unit: travel direction (directional), cone axis (spot),
                                // emitting-side normal (rect, disc)
    // Frame of rect and disc lights: (right, up, direction) is right-handed, so a light
    // facing +z with up +y has right +x.
    glm::dvec3 up{0.0};
    glm::dvec3 right{0.0};
    double range = 0.0;         // 0 = unlimited
    double cos_spot_angle = -1.0;
    double width = 0.0;         // rect: full size along right
    double height = 0.0;        // rect: full size along up
    double radius = 0.0;        // disc, sphere

    bool is_area() const;
    // A point of the emitting surface, uniformly distributed by area when (u, v) is
    // uniform on [0, 1)^2, and preserving stratification of the square.
    glm::dvec3 surface_point(glm::dvec2 uv) const;
};

// Checks a light as antumbra_light_create does (type, finite fields, non-zero direction
// where used, spot_angle in (0, pi/2), sizes > 0, range >= 0) and normalizes it: unit
// direction; for a rect light its up projected perpendicular to direction, a zero up
// meaning the ABI's rule (world +Y, or +Z when |direction.y| > 0.9); for a disc light
// always that rule. Throws std::invalid_argument naming the field at fault.
LightModel make_light_model(const antumbra_light_desc& desc);

}  // namespace antumbra::reference

#endif
