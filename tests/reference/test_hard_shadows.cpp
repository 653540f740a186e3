// Hard shadows of a sphere over a plane, against the shadow computed in closed form.
//
// The sphere is a latitude/longitude mesh: a convex polytope between the ball of its
// inner radius R_in (measured from the mesh) and the ball of radius R. A floor point is
// certainly shadowed when its ray or segment to the light passes within R_in of the centre
// and certainly lit when it passes farther than R (+1e-5 for float vertices); between the
// two lies a band where the answer depends on the tessellation, and only there are pixels
// left unchecked. Outside the band the tolerance is zero pixels: the reference is exact.
// For a directional light the certain-shadow region is the ellipse in which the cylinder
// of radius R_in along the light meets the floor (semi-axes R_in and R_in / cos(elevation)).
#include <algorithm>
#include <cmath>
#include <functional>

#include <catch2/catch.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

#include "test_scenes.hpp"

using namespace antumbra::reference;
using namespace antumbra::reference::testing;

namespace {

const glm::dvec3 kCentre(0.0, 1.5, 0.0);
constexpr double kRadius = 1.0;
constexpr double kHalf = 4.0;
constexpr int kSize = 128;

struct SphereOverPlane {
    Scene scene;
    double inner = 0.0;
};

SphereOverPlane sphere_over_plane(uint32_t sphere_flags = 0) {
    SphereOverPlane s;
    s.scene.meshes.push_back(horizontal_rect(-kHalf, kHalf, -kHalf, kHalf));
    s.scene.meshes.push_back(uv_sphere(kCentre, kRadius, 48, 96));
    s.scene.instances.push_back({0, glm::dmat4(1.0), 0});
    s.scene.instances.push_back({1, glm::dmat4(1.0), sphere_flags});
    s.inner = inner_radius(s.scene.meshes[1], kCentre);
    return s;
}

// Distance from the sphere centre to the part of the line p + t * towards (t >= 0, up to
// t_max) nearest to it.
double passing_distance(const glm::dvec3& p, const glm::dvec3& towards, double t_max) {
    const double t = glm::clamp(glm::dot(kCentre - p, towards) / glm::dot(towards, towards), 0.0, t_max);
    return glm::length(kCentre - (p + t * towards));
}

enum class Expect { lit, shadowed, either };

// Checks every floor pixel against `expect` and every sphere pixel against the convexity
// rule (lit where it faces the light, back-facing otherwise); returns how many floor
// pixels were certain to be shadowed, so a test can make sure its shadow is in view.
int check_image(const SurfaceImage& surfaces, const VisibilityImage& visibility,
                const std::function<Expect(const glm::dvec3&)>& expect_on_floor,
                const std::function<bool(const glm::dvec3& p, const glm::dvec3& n)>& sphere_lit) {
    int certain_shadow = 0, band = 0;
    for (size_t pixel = 0; pixel < surfaces.instance.size(); ++pixel) {
        INFO("pixel " << pixel % kSize << ", " << pixel / kSize << " instance " << surfaces.instance[pixel]);
        REQUIRE(surfaces.covered(pixel));
        REQUIRE(visibility.instance[pixel] == surfaces.instance[pixel]);
        const glm::dvec3& p = surfaces.position[pixel];
        if (surfaces.instance[pixel] == 0) {
            const Expect e = expect_on_floor(p);
            if (e == Expect::either) {
                ++band;
                continue;
            }
            certain_shadow += e == Expect::shadowed;
            CHECK(visibility.value[pixel] == (e == Expect::lit ? 1.0f : 0.0f));
        } else if (sphere_lit(p, surfaces.normal[pixel])) {
            CHECK(visibility.value[pixel] == 1.0f);
            CHECK(visibility.pixel_class[pixel] == PixelClass::front_facing);
        } else {
            CHECK(visibility.value[pixel] == 0.0f);
        }
    }
    INFO("band pixels: " << band);
    CHECK(band < certain_shadow / 4);  // the band is a thin rim around the shadow
    return certain_shadow;
}

Expect by_passing_distance(double distance, double inner) {
    if (distance < inner) return Expect::shadowed;
    if (distance > kRadius + 1e-5) return Expect::lit;
    return Expect::either;
}

}  // namespace

TEST_CASE("directional light: the sphere's shadow is the ellipse of the light cylinder", "[reference][hard]") {
    SphereOverPlane s = sphere_over_plane();
    Tracer tracer(s.scene);
    const glm::dvec3 travel = glm::normalize(glm::dvec3(1.0, -2.0, 0.5));
    const SurfaceImage surfaces = tracer.surfaces(top_down_camera(0, 0, kHalf, kSize), test_settings());
    const VisibilityImage v = tracer.visibility(surfaces, directional_light(travel), test_settings());
    const int shadowed = check_image(
        surfaces, v,
        [&](const glm::dvec3& p) {
            return by_passing_distance(passing_distance(p, -travel, 1e9), s.inner);
        },
        [&](const glm::dvec3&, const glm::dvec3& n) { return glm::dot(n, -travel) > 0.0; });
    CHECK(shadowed > 300);  // the ellipse covers ~920 pixels, about half of them hidden under the sphere
    // The same from the camera directly, without the surface image in between.
    const VisibilityImage direct = tracer.visibility(top_down_camera(0, 0, kHalf, kSize), directional_light(travel),
                                                     test_settings());
    CHECK(direct.value == v.value);
}

