// Cube-face culling: a point light whose casters all lie on one side draws only the faces
// that hold both a caster and a receiver the camera sees, and its mask is the six-face mask
// bit for bit, for every fill method and filter. The light at the origin sits 2 above a
// floor that only receives (NO_CAST); the one caster, a box on the floor at +x, lies in
// the +x and -y faces only (x in [1, 1.5], y in [-2, -1], |z| <= 0.25), and its shadow
// crosses the border between them (x = 2 on the floor).
#include <catch2/catch.hpp>

#include "harness.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>
#include <string>
#include <vector>

using namespace shadowtest;

namespace {

Scene one_sided_scene() {
    Scene s;
    const uint32_t floor = s.add_mesh(antumbra::host::make_plane(8.0, 8));
    s.add_instance(floor, glm::translate(glm::dmat4(1.0), {0.0, -2.0, 0.0}), glm::vec3(0.8f), "floor",
                   ANTUMBRA_INSTANCE_NO_CAST);
    const uint32_t box = s.add_mesh(antumbra::host::make_box({0.25, 0.5, 0.25}));
    s.add_instance(box, glm::translate(glm::dmat4(1.0), {1.25, -1.5, 0.0}), glm::vec3(0.7f), "box");
    s.lights.push_back(point_light({0.0, 0.0, 0.0}, 12.0));
    return s;
}

struct View {
    const char* what;
    Camera camera;
    std::vector<std::string> faces;  // the faces six_passes must draw, in GL order
};

std::vector<View> views(int size) {
    return {
        // The whole floor: receivers in every face below the horizon, casters in +x and -y.
        {"overview", look_camera({0.0, 7.0, 7.0}, {0.0, -2.0, 0.0}, size, 1.2), {"+x", "-y"}},
        // The floor beyond the border at x = 2 only, where the shadow continues in +x: -y is
        // still read there, across the border, by the filter.
        // (Looking straight down from 0.8 above at x = 2.25 it sees x in [2.003, 2.497], all in
        // the box's shadow.)
        {"beyond the border",
         look_camera({2.25, -1.2, 0.0}, {2.25, -2.0, 0.0}, size, 0.6, 0.05, 100.0, {1.0, 0.0, 0.0}),
         {"+x", "-y"}},
        // The floor at -x, far from the caster: no face needs drawing.
        {"away from the caster", look_camera({-4.0, 1.0, 0.0}, {-7.0, -2.0, 0.0}, size, 0.6), {}},
    };
}

std::vector<std::string> face_passes(const Frame& f) {
    std::vector<std::string> faces;
    for (uint32_t p = 0; p < f.stats.pass_count && p < ANTUMBRA_MAX_PASSES; ++p) {
        const std::string name = f.stats.passes[p].name;
        if (name.rfind("cube_face_", 0) == 0) faces.push_back(name.substr(10));
    }
    return faces;
}

std::string joined(const std::vector<std::string>& faces) {
    std::string s;
    for (const std::string& f : faces) s += f;
    return s;
}

// The library's light culling would skip the light outright where no caster stands
// between it and what the camera sees; these tests are about the faces of a light it keeps.
void without_light_culling(Technique& t) {
    REQUIRE(antumbra_technique_set_culling(t.get(), ANTUMBRA_CULLING_OFF) == ANTUMBRA_OK);
}

size_t shadowed(const Frame& f) {
    size_t n = 0;
    for (size_t i = 0; i < f.visibility.size(); ++i) n += !f.background(i) && f.visibility[i] < 0.5f;
    return n;
}

}  // namespace

TEST_CASE("a point light with casters on one side draws only the faces that can shadow a visible receiver",
          "[cubemap][face_culling]") {
    World world(one_sided_scene());
    for (const View& view : views(128)) {
        for (int method = 0; method < 3; ++method) {
            for (int filter : {0, 2}) {
                INFO(view.what << ", fill method " << method << ", filter " << filter);
                Technique culled("cubemap"), six("cubemap");
                for (Technique* t : {&culled, &six}) {
                    t->set("fill_method", method).set("filter", filter).set("resolution", 128);
                    without_light_culling(*t);
                }
                six.set("face_culling", 0);
                const Frame a = render(world, culled, world.light(), view.camera);
                const Frame b = render(world, six, world.light(), view.camera);
                REQUIRE(a.visibility.size() == b.visibility.size());
                CHECK(std::memcmp(a.visibility.data(), b.visibility.data(), a.visibility.size() * sizeof(float)) ==
                      0);
                if (method == 0) {
                    CHECK(face_passes(a) == view.faces);
                    CHECK(face_passes(b).size() == 6);
                    CHECK(a.stats.pass_count == view.faces.size() + 1);  // and the resolve
                } else {
                    const std::string prefix = method == 1 ? "cube_fanout" : "cube_invocations";
                    if (view.faces.empty()) {
                        CHECK(a.stats.pass_count == 1);  // the resolve alone: the map is only cleared
                    } else {
                        CHECK(a.stats.pass_count == 2);
                        CHECK(std::string(a.stats.passes[0].name) == prefix + " " + joined(view.faces));
                    }
                    CHECK(std::string(b.stats.passes[0].name) == prefix + " +x-x+y-y+z-z");
                }
                // The comparison means something: the overview sees the box's shadow.
                if (std::string(view.what) != "away from the caster") CHECK(shadowed(a) > 50);
            }
        }
    }
}

