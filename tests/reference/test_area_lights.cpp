// Soft shadows of area lights over occluders whose penumbra is known in closed form.
//
// Seen from a floor point p, an occluder parallel to the light, halfway between them,
// hides from p exactly the part of the light inside the occluder's central projection
// from p onto the light's plane: the occluder scaled by 2 about p. So the visible
// fraction is 1 - area(light and projected occluder overlap) / area(light): two
// rectangles for a rect light over a square, a lens of two circles for a disc over a disc.
//
// Tolerance. N stratified samples estimate a fraction V with variance at most that of N
// independent samples, V (1 - V) / N, so each pixel is allowed
//     4 * sqrt(V (1 - V) / N) + 1 / N (+ the occluder's tessellation for the disc)
// which is exact (to 1/N) where V is 0 or 1 and 0.0625 at V = 1/2 for N = 1024; the mean
// error over the penumbra, an average of independent pixels, must be within 4 sigma of 0.
#include <cmath>

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include "test_scenes.hpp"

using namespace antumbra::reference;
using namespace antumbra::reference::testing;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLightHeight = 4.0;
constexpr double kOccluderHeight = 2.0;
constexpr double kScale = kLightHeight / kOccluderHeight;  // central projection from the floor
constexpr int kSamples = 1024;
constexpr double kHalf = 3.0;
constexpr int kSize = 64;

double overlap_1d(double a0, double a1, double b0, double b1) { return std::max(0.0, std::min(a1, b1) - std::max(a0, b0)); }

// Area of the intersection of two discs of radii r1, r2 whose centres are d apart.
double lens_area(double r1, double r2, double d) {
    if (d >= r1 + r2) return 0.0;
    if (d <= std::fabs(r1 - r2)) return kPi * std::pow(std::min(r1, r2), 2);
    const double a1 = std::acos((d * d + r1 * r1 - r2 * r2) / (2.0 * d * r1));
    const double a2 = std::acos((d * d + r2 * r2 - r1 * r1) / (2.0 * d * r2));
    const double kite = 0.5 * std::sqrt((-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2));
    return r1 * r1 * a1 + r2 * r2 * a2 - kite;
}

struct Comparison {
    int floor_pixels = 0;
    int penumbra_pixels = 0;
    double mean_error = 0.0;
    double mean_error_bound = 0.0;
    double worst = 0.0;
};

// Compares every floor pixel (instance 0) with `exact`, each within the tolerance above.
template <typename Exact>
Comparison compare_floor(const SurfaceImage& surfaces, const VisibilityImage& v, Exact exact, double geometry_error) {
    Comparison c;
    double error_sum = 0.0, variance_sum = 0.0;
    for (size_t pixel = 0; pixel < v.value.size(); ++pixel) {
        if (surfaces.instance[pixel] != 0) continue;
        ++c.floor_pixels;
        const double expected = exact(surfaces.position[pixel]);
        const double variance = expected * (1.0 - expected) / kSamples;
        const double error = v.value[pixel] - expected;
        INFO("pixel " << pixel % kSize << ", " << pixel / kSize << ": expected " << expected << ", got "
                      << v.value[pixel]);
        CHECK(std::fabs(error) <= 4.0 * std::sqrt(variance) + 1.0 / kSamples + geometry_error);
        c.worst = std::max(c.worst, std::fabs(error));
        if (expected > 0.0 && expected < 1.0) {
            ++c.penumbra_pixels;
            error_sum += error;
            variance_sum += variance;
        }
    }
    if (c.penumbra_pixels > 0) {
        c.mean_error = error_sum / c.penumbra_pixels;
        c.mean_error_bound = 4.0 * std::sqrt(variance_sum) / c.penumbra_pixels + geometry_error;
    }
    return c;
}

Settings area_settings() {
    Settings settings = test_settings();
    settings.area_samples = kSamples;
    return settings;
}

}  // namespace

