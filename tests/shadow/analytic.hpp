// Exact shadows of boxes and spheres, for tests whose scenes are made of them: the
// segment from a surface point to the light either meets an occluder or not. Margins
// (grown or shrunk occluders) tell pixels far from every shadow edge from those near one.
#pragma once

#include "shadow/shadow_scene.hpp"

#include <antumbra/antumbra.h>

#include <glm/glm.hpp>

#include <vector>

namespace shadowtest {

struct Sphere {
    glm::dvec3 center;
    double radius;
};

struct Occluders {
    std::vector<antumbra::shadow::Box> boxes;
    std::vector<Sphere> spheres;
    // The same occluders grown by `margin` on every side (shrunk for a negative margin).
    Occluders grown(double margin) const;
};

// Whether the segment from p to the light (a ray against the light's direction for
// directional lights) meets an occluder beyond `start` (which skips p's own surface).
bool blocked(const Occluders& occluders, const glm::dvec3& p, const antumbra_light_desc& light, double start = 1e-4);

// 2D distance from a point to a convex polygon (0 inside).
double distance_to_convex(const glm::dvec2& p, const std::vector<glm::dvec2>& polygon);

}  // namespace shadowtest
