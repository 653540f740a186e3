// The metrics on images small enough to count by hand, and the identity the `none`
// technique must satisfy: all lit, it misses exactly the reference's shadow.
#include <cmath>
#include <limits>

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include "test_scenes.hpp"

using namespace antumbra::reference;
using namespace antumbra::reference::testing;

namespace {

// ok, lit ok, missed, ok, (back-facing, wrong), false shadow, ok (0.5 is lit), NaN
std::vector<float> hand_made_technique() { return {0.2f, 0.9f, 0.7f, 0.1f, 1.0f, 0.4f, 0.5f, kNaN}; }

// Rasterization saw something at pixel 0 and another triangle at pixel 6.
RasterSurfaces hand_made_raster() {
    const VisibilityImage r = eight_pixel_reference();
    RasterSurfaces raster{r.instance, r.triangle};
    raster.instance[0] = 2;
    raster.triangle[0] = 0;
    raster.triangle[6] = 5;
    return raster;
}

}  // namespace

TEST_CASE("hard metrics count classes, and silhouette and back-facing pixels apart", "[reference][metrics]") {
    const VisibilityImage reference = eight_pixel_reference();
    const std::vector<float> technique = hand_made_technique();

    const HardMetrics m = compare_hard(reference, technique);
    CHECK(m.pixels == 8);
    CHECK(m.covered == 7);
    CHECK(m.silhouette == 0);
    CHECK(m.back_facing == 1);
    CHECK(m.back_facing_misclassified == 1);
    CHECK(m.compared == 6);
    CHECK(m.misclassified == 3);
    CHECK(m.missed_shadow == 1);
    CHECK(m.false_shadow == 1);
    CHECK(m.not_finite == 1);
    CHECK(m.reference_shadowed == 3);
    CHECK(m.misclassified_fraction == 0.5);
    CHECK(m.reference_shadowed_fraction == 0.5);

    const RasterSurfaces raster = hand_made_raster();
    const HardMetrics with_ids = compare_hard(reference, technique, &raster);
    CHECK(with_ids.silhouette == 2);
    CHECK(with_ids.silhouette_misclassified == 1);  // pixel 0: background is lit, 0.2 is not
    CHECK(with_ids.compared == 5);
    CHECK(with_ids.misclassified == 3);
    CHECK(with_ids.misclassified_fraction == Approx(3.0 / 5.0));
    CHECK(with_ids.reference_shadowed_fraction == Approx(3.0 / 5.0));
}

TEST_CASE("soft metrics: mean absolute, RMS and largest error over compared pixels", "[reference][metrics]") {
    const VisibilityImage reference = eight_pixel_reference();
    const std::vector<float> technique = hand_made_technique();
    const SoftMetrics m = compare_soft(reference, technique);
    CHECK(m.compared == 6);
    CHECK(m.back_facing == 1);
    CHECK(m.not_finite == 1);
    // Errors 0.1, 0.7, 0.1, 0.6, 0.5 and 1 for the NaN.
    CHECK(m.mean_absolute_error == Approx(3.0 / 6.0).epsilon(1e-6));
    CHECK(m.rms_error == Approx(std::sqrt((0.01 + 0.49 + 0.01 + 0.36 + 0.25 + 1.0) / 6.0)).epsilon(1e-6));
    CHECK(m.max_error == 1.0);

    const RasterSurfaces raster = hand_made_raster();
    const SoftMetrics with_ids = compare_soft(reference, technique, &raster);
    CHECK(with_ids.silhouette == 2);
    CHECK(with_ids.compared == 5);
    CHECK(with_ids.mean_absolute_error == Approx(2.5 / 5.0).epsilon(1e-6));
}

TEST_CASE("different surfaces: instance, triangle, or background against a surface", "[reference][metrics]") {
    const VisibilityImage reference = eight_pixel_reference();
    const RasterSurfaces raster = hand_made_raster();
    CHECK(sees_different_surface(reference, raster, 0));
    CHECK_FALSE(sees_different_surface(reference, raster, 1));
    CHECK(sees_different_surface(reference, raster, 6));
    RasterSurfaces other_instance = raster;
    other_instance.instance[3] = 1;
    CHECK(sees_different_surface(reference, other_instance, 3));
    RasterSurfaces raster_missed = raster;
    raster_missed.instance[5] = kNoInstance;
    raster_missed.triangle[5] = kNoTriangle;
    CHECK(sees_different_surface(reference, raster_missed, 5));
}

TEST_CASE("the all-lit technique misclassifies exactly the reference's shadowed fraction", "[reference][metrics]") {
    Scene scene;
    scene.meshes.push_back(horizontal_rect(-4.0, 4.0, -4.0, 4.0));
    scene.meshes.push_back(uv_sphere({0.0, 1.5, 0.0}, 1.0, 16, 32));
    scene.instances.push_back({0, glm::dmat4(1.0), 0});
    scene.instances.push_back({1, glm::dmat4(1.0), 0});
    Tracer tracer(scene);
    const VisibilityImage reference = tracer.visibility(
        top_down_camera(0.0, 0.0, 4.0, 64), directional_light(glm::normalize(glm::dvec3(1.0, -1.0, 0.3))), test_settings());
    const HardMetrics m = compare_hard(reference, std::vector<float>(reference.value.size(), 1.0f));
    CHECK(m.reference_shadowed > 100);
    CHECK(m.misclassified == m.reference_shadowed);
    CHECK(m.missed_shadow == m.reference_shadowed);
    CHECK(m.false_shadow == 0);
    CHECK(m.misclassified_fraction == m.reference_shadowed_fraction);
}

TEST_CASE("metrics refuse images of different sizes", "[reference][metrics]") {
    const VisibilityImage reference = eight_pixel_reference();
    CHECK_THROWS_AS(compare_hard(reference, std::vector<float>(7, 1.0f)), std::invalid_argument);
    CHECK_THROWS_AS(compare_soft(reference, std::vector<float>(9, 1.0f)), std::invalid_argument);
    RasterSurfaces short_raster;
    short_raster.instance.assign(3, 0);
    short_raster.triangle.assign(3, 0);
    CHECK_THROWS_AS(compare_hard(reference, hand_made_technique(), &short_raster), std::invalid_argument);
}
