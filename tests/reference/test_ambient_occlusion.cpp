// Ambient accessibility A(p) = (1/pi) * integral of V_r(p, w) cos(theta) dw against its
// closed forms.
//
// By Nusselt's analogy the cosine-weighted measure of a set of directions, over pi, is
// the area of its orthographic projection onto the tangent plane, over the unit disc's
// area pi. A wall at distance d from a floor point blocks, within radius r, exactly the
// directions with w_x <= -d / r (towards the wall): a circular segment of the unit disc
// cut at a = d / r, of area acos(a) - a sqrt(1 - a^2). Hence on the floor
//     A(d) = 1 - (acos(a) - a sqrt(1 - a^2)) / pi,   a = min(1, d / r),
// 1/2 at the wall's foot or for r = infinity, and 1/4 in the corner of three planes.
//
// Tolerance. Each pixel's N stratified samples have at most the variance of N independent
// ones, A (1 - A) / N: a pixel may be off by 4 sigma + 1/N, the mean of the pixels of one
// image column (equal d) by 4 sigma / sqrt(column pixels). Walls of a finite size L let
// directions within d/L of the wall's plane escape past its edge: the infinite-radius
// cases allow that bias, 2 d / (pi L) per wall, on top.
#include <cmath>
#include <limits>

#include <catch2/catch.hpp>
#include <glm/ext/matrix_transform.hpp>

#include "test_scenes.hpp"

using namespace antumbra::reference;
using namespace antumbra::reference::testing;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr int kSamples = 1024;
constexpr int kSize = 64;

Settings ao_settings(double radius, int samples = kSamples) {
    Settings settings = test_settings();
    settings.ao_samples = samples;
    settings.ao_radius = radius;
    return settings;
}

double corner_accessibility(double d, double r) {
    const double a = std::min(1.0, d / r);
    return 1.0 - (std::acos(a) - a * std::sqrt(1.0 - a * a)) / kPi;
}

// Checks every floor pixel of a top-down image whose expected value `exact(p)` depends on
// the pixel's column only, per pixel and per column mean.
template <typename Exact>
void check_floor(const SurfaceImage& surfaces, const VisibilityImage& ao, Exact exact, double bias) {
    int floor_pixels = 0;
    for (int x = 0; x < kSize; ++x) {
        double column_error = 0.0, expected_sum = 0.0;
        int column_pixels = 0;
        for (int y = 0; y < kSize; ++y) {
            const size_t pixel = size_t(y) * kSize + x;
            if (surfaces.instance[pixel] != 0) continue;
            const double expected = exact(surfaces.position[pixel]);
            const double sigma = std::sqrt(expected * (1.0 - expected) / kSamples);
            INFO("pixel " << x << ", " << y << " at " << surfaces.position[pixel].x << ", " << surfaces.position[pixel].z
                          << ": expected " << expected << ", got " << ao.value[pixel]);
            CHECK(std::fabs(ao.value[pixel] - expected) <= 4.0 * sigma + 1.0 / kSamples + bias);
            column_error += ao.value[pixel] - expected;
            expected_sum += expected;
            ++column_pixels;
        }
        REQUIRE(column_pixels > 0);
        floor_pixels += column_pixels;
        const double mean_expected = expected_sum / column_pixels;
        const double sigma = std::sqrt(mean_expected * (1.0 - mean_expected) / kSamples);
        INFO("column " << x << ": mean error " << column_error / column_pixels);
        CHECK(std::fabs(column_error / column_pixels) <= 4.0 * sigma / std::sqrt(double(column_pixels)) + bias + 1e-9);
    }
    CHECK(floor_pixels == kSize * kSize);
}

}  // namespace

TEST_CASE("an open plane is fully accessible, at any radius and tilt", "[reference][ao]") {
    Scene scene;
    scene.meshes.push_back(horizontal_rect(-1000.0, 1000.0, -1000.0, 1000.0));
    scene.instances.push_back({0, glm::dmat4(1.0), 0});
    scene.instances.push_back(
        {0, glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, -3.0, 0.0)), 0.5, glm::dvec3(1.0, 0.2, 0.4)),
         ANTUMBRA_INSTANCE_HIDDEN});
    Tracer flat(scene);
    scene.instances[0].flags = ANTUMBRA_INSTANCE_HIDDEN;
    scene.instances[1].flags = 0;
    Tracer tilted(scene);
    for (Tracer* tracer : {&flat, &tilted}) {
        for (double radius : {1.0, kInfinity}) {
            const VisibilityImage ao =
                tracer->ambient_occlusion(top_down_camera(0.0, 0.0, 2.0, 32), ao_settings(radius, 256));
            for (size_t pixel = 0; pixel < ao.value.size(); ++pixel) {
                REQUIRE(ao.covered(pixel));
                CHECK(ao.value[pixel] == 1.0f);  // no ray may hit the plane it leaves
            }
        }
    }
}

