#include "test_scenes.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

#include <unistd.h>

namespace antumbra::reference::testing {

using test_support::blank_light;
using test_support::set3;

namespace {

constexpr double kPi = 3.14159265358979323846;

void add_vertex(Mesh& mesh, const glm::dvec3& p) {
    mesh.positions.push_back(float(p.x));
    mesh.positions.push_back(float(p.y));
    mesh.positions.push_back(float(p.z));
}

Mesh quad(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
    Mesh mesh;
    for (const glm::dvec3& p : {a, b, c, d}) add_vertex(mesh, p);
    mesh.indices = {0, 1, 2, 0, 2, 3};
    return mesh;
}

}  // namespace

Mesh horizontal_rect(double x0, double x1, double z0, double z1, double height) {
    return quad({x0, height, z0}, {x0, height, z1}, {x1, height, z1}, {x1, height, z0});
}

Mesh wall_x(double at, double y0, double y1, double z0, double z1) {
    return quad({at, y0, z0}, {at, y1, z0}, {at, y1, z1}, {at, y0, z1});
}

Mesh wall_z(double at, double x0, double x1, double y0, double y1) {
    return quad({x0, y0, at}, {x1, y0, at}, {x1, y1, at}, {x0, y1, at});
}

Mesh horizontal_disc(const glm::dvec3& centre, double radius, int segments) {
    Mesh mesh;
    add_vertex(mesh, centre);
    for (int i = 0; i < segments; ++i) {
        const double phi = 2.0 * kPi * i / segments;
        add_vertex(mesh, centre + radius * glm::dvec3(std::cos(phi), 0.0, std::sin(phi)));
    }
    for (int i = 0; i < segments; ++i) {
        mesh.indices.push_back(0);
        mesh.indices.push_back(uint32_t(1 + i));
        mesh.indices.push_back(uint32_t(1 + (i + 1) % segments));
    }
    return mesh;
}

Mesh uv_sphere(const glm::dvec3& centre, double radius, int rings, int segments) {
    Mesh mesh;
    for (int r = 0; r <= rings; ++r) {
        const double theta = kPi * r / rings;
        for (int s = 0; s < segments; ++s) {
            const double phi = 2.0 * kPi * s / segments;
            add_vertex(mesh, centre + radius * glm::dvec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                                                          std::sin(theta) * std::sin(phi)));
        }
    }
    auto at = [segments](int r, int s) { return uint32_t(r * segments + (s % segments)); };
    for (int r = 0; r < rings; ++r) {
        for (int s = 0; s < segments; ++s) {
            // The pole rows collapse to one point; their degenerate half of each quad is left out.
            if (r != 0) mesh.indices.insert(mesh.indices.end(), {at(r, s), at(r, s + 1), at(r + 1, s)});
            if (r != rings - 1) mesh.indices.insert(mesh.indices.end(), {at(r, s + 1), at(r + 1, s + 1), at(r + 1, s)});
        }
    }
    return mesh;
}

double inner_radius(const Mesh& mesh, const glm::dvec3& centre) {
    double least = std::numeric_limits<double>::infinity();
    auto vertex = [&mesh](uint32_t i) {
        return glm::dvec3(mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]);
    };
    for (size_t t = 0; t < mesh.indices.size(); t += 3) {
        const glm::dvec3 a = vertex(mesh.indices[t]), b = vertex(mesh.indices[t + 1]), c = vertex(mesh.indices[t + 2]);
        const glm::dvec3 n = glm::cross(b - a, c - a);
        const double length = glm::length(n);
        if (length < 1e-12) continue;
        least = std::min(least, std::fabs(glm::dot(n / length, centre - a)));
    }
    return least;
}

Mesh box(const glm::dvec3& lo, const glm::dvec3& hi) {
    Mesh mesh;
    for (int i = 0; i < 8; ++i) add_vertex(mesh, {(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
    mesh.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                    2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    return mesh;
}

Camera top_down_camera(double cx, double cz, double half, int size, double eye_height) {
    Camera camera;
    camera.view = glm::lookAt(glm::dvec3(cx, eye_height, cz), glm::dvec3(cx, 0.0, cz), glm::dvec3(0.0, 0.0, -1.0));
    camera.projection = glm::ortho(-half, half, -half, half, 1.0, 2.0 * eye_height);
    camera.width = size;
    camera.height = size;
    return camera;
}

glm::dvec3 top_down_pixel_point(double cx, double cz, double half, int size, int x, int y) {
    const double step = 2.0 * half / size;
    return {cx - half + (x + 0.5) * step, 0.0, cz + half - (y + 0.5) * step};
}

antumbra_light_desc directional_light(const glm::dvec3& travel_direction) {
    antumbra_light_desc light = blank_light(ANTUMBRA_LIGHT_DIRECTIONAL);
    set3(light.direction, travel_direction);
    return light;
}

antumbra_light_desc spot_light(const glm::dvec3& position, const glm::dvec3& axis, double half_angle) {
    antumbra_light_desc light = blank_light(ANTUMBRA_LIGHT_SPOT);
    set3(light.position, position);
    set3(light.direction, axis);
    light.spot_angle = half_angle;
    return light;
}

antumbra_light_desc rect_light(const glm::dvec3& centre, const glm::dvec3& facing, const glm::dvec3& up, double width,
                               double height) {
    antumbra_light_desc light = blank_light(ANTUMBRA_LIGHT_AREA_RECT);
    set3(light.position, centre);
    set3(light.direction, facing);
    set3(light.up, up);
    light.size[0] = width;
    light.size[1] = height;
    return light;
}

antumbra_light_desc disc_light(const glm::dvec3& centre, const glm::dvec3& facing, double radius) {
    antumbra_light_desc light = blank_light(ANTUMBRA_LIGHT_AREA_DISC);
    set3(light.position, centre);
    set3(light.direction, facing);
    light.size[0] = radius;
    return light;
}

antumbra_light_desc sphere_light(const glm::dvec3& centre, double radius) {
    antumbra_light_desc light = blank_light(ANTUMBRA_LIGHT_AREA_SPHERE);
    set3(light.position, centre);
    light.size[0] = radius;
    return light;
}

VisibilityImage eight_pixel_reference() {
    VisibilityImage r;
    r.width = 4;
    r.height = 2;
    r.value = {1, 1, 0, 0, 0, 1, 1, 0};
    r.pixel_class = {PixelClass::background,  PixelClass::front_facing, PixelClass::front_facing,
                     PixelClass::front_facing, PixelClass::back_facing,  PixelClass::front_facing,
                     PixelClass::front_facing, PixelClass::front_facing};
    r.instance = {kNoInstance, 0, 0, 0, 1, 1, 1, 1};
    r.triangle = {kNoTriangle, 0, 1, 2, 0, 1, 2, 3};
    return r;
}

Settings test_settings() {
    Settings settings;
    settings.threads = 2;
    settings.progress = false;
    return settings;
}

TemporaryDirectory::TemporaryDirectory() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("antumbra-reference-test-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
}

TemporaryDirectory::~TemporaryDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
}

}  // namespace antumbra::reference::testing
