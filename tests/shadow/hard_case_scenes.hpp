// The hard cases every newer technique is held to (docs/reliability.md): the camera inside
// a caster (an open shed it looks out of; a closed box), an area light grazing the receiver at 1.5
// degrees, the far plane cutting the floor and a shadow, an open mesh (a tilted quad),
// degenerate triangles mixed into a sphere, and a receiver 1e5 units from the origin.
// Each scene has one area light; a test may swap in the light type its technique takes.
#pragma once

#include "host/camera.hpp"
#include "host/scene.hpp"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace hardcases {

using antumbra::host::Camera;
using antumbra::host::Scene;

struct HardCase {
    std::string name;
    Scene scene;             // near the origin, where the (single-precision) reference is traced
    Camera camera;           // square, image x image
    glm::dvec3 offset{0.0};  // where the technique renders: the scene and camera moved by this
    Scene clean{};           // when set: the same scene without the defect, which must render alike
    // Receivers inside a closed caster whose lit outside lies in their plane (the box's inner
    // floor and the floor around it): one depth layer seen from the light cannot tell them
    // apart, so a filter wider than the wall's footprint reads the outside (pcss).
    bool enclosed_receivers = false;
};

std::vector<HardCase> hard_cases(int image);

// The case's scene and camera moved by its offset (unchanged when the offset is zero).
Scene placed_scene(const HardCase& hc);
Camera placed_camera(const HardCase& hc);

}  // namespace hardcases