TEST_CASE("rect light over a square occluder: penumbra fraction in closed form", "[reference][area]") {
    // Light: 2 wide (x) by 1 high (z) at y = 4 facing down; with up left zero the ABI's rule
    // gives up = +z, and right = up x direction = +x.
    const double light_w = 2.0, light_h = 1.0;
    const glm::dvec3 occluder_centre(0.3, kOccluderHeight, 0.1);
    const double occluder_half = 0.8;
    Scene scene;
    scene.meshes.push_back(horizontal_rect(-kHalf, kHalf, -kHalf, kHalf));
    scene.meshes.push_back(horizontal_rect(occluder_centre.x - occluder_half, occluder_centre.x + occluder_half,
                                           occluder_centre.z - occluder_half, occluder_centre.z + occluder_half,
                                           kOccluderHeight));
    scene.instances.push_back({0, glm::dmat4(1.0), 0});
    scene.instances.push_back({1, glm::dmat4(1.0), 0});
    Tracer tracer(scene);
    const SurfaceImage surfaces = tracer.surfaces(top_down_camera(0, 0, kHalf, kSize), test_settings());
    const antumbra_light_desc light =
        rect_light({0.0, kLightHeight, 0.0}, {0.0, -1.0, 0.0}, glm::dvec3(0.0), light_w, light_h);
    const VisibilityImage v = tracer.visibility(surfaces, light, area_settings());

    const auto exact = [&](const glm::dvec3& p) {
        const glm::dvec3 q = p + (occluder_centre - p) * kScale;
        const double half = occluder_half * kScale;
        const double hidden = overlap_1d(q.x - half, q.x + half, -light_w / 2, light_w / 2) *
                              overlap_1d(q.z - half, q.z + half, -light_h / 2, light_h / 2);
        return 1.0 - hidden / (light_w * light_h);
    };
    const Comparison c = compare_floor(surfaces, v, exact, 0.0);
    INFO("penumbra pixels " << c.penumbra_pixels << ", mean error " << c.mean_error << ", worst " << c.worst);
    CHECK(c.floor_pixels > 3000);
    CHECK(c.penumbra_pixels > 400);
    CHECK(std::fabs(c.mean_error) <= c.mean_error_bound);
}

TEST_CASE("disc light over an occluding disc: penumbra fraction from the lens area", "[reference][area]") {
    const double light_radius = 1.0, occluder_radius = 0.6;
    const glm::dvec3 occluder_centre(0.2, kOccluderHeight, -0.1);
    const int segments = 256;
    Scene scene;
    scene.meshes.push_back(horizontal_rect(-kHalf, kHalf, -kHalf, kHalf));
    scene.meshes.push_back(horizontal_disc(occluder_centre, occluder_radius, segments));
    scene.instances.push_back({0, glm::dmat4(1.0), 0});
    scene.instances.push_back({1, glm::dmat4(1.0), 0});
    Tracer tracer(scene);
    const SurfaceImage surfaces = tracer.surfaces(top_down_camera(0, 0, kHalf, kSize), test_settings());
    const VisibilityImage v =
        tracer.visibility(surfaces, disc_light({0.0, kLightHeight, 0.0}, {0.0, -1.0, 0.0}, light_radius), area_settings());

    const auto exact = [&](const glm::dvec3& p) {
        const glm::dvec3 q = p + (occluder_centre - p) * kScale;
        const double d = std::hypot(q.x, q.z);
        return 1.0 - lens_area(light_radius, occluder_radius * kScale, d) / (kPi * light_radius * light_radius);
    };
    // The inscribed 256-gon falls short of the circle by r (1 - cos(pi / 256)) radially;
    // projected (x2) over the projected perimeter that hides at most this much more light.
    const double gap = occluder_radius * kScale * (1.0 - std::cos(kPi / segments));
    const double tessellation = 2.0 * kPi * occluder_radius * kScale * gap / (kPi * light_radius * light_radius);
    const Comparison c = compare_floor(surfaces, v, exact, tessellation);
    INFO("penumbra pixels " << c.penumbra_pixels << ", mean error " << c.mean_error << ", worst " << c.worst);
    CHECK(c.floor_pixels > 3000);
    CHECK(c.penumbra_pixels > 400);
    CHECK(std::fabs(c.mean_error) <= c.mean_error_bound);
}

