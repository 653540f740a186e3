// Cameras in the conventions of antumbra.h: column-major double matrices, GL clip space,
// window depth per ANTUMBRA_DEPTH_*.
#pragma once

#include "host/scene.hpp"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace antumbra::host {

struct Camera {
    std::string name = "view";
    glm::dmat4 view{1.0};
    glm::dmat4 projection{1.0};
    int width = 256;
    int height = 256;
    uint32_t depth_range = ANTUMBRA_DEPTH_NEGATIVE_ONE_TO_ONE;
    glm::dvec3 position() const;
};

glm::dmat4 look_at(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up = {0, 1, 0});
// Perspective projection; far <= 0 gives an infinite far plane. With
// ANTUMBRA_DEPTH_ZERO_TO_ONE the matrix is reversed-Z (near -> 1, far -> 0), the
// precision-friendly pairing engines use with glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE).
glm::dmat4 perspective(double fovy_radians, double aspect, double near_plane, double far_plane,
                       uint32_t depth_range = ANTUMBRA_DEPTH_NEGATIVE_ONE_TO_ONE);

// A camera looking at the scene from a direction given by azimuth/elevation (radians),
// framing its bounds; near/far derived from the bounds.
Camera orbit_camera(const Bounds& bounds, double azimuth, double elevation, int width, int height,
                    double distance_scale = 1.0);
// The views a benchmark averages over: front, side, high, and a close-up.
std::vector<Camera> standard_views(const Bounds& bounds, int width, int height);

}  // namespace antumbra::host