TEST_CASE("point light: shadow where the segment to the light meets the sphere, nothing beyond range",
          "[reference][hard]") {
    SphereOverPlane s = sphere_over_plane();
    Tracer tracer(s.scene);
    const glm::dvec3 light(1.5, 5.0, -1.0);
    const SurfaceImage surfaces = tracer.surfaces(top_down_camera(0, 0, kHalf, kSize), test_settings());
    const auto sphere_lit = [&](const glm::dvec3& p, const glm::dvec3& n) { return glm::dot(n, light - p) > 0.0; };

    const VisibilityImage unlimited = tracer.visibility(surfaces, point_light(light), test_settings());
    const int shadowed = check_image(
        surfaces, unlimited,
        [&](const glm::dvec3& p) { return by_passing_distance(passing_distance(p, light - p, 1.0), s.inner); },
        sphere_lit);
    CHECK(shadowed > 500);

    const double range = 6.0;
    const VisibilityImage limited = tracer.visibility(surfaces, point_light(light, range), test_settings());
    int beyond = 0;
    check_image(
        surfaces, limited,
        [&](const glm::dvec3& p) {
            const double d = glm::length(light - p);
            if (std::fabs(d - range) < 1e-9) return Expect::either;
            if (d > range) {
                ++beyond;
                return Expect::shadowed;
            }
            return by_passing_distance(passing_distance(p, light - p, 1.0), s.inner);
        },
        sphere_lit);
    CHECK(beyond > 1000);
}

TEST_CASE("spot light: lit inside the cone only, shadowed by the sphere", "[reference][hard]") {
    SphereOverPlane s = sphere_over_plane();
    Tracer tracer(s.scene);
    const glm::dvec3 light(2.0, 6.0, 0.0);
    const glm::dvec3 axis = glm::normalize(glm::dvec3(-2.0, -6.0, 0.0));
    const double half_angle = 0.35;
    const SurfaceImage surfaces = tracer.surfaces(top_down_camera(0, 0, kHalf, kSize), test_settings());
    const VisibilityImage v = tracer.visibility(surfaces, spot_light(light, axis, half_angle), test_settings());
    int outside_cone = 0;
    auto in_cone = [&](const glm::dvec3& p) { return glm::dot(glm::normalize(p - light), axis) - std::cos(half_angle); };
    const int shadowed = check_image(
        surfaces, v,
        [&](const glm::dvec3& p) {
            const double margin = in_cone(p);
            if (std::fabs(margin) < 1e-9) return Expect::either;
            if (margin < 0.0) {
                ++outside_cone;
                return Expect::shadowed;
            }
            return by_passing_distance(passing_distance(p, light - p, 1.0), s.inner);
        },
        [&](const glm::dvec3& p, const glm::dvec3& n) { return glm::dot(n, light - p) > 0.0 && in_cone(p) > 0.0; });
    CHECK(outside_cone > 1000);
    CHECK(shadowed > 100);
}

TEST_CASE("shadow flags: NO_SHADOWS lights and NO_CAST instances leave the floor lit", "[reference][hard]") {
    const glm::dvec3 travel = glm::normalize(glm::dvec3(1.0, -2.0, 0.5));
    const Camera camera = top_down_camera(0, 0, kHalf, kSize);
    auto floor_all_lit = [&](const VisibilityImage& v) {
        int floor = 0, lit = 0;
        for (size_t pixel = 0; pixel < v.value.size(); ++pixel) {
            if (v.instance[pixel] != 0) continue;
            ++floor;
            lit += v.value[pixel] == 1.0f;
        }
        CHECK(floor > 10000);
        CHECK(lit == floor);
    };
    {
        Tracer tracer(sphere_over_plane().scene);
        antumbra_light_desc light = directional_light(travel);
        light.flags = ANTUMBRA_LIGHT_NO_SHADOWS;
        floor_all_lit(tracer.visibility(camera, light, test_settings()));
    }
    {
        Tracer tracer(sphere_over_plane(ANTUMBRA_INSTANCE_NO_CAST).scene);
        const VisibilityImage v = tracer.visibility(camera, directional_light(travel), test_settings());
        floor_all_lit(v);
        // The sphere is still seen.
        CHECK(std::count(v.instance.begin(), v.instance.end(), 1) > 700);  // pi R^2 / (8/128)^2 = 804 pixels
    }
}