TEST_CASE("floor beside a wall, finite radius: A = 1 - (acos a - a sqrt(1 - a^2)) / pi", "[reference][ao]") {
    Scene scene;
    scene.meshes.push_back(horizontal_rect(0.0, 6.0, -6.0, 6.0));
    scene.meshes.push_back(wall_x(0.0, 0.0, 6.0, -6.0, 6.0));
    scene.instances.push_back({0, glm::dmat4(1.0), 0});
    scene.instances.push_back({1, glm::dmat4(1.0), 0});
    const double radius = 1.0;
    Tracer tracer(scene);
    const Camera camera = top_down_camera(1.0, 0.0, 1.0, kSize);  // d from 1/64 to 2
    const SurfaceImage surfaces = tracer.surfaces(camera, test_settings());
    const VisibilityImage ao = tracer.ambient_occlusion(surfaces, ao_settings(radius));
    check_floor(surfaces, ao, [&](const glm::dvec3& p) { return corner_accessibility(p.x, radius); }, 0.0);

    // Ambient occlusion counts every instance that is seen, casting or not.
    scene.instances[1].flags = ANTUMBRA_INSTANCE_NO_CAST;
    Tracer non_casting_wall(scene);
    CHECK(non_casting_wall.ambient_occlusion(surfaces, ao_settings(radius)).value == ao.value);
}

TEST_CASE("floor beside a wall, infinite radius: A = 1/2", "[reference][ao]") {
    const double size = 1000.0;
    Scene scene;
    scene.meshes.push_back(horizontal_rect(0.0, size, -size, size));
    scene.meshes.push_back(wall_x(0.0, 0.0, size, -size, size));
    scene.instances.push_back({0, glm::dmat4(1.0), 0});
    scene.instances.push_back({1, glm::dmat4(1.0), 0});
    Tracer tracer(scene);
    const SurfaceImage surfaces = tracer.surfaces(top_down_camera(1.0, 0.0, 1.0, kSize), test_settings());
    const VisibilityImage ao = tracer.ambient_occlusion(surfaces, ao_settings(kInfinity));
    check_floor(surfaces, ao, [](const glm::dvec3&) { return 0.5; }, 2.0 * 2.0 / (kPi * size));
}

TEST_CASE("corner of three perpendicular planes, infinite radius: A = 1/4", "[reference][ao]") {
    const double size = 1000.0;
    Scene scene;
    scene.meshes.push_back(horizontal_rect(0.0, size, 0.0, size));
    scene.meshes.push_back(wall_x(0.0, 0.0, size, 0.0, size));
    scene.meshes.push_back(wall_z(0.0, 0.0, size, 0.0, size));
    for (uint32_t m = 0; m < 3; ++m) scene.instances.push_back({m, glm::dmat4(1.0), 0});
    Tracer tracer(scene);
    const SurfaceImage surfaces = tracer.surfaces(top_down_camera(1.0, 1.0, 1.0, kSize), test_settings());
    const VisibilityImage ao = tracer.ambient_occlusion(surfaces, ao_settings(kInfinity));
    check_floor(surfaces, ao, [](const glm::dvec3&) { return 0.25; }, 2.0 * 2.0 * 2.0 / (kPi * size));
}

TEST_CASE("hidden instances do not occlude, and bad AO settings are refused", "[reference][ao]") {
    Scene scene;
    scene.meshes.push_back(horizontal_rect(0.0, 6.0, -6.0, 6.0));
    scene.meshes.push_back(wall_x(0.0, 0.0, 6.0, -6.0, 6.0));
    scene.instances.push_back({0, glm::dmat4(1.0), 0});
    scene.instances.push_back({1, glm::dmat4(1.0), ANTUMBRA_INSTANCE_HIDDEN});
    Tracer tracer(scene);
    const Camera camera = top_down_camera(1.0, 0.0, 1.0, 16);
    const VisibilityImage ao = tracer.ambient_occlusion(camera, ao_settings(1.0, 64));
    for (float value : ao.value) CHECK(value == 1.0f);
    CHECK_THROWS_AS(tracer.ambient_occlusion(camera, ao_settings(0.0)), std::invalid_argument);
    CHECK_THROWS_AS(tracer.ambient_occlusion(camera, ao_settings(1.0, 0)), std::invalid_argument);
}
