#include "hard_case_scenes.hpp"

#include "light_desc.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace hardcases {

using antumbra::host::Mesh;
using antumbra::test_support::blank_light;
using antumbra::test_support::set3;

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

Camera camera(const glm::dvec3& eye, const glm::dvec3& target, int size, double fovy, double near_plane,
              double far_plane) {
    Camera c;
    c.width = c.height = size;
    c.view = antumbra::host::look_at(eye, target);
    c.projection = antumbra::host::perspective(fovy, 1.0, near_plane, far_plane);
    return c;
}

antumbra_light_desc area_light(antumbra_light_type type, const glm::dvec3& position, const glm::dvec3& target,
                               double size) {
    antumbra_light_desc l = blank_light(type);
    set3(l.position, position);
    set3(l.direction, glm::normalize(target - position));
    l.size[0] = size;
    l.size[1] = size * 0.7;
    return l;
}

Scene floor_scene(const char* name, double half_size = 3.0) {
    Scene s;
    s.name = name;
    s.add_instance(s.add_mesh(antumbra::host::make_plane(half_size, 6)), glm::dmat4(1.0), glm::vec3(0.8f), "floor");
    return s;
}

glm::dmat4 at(const glm::dvec3& p) { return glm::translate(glm::dmat4(1.0), p); }

// A box without its +z face: an open mesh one can stand inside and look out of.
Mesh open_shed(const glm::dvec3& half) {
    Mesh m = antumbra::host::make_box(half);
    m.name = "shed";
    m.indices.erase(m.indices.begin() + 24, m.indices.begin() + 30);  // face 4 of make_box is +z
    return m;
}

// A sphere with zero-area triangles mixed in: a repeated vertex, three collinear points and
// a triangle of one vertex three times, as exporters leave them.
Mesh sphere_with_degenerates(double radius) {
    Mesh m = antumbra::host::make_uv_sphere(radius, 10, 20);
    m.name = "degenerate_sphere";
    const uint32_t n = uint32_t(m.positions.size() / 3);
    for (uint32_t i = 0; i + 7 < n; i += 7) {
        m.indices.insert(m.indices.end(), {i, i, i + 1});
        m.indices.insert(m.indices.end(), {i + 2, i + 2, i + 2});
    }
    // Three collinear new vertices along a diameter.
    for (int k = 0; k < 3; ++k) {
        const float t = float(radius * (-0.5 + 0.5 * k));
        m.positions.insert(m.positions.end(), {t, 0.0f, 0.0f});
        m.normals.insert(m.normals.end(), {0.0f, 1.0f, 0.0f});
    }
    m.indices.insert(m.indices.end(), {n, n + 1, n + 2});
    return m;
}

}  // namespace

