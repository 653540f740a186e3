#include "hard_cases.hpp"

#include "harness.hpp"
#include "scenes.hpp"

#include <glm/gtc/matrix_transform.hpp>

using namespace antumbra::host;

namespace volumes_test {

antumbra::host::GBufferOptions gbuffer_options_for(const HardCase& c) {
    antumbra::host::GBufferOptions o;
    if (c.camera.depth_range == ANTUMBRA_DEPTH_ZERO_TO_ONE) o.depth_format = GL_DEPTH32F_STENCIL8;
    return o;
}

namespace {

glm::dmat4 at(const glm::dvec3& p) { return glm::translate(glm::dmat4(1.0), p); }

// A vertical plane through `centre` facing `normal` (make_plane faces +y).
glm::dmat4 wall(const glm::dvec3& centre, const glm::dvec3& normal) {
    const glm::dvec3 y(0, 1, 0);
    const glm::dvec3 axis = glm::cross(y, normal);
    const double angle = std::acos(glm::clamp(glm::dot(y, glm::normalize(normal)), -1.0, 1.0));
    return glm::rotate(at(centre), angle, glm::length(axis) > 0 ? glm::normalize(axis) : glm::dvec3(1, 0, 0));
}

Scene slab_scene(const antumbra_light_desc& light) {
    Scene s;
    s.name = "slab";
    s.add_instance(s.add_mesh(make_plane(6.0, 6)), glm::dmat4(1.0), glm::vec3(0.8f), "ground");
    s.add_instance(s.add_mesh(make_box({1.2, 0.05, 1.2})), at({0.0, 2.2, 0.0}), glm::vec3(0.7f), "slab");
    s.add_instance(s.add_mesh(make_box({0.25, 0.6, 0.25})), at({2.6, 0.6, 1.6}), glm::vec3(0.7f), "pillar");
    s.lights = {light};
    return s;
}

}  // namespace

HardCase camera_inside_volume(int width, int height, bool directional) {
    HardCase c;
    c.name = directional ? "camera inside a volume (directional)" : "camera inside a volume (point)";
    c.scene = slab_scene(directional ? directional_light({0.1, -1.0, 0.05}) : point_light({0.3, 5.0, 0.2}));
    c.camera = camera_at({0.2, 1.0, 0.3}, {3.5, 0.0, 2.5}, width, height, 0.05, 20.0);
    c.eye_in_shadow = true;
    return c;
}

std::vector<HardCase> hard_cases(int width, int height) {
    std::vector<HardCase> out;
    out.push_back(camera_inside_volume(width, height, false));
    out.push_back(camera_inside_volume(width, height, true));

    {
        // The eye 0.2 outside the slab's shadow prism, the near plane 0.4 ahead inside it.
        HardCase c;
        c.name = "near plane cutting a volume";
        c.scene = slab_scene(directional_light({0.05, -1.0, 0.03}));
        c.camera = camera_at({1.45, 1.2, 0.0}, {-1.0, 0.0, 0.3}, width, height, 0.4, 20.0);
        out.push_back(std::move(c));
    }
    {
        HardCase c;
        c.name = "light between two occluders";
        Scene& s = c.scene;
        s.add_instance(s.add_mesh(make_plane(4.0, 4)), glm::dmat4(1.0), glm::vec3(0.8f), "ground");
        const uint32_t panel = s.add_mesh(make_plane(3.0, 2));
        s.add_instance(panel, wall({-3.0, 2.0, 0.0}, {1, 0, 0}), glm::vec3(0.8f), "left wall");
        s.add_instance(panel, wall({3.0, 2.0, 0.0}, {-1, 0, 0}), glm::vec3(0.8f), "right wall");
        const uint32_t block = s.add_mesh(make_box({0.3, 0.8, 0.5}));
        s.add_instance(block, at({-1.2, 0.8, 0.0}), glm::vec3(0.7f), "left block");
        s.add_instance(block, at({1.2, 0.8, 0.0}), glm::vec3(0.7f), "right block");
        s.lights = {point_light({0.0, 1.0, 0.2})};
        c.camera = camera_at({0.0, 3.5, 6.5}, {0.0, 0.8, 0.0}, width, height, 0.1, 30.0);
        out.push_back(std::move(c));
    }
    {
        // Light travelling almost along the wall (3.3 degrees off it): long shadows on it.
        HardCase c;
        c.name = "light grazing a wall";
        Scene& s = c.scene;
        s.add_instance(s.add_mesh(make_plane(4.0, 4)), glm::dmat4(1.0), glm::vec3(0.8f), "ground");
        s.add_instance(s.add_mesh(make_plane(3.0, 3)), wall({0.0, 3.0, -1.0}, {0, 0, 1}), glm::vec3(0.8f), "wall");
        s.add_instance(s.add_mesh(make_box({0.2, 0.2, 0.2})), at({-1.5, 1.2, -0.6}), glm::vec3(0.7f), "cube");
        s.add_instance(s.add_mesh(make_uv_sphere(0.25, 10, 20)), at({-2.2, 2.4, -0.5}), glm::vec3(0.7f), "ball");
        s.lights = {directional_light({1.0, -0.25, -0.06})};
        c.camera = camera_at({0.5, 2.0, 5.0}, {0.5, 1.5, -1.0}, width, height, 0.1, 30.0);
        out.push_back(std::move(c));
    }
    {
        // The caster is beyond the far plane (about 10 away, far = 7.5); the light behind it
        // throws its shadow forward onto ground the camera sees.
        HardCase c;
        c.name = "caster beyond the far plane";
        Scene& s = c.scene;
        s.add_instance(s.add_mesh(make_plane(8.0, 8)), glm::dmat4(1.0), glm::vec3(0.8f), "ground");
        s.add_instance(s.add_mesh(make_box({0.6, 0.6, 0.6})), at({0.0, 1.2, -4.0}), glm::vec3(0.7f), "far box");
        s.lights = {point_light({0.0, 3.5, -9.0})};
        c.camera = camera_at({0.0, 2.0, 6.0}, {0.0, 0.0, 0.0}, width, height, 0.1, 7.5);
        out.push_back(std::move(c));
    }
    {
        HardCase c;
        c.name = "scene 10^4 units from the origin";
        c.scene = blocks_scene();
        const glm::dvec3 offset(1.0e4, 30.0, -1.0e4);
        c.scene.translate(offset);
        c.camera = camera_at(glm::dvec3(1.2, 2.6, 3.4) + offset, glm::dvec3(0.0, 0.4, 0.0) + offset, width, height,
                             0.1, 20.0);
        out.push_back(std::move(c));
    }
    {
        // A point light inside a closed room (a box seen from inside): the room's
        // light-facing triangles alone would not bound its shadow, so every one casts.
        HardCase c;
        c.name = "light inside a closed mesh";
        Scene& s = c.scene;
        s.add_instance(s.add_mesh(make_box({3.0, 2.0, 3.0})), at({0.0, 2.0, 0.0}), glm::vec3(0.8f), "room");
        s.add_instance(s.add_mesh(make_box({0.6, 0.6, 0.6})), at({0.3, 0.6, -0.7}), glm::vec3(0.7f), "cube");
        s.add_instance(s.add_mesh(make_uv_sphere(0.5, 10, 20)), at({-1.0, 1.9, 0.4}), glm::vec3(0.7f), "ball");
        s.lights = {point_light({0.2, 3.2, 0.6})};
        c.camera = camera_at({2.2, 2.8, 2.6}, {-0.8, 0.0, -1.2}, width, height, 0.05, 30.0, ANTUMBRA_DEPTH_NEGATIVE_ONE_TO_ONE,
                             1.3);
        out.push_back(std::move(c));
    }
    {
        // The light inside a closed lantern, seen from outside: the lantern shadows the
        // whole ground, although none of its triangles faces the light from outside.
        HardCase c;
        c.name = "light inside a closed lantern";
        Scene& s = c.scene;
        s.add_instance(s.add_mesh(make_plane(5.0, 4)), glm::dmat4(1.0), glm::vec3(0.8f), "ground");
        s.add_instance(s.add_mesh(make_uv_sphere(0.4, 12, 24)), at({0.0, 1.5, 0.0}), glm::vec3(0.7f), "lantern");
        s.lights = {point_light({0.05, 1.55, -0.03})};
        c.camera = camera_at({2.5, 2.5, 3.5}, {0.0, 0.3, 0.0}, width, height, 0.1, 30.0);
        c.eye_in_shadow = true;  // everything outside the lantern is, the eye too
        out.push_back(std::move(c));
    }
    {
        // A parallel projection: no eye point, so volumes are extruded a finite length past
        // the scene and counted by z-fail.
        HardCase c;
        c.name = "orthographic camera";
        c.scene = blocks_scene();
        c.scene.lights = {directional_light({-0.35, -1.0, -0.45})};
        c.camera = camera_at({1.2, 2.6, 3.4}, {0.0, 0.4, 0.0}, width, height, 0.1, 20.0);
        const double half = 2.2, aspect = double(width) / double(height), n = 0.5, f = 12.0;
        glm::dmat4 p(1.0);
        p[0][0] = 1.0 / (half * aspect);
        p[1][1] = 1.0 / half;
        p[2][2] = -2.0 / (f - n);
        p[3][2] = -(f + n) / (f - n);
        c.camera.projection = p;
        out.push_back(std::move(c));
    }
    {
        HardCase c;
        c.name = "reversed-Z, infinite far plane";
        c.scene = blocks_scene();
        c.camera = camera_at({1.2, 2.6, 3.4}, {0.0, 0.4, 0.0}, width, height, 0.1, 0.0, ANTUMBRA_DEPTH_ZERO_TO_ONE);
        out.push_back(std::move(c));
    }
    return out;
}

}  // namespace volumes_test
