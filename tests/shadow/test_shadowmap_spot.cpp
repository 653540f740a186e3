// Spot lights: zero outside the cone and beyond the range, light inside it, and shadows
// inside the cone where the exact shadow of a sphere says, with nothing leaking across
// the cone's edge either way.
#include <catch2/catch.hpp>

#include "analytic.hpp"
#include "harness.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

using namespace shadowtest;

namespace {

struct SpotScene {
    Scene scene;
    Occluders occluders;
    glm::dvec3 position{0.4, 2.5, 0.3};
    glm::dvec3 axis;
    double angle = 0.45;
};

SpotScene spot_scene(double range) {
    SpotScene s;
    const uint32_t plane = s.scene.add_mesh(antumbra::host::make_plane(3.0, 8));
    s.scene.add_instance(plane, glm::dmat4(1.0), glm::vec3(0.8f), "ground");
    const uint32_t sphere = s.scene.add_mesh(antumbra::host::make_uv_sphere(0.3, 48, 96));
    const glm::dvec3 c(0.1, 0.8, 0.0);
    s.scene.add_instance(sphere, glm::translate(glm::dmat4(1.0), c), glm::vec3(0.7f), "sphere");
    s.occluders.spheres.push_back({c, 0.3});
    const glm::dvec3 target(-0.3, 0.0, -0.2);
    s.axis = glm::normalize(target - s.position);
    s.scene.lights.push_back(spot_light(s.position, target, s.angle, range));
    return s;
}

struct ConeCount {
    size_t outside = 0, outside_lit = 0, inside_lit_expected = 0, inside_wrong = 0, shadow_expected = 0,
           shadow_wrong = 0;
};

// Classifies ground pixels by their angle to the spot's axis with a margin of `margin`
// radians, and by the exact sphere shadow grown/shrunk by `edge` world units.
ConeCount count_cone(const SpotScene& s, const Frame& f, double margin, double edge, double range) {
    ConeCount c;
    const Occluders grown = s.occluders.grown(edge), shrunk = s.occluders.grown(-edge);
    for (size_t i = 0; i < f.visibility.size(); ++i) {
        if (f.instance[i] != 0) continue;
        const glm::dvec3 l = f.world[i] - s.position;
        const double angle = std::acos(std::clamp(glm::dot(glm::normalize(l), s.axis), -1.0, 1.0));
        const double dist = glm::length(l);
        const bool beyond_range = range > 0 && dist > range * (1 + 1e-3);
        const float v = f.visibility[i];
        if (angle > s.angle + margin || beyond_range) {
            ++c.outside;
            c.outside_lit += v != 0.0f;
        } else if (angle < s.angle - margin && (range <= 0 || dist < range * (1 - 1e-3))) {
            if (!blocked(grown, f.world[i], s.scene.lights[0])) {
                ++c.inside_lit_expected;
                c.inside_wrong += v < 0.5f;
            } else if (blocked(shrunk, f.world[i], s.scene.lights[0])) {
                ++c.shadow_expected;
                c.shadow_wrong += v >= 0.5f;
            }
        }
    }
    return c;
}

}  // namespace

TEST_CASE("spot light: dark outside the cone and beyond range, lit and shadowed inside as the exact shadow",
          "[shadowmap][spot]") {
    for (double range : {0.0, 2.9}) {
        INFO("range " << range);
        SpotScene s = spot_scene(range);
        World world(s.scene);
        Technique t("shadowmap");
        const Camera cam = look_camera({2.5, 4.5, 3.0}, {0, 0, 0}, 224);
        const Frame f = render(world, t, world.light(), cam);
        save_mask("spot_range_" + std::to_string(int(range * 10)), f);
        // A pixel spans about 0.03 world units here; the margin keeps pixels the
        // depth-reconstructed position may put on either side of the edge out.
        const double texel_at_ground = 2.0 * 2.5 * std::tan(s.angle) / t.param("resolution");
        const ConeCount c = count_cone(s, f, 2e-3, 3.0 * texel_at_ground + 2e-3, range);
        INFO("outside " << c.outside << " (lit " << c.outside_lit << "), lit inside " << c.inside_lit_expected
                        << " (wrong " << c.inside_wrong << "), shadow inside " << c.shadow_expected << " (wrong "
                        << c.shadow_wrong << ")");
        REQUIRE(c.outside > 2000);
        REQUIRE(c.inside_lit_expected > 2000);
        REQUIRE(c.shadow_expected > 500);
        CHECK(c.outside_lit == 0);
        CHECK(c.inside_wrong == 0);
        CHECK(c.shadow_wrong == 0);
    }
}