TEST_CASE("a light behind the surface makes it back-facing, not shadowed", "[reference][hard]") {
    Tracer tracer(sphere_over_plane().scene);
    const VisibilityImage v = tracer.visibility(top_down_camera(0, 0, kHalf, kSize),
                                                directional_light(glm::dvec3(0.0, 1.0, 0.0)), test_settings());
    for (size_t pixel = 0; pixel < v.value.size(); ++pixel) {
        REQUIRE(v.covered(pixel));
        CHECK(v.pixel_class[pixel] == PixelClass::back_facing);
        CHECK(v.value[pixel] == 0.0f);
    }
}

TEST_CASE("invalid lights are refused", "[reference][hard]") {
    Tracer tracer(sphere_over_plane().scene);
    const Camera camera = top_down_camera(0, 0, kHalf, 8);
    antumbra_light_desc none{};
    none.struct_size = sizeof none;
    CHECK_THROWS_AS(tracer.visibility(camera, none, test_settings()), std::invalid_argument);
    CHECK_THROWS_AS(tracer.visibility(camera, directional_light(glm::dvec3(0.0)), test_settings()),
                    std::invalid_argument);
    CHECK_THROWS_AS(tracer.visibility(camera, spot_light(glm::dvec3(0, 5, 0), glm::dvec3(0, -1, 0), 2.0),
                                      test_settings()),
                    std::invalid_argument);
    CHECK_THROWS_AS(tracer.visibility(camera, sphere_light(glm::dvec3(0, 5, 0), 0.0), test_settings()),
                    std::invalid_argument);
}

TEST_CASE("contact: a box standing on the floor shadows right up to its base", "[reference][hard]") {
    // Light travelling along (1, -1, 0): a floor point (x, 0, z) looks back along (-1, 1, 0)
    // and meets the box's side x = 1 at height x - 1, so it is shadowed exactly when
    // 1 < x < 2 and |z| < 1: to the pixel, with no light leaking in along the line where
    // the box meets the floor (the nearest pixels are 1/32 from it).
    Scene scene;
    scene.meshes.push_back(horizontal_rect(-kHalf, kHalf, -kHalf, kHalf));
    scene.meshes.push_back(box({-1.0, 0.0, -1.0}, {1.0, 1.0, 1.0}));
    scene.instances.push_back({0, glm::dmat4(1.0), 0});
    scene.instances.push_back({1, glm::dmat4(1.0), 0});
    Tracer tracer(scene);
    const SurfaceImage surfaces = tracer.surfaces(top_down_camera(0, 0, kHalf, kSize), test_settings());
    const VisibilityImage v =
        tracer.visibility(surfaces, directional_light(glm::dvec3(1.0, -1.0, 0.0)), test_settings());
    int shadowed = 0, floor = 0;
    for (size_t pixel = 0; pixel < v.value.size(); ++pixel) {
        if (surfaces.instance[pixel] != 0) continue;
        ++floor;
        const glm::dvec3& p = surfaces.position[pixel];
        const bool expected_shadow = p.x > 1.0 && p.x < 2.0 && std::fabs(p.z) < 1.0;
        shadowed += expected_shadow;
        INFO("floor point " << p.x << ", " << p.z);
        CHECK(v.value[pixel] == (expected_shadow ? 0.0f : 1.0f));
    }
    CHECK(shadowed == 16 * 32);  // 16 columns between x = 1 and 2, 32 rows between z = -1 and 1
    CHECK(floor > 10000);
}

TEST_CASE("grazing light on a large tilted plane, far from the local origin, shows no acne", "[reference][hard]") {
    // Light half a degree above the horizon of a 2000-unit plane, tilted so that no
    // coordinate is exact in float, looked at near its corner, where local coordinates are
    // ~1000 and float steps 6e-5: every pixel is lit.
    const glm::dvec3 corner(990.0, 0.0, -990.0);
    const glm::dmat4 tilt = glm::translate(glm::dmat4(1.0), corner) *
                            glm::rotate(glm::dmat4(1.0), 0.3, glm::dvec3(1.0, 0.0, 1.0)) *
                            glm::translate(glm::dmat4(1.0), -corner);
    Scene scene;
    scene.meshes.push_back(horizontal_rect(-1000.0, 1000.0, -1000.0, 1000.0));
    scene.instances.push_back({0, tilt, 0});
    Tracer tracer(scene);
    const double elevation = 0.5 * 3.14159265358979323846 / 180.0;
    for (const glm::dvec3 flat : {glm::dvec3(std::cos(elevation), -std::sin(elevation), 0.0),
                                  glm::dvec3(-0.6 * std::cos(elevation), -std::sin(elevation), 0.8 * std::cos(elevation))}) {
        const glm::dvec3 travel = glm::dvec3(tilt * glm::dvec4(flat, 0.0));
        const VisibilityImage v =
            tracer.visibility(top_down_camera(corner.x, corner.z, 8.0, 64), directional_light(travel), test_settings());
        for (size_t pixel = 0; pixel < v.value.size(); ++pixel) {
            REQUIRE(v.covered(pixel));
            CHECK(v.value[pixel] == 1.0f);
        }
    }
}