TEST_CASE("sphere light: the fraction is of the cap facing the point", "[reference][area]") {
    // Nothing occludes and the whole sphere is above the floor's horizon, so every floor
    // point sees all of the cap facing it: exactly 1 (a fraction of all samples would be
    // about 1/2).
    Scene scene;
    scene.meshes.push_back(horizontal_rect(-kHalf, kHalf, -kHalf, kHalf));
    scene.instances.push_back({0, glm::dmat4(1.0), 0});
    Tracer tracer(scene);
    const SurfaceImage surfaces = tracer.surfaces(top_down_camera(0, 0, kHalf, kSize), test_settings());
    Settings settings = test_settings();
    settings.area_samples = 64;
    const glm::dvec3 centre(0.5, 1.0, 0.0);
    const VisibilityImage open = tracer.visibility(surfaces, sphere_light(centre, 0.5), settings);
    for (float value : open.value) CHECK(value == 1.0f);

    // Every sample lies within 0.5 of the centre: all are in range for points nearer the
    // centre than 1.5, none for points farther than 2.5.
    antumbra_light_desc limited = sphere_light(centre, 0.5);
    limited.range = 2.0;
    const VisibilityImage near_only = tracer.visibility(surfaces, limited, settings);
    int beyond = 0, within = 0;
    for (size_t pixel = 0; pixel < near_only.value.size(); ++pixel) {
        const double d = glm::length(surfaces.position[pixel] - centre);
        if (d < 1.5 - 1e-9) {
            ++within;
            CHECK(near_only.value[pixel] == 1.0f);
        } else if (d > 2.5 + 1e-9) {
            ++beyond;
            CHECK(near_only.value[pixel] == 0.0f);
        }
    }
    CHECK(within > 100);
    CHECK(beyond > 100);
}

TEST_CASE("area light flags and the emitting side", "[reference][area]") {
    Scene scene;
    scene.meshes.push_back(horizontal_rect(-kHalf, kHalf, -kHalf, kHalf));
    scene.meshes.push_back(horizontal_rect(-1.0, 1.0, -1.0, 1.0, kOccluderHeight));
    scene.instances.push_back({0, glm::dmat4(1.0), 0});
    scene.instances.push_back({1, glm::dmat4(1.0), 0});
    Tracer tracer(scene);
    const SurfaceImage surfaces = tracer.surfaces(top_down_camera(0, 0, kHalf, 32), test_settings());
    Settings settings = test_settings();
    settings.area_samples = 16;
    // Facing up, the light emits away from the floor: nothing on the floor is lit by it.
    const VisibilityImage away =
        tracer.visibility(surfaces, rect_light({0, kLightHeight, 0}, {0, 1, 0}, glm::dvec3(0.0), 1, 1), settings);
    // Facing down without shadows, the occluder hides nothing.
    antumbra_light_desc unshadowed = rect_light({0, kLightHeight, 0}, {0, -1, 0}, glm::dvec3(0.0), 1, 1);
    unshadowed.flags = ANTUMBRA_LIGHT_NO_SHADOWS;
    const VisibilityImage lit = tracer.visibility(surfaces, unshadowed, settings);
    int floor = 0;
    for (size_t pixel = 0; pixel < surfaces.instance.size(); ++pixel) {
        if (surfaces.instance[pixel] != 0) continue;
        ++floor;
        CHECK(away.value[pixel] == 0.0f);
        CHECK(away.pixel_class[pixel] == PixelClass::front_facing);  // the light is above its horizon
        CHECK(lit.value[pixel] == 1.0f);
    }
    CHECK(floor > 500);
}