TEST_CASE("a spot light with NO_SHADOWS lights its whole cone and runs no shadow pass", "[shadowmap][spot]") {
    SpotScene s = spot_scene(0.0);
    s.scene.lights[0].flags = ANTUMBRA_LIGHT_NO_SHADOWS;
    World world(s.scene);
    Technique t("shadowmap");
    const Camera cam = look_camera({2.5, 4.5, 3.0}, {0, 0, 0}, 128);
    const Frame f = render(world, t, world.light(), cam);
    s.occluders = Occluders{};  // nothing casts
    const ConeCount c = count_cone(s, f, 2e-3, 0.0, 0.0);
    CHECK(c.outside_lit == 0);
    CHECK(c.inside_wrong == 0);
    CHECK(c.inside_lit_expected > 1000);
    for (uint32_t p = 0; p < f.stats.pass_count; ++p) CHECK(std::string(f.stats.passes[p].name) != "shadow_map");
    CHECK(f.stats.gpu_memory_bytes == 0);
}

TEST_CASE("spot light: a caster near the light and off its axis stays in the map (near plane by axial depth)",
          "[shadowmap][spot]") {
    // A thin plate 0.3 below a wide spot pointing straight down, 0.17-0.3 off the axis: its
    // nearest point is 0.343 from the light but only 0.298 along the axis. A near plane
    // taken from the distance (0.9 x 0.343 = 0.309) clipped the whole plate out of the map,
    // and its shadow on the ground with it.
    SpotScene s;
    s.position = {0.0, 2.5, 0.0};
    s.angle = 0.72;
    const glm::dvec3 target(0.0, 0.0, 0.0);
    s.axis = glm::normalize(target - s.position);
    const uint32_t plane = s.scene.add_mesh(antumbra::host::make_plane(3.0, 8));
    s.scene.add_instance(plane, glm::dmat4(1.0), glm::vec3(0.8f), "ground");
    const glm::dvec3 half(0.065, 0.002, 0.3), centre(0.235, 2.2, 0.0);
    s.scene.add_instance(s.scene.add_mesh(antumbra::host::make_box(half)), glm::translate(glm::dmat4(1.0), centre),
                         glm::vec3(0.7f), "plate");
    // The exact occluder is the plate made thicker, so that shrunk by the edge margin (which
    // would empty a 0.004-thick box) it still blocks what the plate blocks (rays from the
    // light through it cross the plate: checked for its corners); grown it bounds the plate.
    const glm::dvec3 analytic_half(half.x, 0.02, half.z);
    antumbra::shadow::Box box;
    box.add(centre - analytic_half);
    box.add(centre + analytic_half);
    s.occluders.boxes.push_back(box);
    s.scene.lights.push_back(spot_light(s.position, target, s.angle, 0.0));
    World world(s.scene);
    Technique t("shadowmap");
    const Camera cam = look_camera({2.5, 4.5, 3.0}, {0, 0, 0}, 160);
    const Frame f = render(world, t, world.light(), cam);
    save_mask("spot_near_plate", f);
    const double texel_at_ground = 2.0 * 2.5 * std::tan(s.angle) / t.param("resolution");
    const ConeCount c = count_cone(s, f, 2e-3, 3.0 * texel_at_ground + 2e-3, 0.0);
    INFO("lit inside " << c.inside_lit_expected << " (wrong " << c.inside_wrong << "), shadow inside "
                       << c.shadow_expected << " (wrong " << c.shadow_wrong << ")");
    REQUIRE(c.shadow_expected > 300);
    CHECK(c.shadow_wrong == 0);
    CHECK(c.inside_wrong == 0);
}