TEST_CASE("a culled cube map is reused for cameras needing no other face and redrawn for one that does",
          "[cubemap][face_culling][light_cache]") {
    World world(one_sided_scene());
    const std::vector<View> v = views(96);
    const View &overview = v[0], &away = v[2];
    Technique t("cubemap");
    t.set("resolution", 128);
    without_light_culling(t);
    const Frame f0 = render(world, t, world.light(), away.camera);      // draws no face
    const Frame f1 = render(world, t, world.light(), overview.camera);  // needs +x and -y
    const Frame f2 = render(world, t, world.light(), away.camera);      // holds more than it needs
    const Frame f3 = render(world, t, world.light(), overview.camera);
    CHECK(f0.stats.cached == 0);
    CHECK(face_passes(f0).empty());
    CHECK(f1.stats.cached == 0);
    CHECK(face_passes(f1) == overview.faces);
    CHECK(f2.stats.cached == 1);
    CHECK(f3.stats.cached == 1);
    Technique six("cubemap");
    six.set("resolution", 128).set("face_culling", 0);
    without_light_culling(six);
    const Frame ref = render(world, six, world.light(), overview.camera);
    CHECK(std::memcmp(f3.visibility.data(), ref.visibility.data(), ref.visibility.size() * sizeof(float)) == 0);
}

TEST_CASE("a light inside a room seen from inside: the culled mask equals six faces across face borders",
          "[cubemap][face_culling]") {
    // A spherical room around the light, spheres whose shadows fall across the +x/-z and
    // +x/+y borders of the cube, and cameras near the wall looking across the room at those
    // shadows, the light outside their view: each sees part of the room, so some faces hold
    // no visible receiver. (A camera that has the light in view, or stands behind it, sees a
    // frustum that reaches round the light within the room's box, and every face is drawn:
    // receivers are boxes.)
    Scene s;
    const uint32_t wall = s.add_mesh(antumbra::host::make_uv_sphere(3.0, 64, 128));
    s.add_instance(wall, glm::dmat4(1.0), glm::vec3(0.8f), "room");
    const uint32_t sphere = s.add_mesh(antumbra::host::make_uv_sphere(0.3, 24, 48));
    for (const glm::dvec3& c : {glm::dvec3(1.2, 0.1, -0.3), glm::dvec3(1.1, 0.05, -1.1), glm::dvec3(1.2, 1.15, -0.6)})
        s.add_instance(sphere, glm::translate(glm::dmat4(1.0), c), glm::vec3(0.7f), "sphere");
    s.lights.push_back(point_light({0.0, 0.0, 0.0}));
    World world(std::move(s));
    size_t fewer_than_six = 0, shadow_pixels = 0;
    const std::vector<std::pair<glm::dvec3, glm::dvec3>> eyes_targets = {
        {{0.0, 0.0, 2.5}, {2.5, 0.0, -1.0}}, {{0.0, 0.3, 2.4}, {2.2, 1.6, -1.2}}, {{-0.5, 2.3, 1.0}, {2.4, 0.8, -1.4}}};
    for (const auto& [eye, target] : eyes_targets) {
        const Camera cam = look_camera(eye, target, 96, 0.7, 0.05, 20.0);
        for (int method : {0, 1}) {
            for (int filter : {0, 2}) {
                INFO("eye " << eye.x << "," << eye.y << "," << eye.z << ", method " << method << ", filter " << filter);
                Technique culled("cubemap"), six("cubemap");
                for (Technique* t : {&culled, &six}) {
                    t->set("fill_method", method).set("filter", filter).set("resolution", 256);
                    without_light_culling(*t);
                }
                six.set("face_culling", 0);
                const Frame a = render(world, culled, world.light(), cam);
                const Frame b = render(world, six, world.light(), cam);
                CHECK(std::memcmp(a.visibility.data(), b.visibility.data(), a.visibility.size() * sizeof(float)) ==
                      0);
                if (method == 0) fewer_than_six += face_passes(a).size() < 6;
                shadow_pixels += shadowed(a);
            }
        }
    }
    CHECK(fewer_than_six > 0);   // the culling did cull somewhere
    CHECK(shadow_pixels > 100);  // and the shadows across the borders are in view
}