std::vector<HardCase> hard_cases(int image) {
    std::vector<HardCase> cases;
    {
        // Standing inside a shed that casts onto the floor under it; looking out of its open side.
        HardCase c{"camera inside a caster (an open shed)", floor_scene("shed"), {}};
        c.scene.add_instance(c.scene.add_mesh(open_shed({0.9, 0.6, 0.9})), at({0.0, 0.6, 0.0}), glm::vec3(0.6f), "shed");
        c.scene.lights = {area_light(ANTUMBRA_LIGHT_AREA_RECT, {0.4, 3.0, 2.6}, {0.0, 0.0, 0.5}, 0.8)};
        c.camera = camera({0.2, 0.7, -0.5}, {0.0, 0.1, 3.0}, image, 1.2, 0.05, 30.0);
        cases.push_back(std::move(c));
    }
    {
        // Inside a closed box: everything in view is the box's inside, shadowed by the box.
        HardCase c{"camera inside a closed caster (a box)", floor_scene("closed_box"), {}};
        c.scene.add_instance(c.scene.add_mesh(antumbra::host::make_box({1.0, 0.7, 1.0})), at({0.0, 0.7, 0.0}),
                             glm::vec3(0.6f), "box");
        c.scene.lights = {area_light(ANTUMBRA_LIGHT_AREA_DISC, {0.8, 3.5, 1.2}, {0.0, 0.0, 0.0}, 0.6)};
        c.camera = camera({0.2, 0.8, -0.4}, {0.5, 0.3, 0.9}, image, 1.2, 0.05, 30.0);
        c.enclosed_receivers = true;
        cases.push_back(std::move(c));
    }
    {
        // A disc 12 units away whose centre is 1.5 degrees above the floor (its rim 0.8-2.2).
        HardCase c{"light grazing the receiver at 1.5 degrees", floor_scene("grazing"), {}};
        c.scene.add_instance(c.scene.add_mesh(antumbra::host::make_box({0.3, 0.3, 0.3})), at({0.0, 0.3, 0.0}),
                             glm::vec3(0.6f), "box");
        const double e = 1.5 * kDegree;
        c.scene.lights = {area_light(ANTUMBRA_LIGHT_AREA_DISC, {12.0 * std::cos(e), 12.0 * std::sin(e), 0.0},
                                     {0.0, 0.0, 0.0}, 0.15)};
        c.camera = camera({-2.0, 2.5, 2.5}, {-0.5, 0.0, 0.0}, image, 1.0, 0.05, 30.0);
        cases.push_back(std::move(c));
    }
    {
        HardCase c{"far plane cutting the floor and the caster's shadow", floor_scene("far_cut"), {}};
        c.scene.add_instance(c.scene.add_mesh(antumbra::host::make_uv_sphere(0.4, 12, 24)), at({0.0, 0.8, -1.0}),
                             glm::vec3(0.6f), "sphere");
        c.scene.lights = {area_light(ANTUMBRA_LIGHT_AREA_SPHERE, {0.5, 3.0, 0.5}, {0.0, 0.0, -1.0}, 0.3)};
        c.camera = camera({0.0, 1.6, 3.0}, {0.0, 0.0, -1.5}, image, 0.9, 0.05, 4.6);
        cases.push_back(std::move(c));
    }
    {
        // A single-sided tilted quad: every edge is a boundary edge.
        HardCase c{"open mesh: a tilted quad", floor_scene("open_quad"), {}};
        const glm::dmat4 model = glm::rotate(at({0.2, 1.0, 0.0}), 30.0 * kDegree, glm::dvec3(1.0, 0.0, 0.3));
        c.scene.add_instance(c.scene.add_mesh(antumbra::host::make_plane(0.5, 1)), model, glm::vec3(0.6f), "quad");
        c.scene.lights = {area_light(ANTUMBRA_LIGHT_AREA_RECT, {-0.3, 3.2, 0.8}, {0.2, 0.0, 0.0}, 0.7)};
        c.camera = camera({2.2, 2.6, 2.8}, {0.0, 0.3, 0.0}, image, 0.9, 0.05, 30.0);
        cases.push_back(std::move(c));
    }
    {
        HardCase c{"degenerate triangles mixed into a sphere", floor_scene("degenerate"), {}};
        c.scene.add_instance(c.scene.add_mesh(sphere_with_degenerates(0.45)), at({0.0, 0.9, 0.0}), glm::vec3(0.6f),
                             "sphere");
        c.scene.lights = {area_light(ANTUMBRA_LIGHT_AREA_DISC, {0.6, 3.0, 0.4}, {0.0, 0.0, 0.0}, 0.5)};
        c.clean = floor_scene("degenerate_clean");
        c.clean.add_instance(c.clean.add_mesh(antumbra::host::make_uv_sphere(0.45, 10, 20)), at({0.0, 0.9, 0.0}),
                             glm::vec3(0.6f), "sphere");
        c.clean.lights = c.scene.lights;
        c.camera = camera({2.0, 2.4, 2.6}, {0.0, 0.3, 0.0}, image, 0.9, 0.05, 30.0);
        cases.push_back(std::move(c));
    }
    {
        HardCase c{"receiver 1e5 units from the origin", floor_scene("far_away"), {}};
        c.scene.add_instance(c.scene.add_mesh(antumbra::host::make_box({0.35, 0.5, 0.25})), at({-0.3, 0.5, 0.1}),
                             glm::vec3(0.6f), "box");
        c.scene.lights = {area_light(ANTUMBRA_LIGHT_AREA_RECT, {0.8, 3.0, 0.9}, {0.0, 0.0, 0.0}, 0.8)};
        c.camera = camera({2.0, 2.4, 2.6}, {0.0, 0.3, 0.0}, image, 0.9, 0.05, 30.0);
        c.offset = {61234.5, -17000.25, -83311.75};
        cases.push_back(std::move(c));
    }
    return cases;
}

Scene placed_scene(const HardCase& hc) {
    Scene s = hc.scene;
    if (hc.offset != glm::dvec3(0.0)) s.translate(hc.offset);
    return s;
}

Camera placed_camera(const HardCase& hc) {
    Camera c = hc.camera;
    c.view = c.view * glm::translate(glm::dmat4(1.0), -hc.offset);
    return c;
}

}  // namespace hardcases
