#include "host/camera.hpp"

#include <algorithm>
#include <cmath>

namespace antumbra::host {

glm::dvec3 Camera::position() const { return glm::dvec3(glm::inverse(view)[3]); }

glm::dmat4 look_at(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up) {
    const glm::dvec3 f = glm::normalize(target - eye);
    glm::dvec3 s = glm::cross(f, up);
    if (glm::length(s) < 1e-9) s = glm::cross(f, glm::dvec3(0, 0, 1));
    s = glm::normalize(s);
    const glm::dvec3 u = glm::cross(s, f);
    glm::dmat4 m(1.0);
    m[0][0] = s.x; m[1][0] = s.y; m[2][0] = s.z;
    m[0][1] = u.x; m[1][1] = u.y; m[2][1] = u.z;
    m[0][2] = -f.x; m[1][2] = -f.y; m[2][2] = -f.z;
    m[3][0] = -glm::dot(s, eye);
    m[3][1] = -glm::dot(u, eye);
    m[3][2] = glm::dot(f, eye);
    return m;
}

glm::dmat4 perspective(double fovy, double aspect, double n, double f, uint32_t depth_range) {
    const double t = 1.0 / std::tan(fovy * 0.5);
    glm::dmat4 p(0.0);
    p[0][0] = t / aspect;
    p[1][1] = t;
    p[2][3] = -1.0;
    const bool infinite = !(f > n);
    if (depth_range == ANTUMBRA_DEPTH_ZERO_TO_ONE) {
        // Reversed-Z: z_ndc = n / -z_view, 1 at the near plane, 0 at the far plane.
        p[2][2] = infinite ? 0.0 : n / (f - n);
        p[3][2] = infinite ? n : f * n / (f - n);
    } else {
        p[2][2] = infinite ? -1.0 : -(f + n) / (f - n);
        p[3][2] = infinite ? -2.0 * n : -2.0 * f * n / (f - n);
    }
    return p;
}

Camera orbit_camera(const Bounds& b, double azimuth, double elevation, int width, int height,
                    double distance_scale) {
    Camera c;
    c.width = width;
    c.height = height;
    const double r = std::max(b.radius(), 1e-3);
    const double fovy = 0.8;
    const double distance = distance_scale * r / std::sin(fovy * 0.5) * 0.62;
    const glm::dvec3 dir(std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
                         std::cos(elevation) * std::cos(azimuth));
    const glm::dvec3 target = b.center();
    const glm::dvec3 eye = target + dir * distance;
    c.view = look_at(eye, target);
    const double near_plane = std::max(distance - 1.5 * r, distance * 0.02);
    const double far_plane = distance + 1.5 * r;
    c.projection = perspective(fovy, double(width) / double(height), near_plane, far_plane);
    return c;
}

std::vector<Camera> standard_views(const Bounds& b, int width, int height) {
    std::vector<Camera> v;
    v.push_back(orbit_camera(b, 0.35, 0.45, width, height));
    v.back().name = "front";
    v.push_back(orbit_camera(b, 1.9, 0.35, width, height));
    v.back().name = "side";
    v.push_back(orbit_camera(b, -0.6, 1.05, width, height));
    v.back().name = "high";
    v.push_back(orbit_camera(b, 0.9, 0.3, width, height, 0.55));
    v.back().name = "close";
    return v;
}

}  // namespace antumbra::host
