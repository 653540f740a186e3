// Hard cases for the soft-shadow techniques (arealight, pcss) against the ray-traced
// reference: the camera inside a caster, an area light grazing the receiver at 1-2
// degrees, the far plane cutting the scene, open meshes, degenerate triangles mixed into
// a valid mesh, and a receiver 1e5 units from the origin. Every output is finite and in
// [0, 1]; the error stays within each technique's bound. The same cases under a point light
// hold the exact hybrid to the reference's hard shadow.
#include <catch2/catch.hpp>

#include "hard_case_scenes.hpp"
#include "soft_compare.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace arealighttest;
using antumbra::test_support::blank_light;
using hardcases::HardCase;

namespace {

constexpr int kImage = 128;
// Enough for these bounds: a pixel's reference noise is at most sqrt(1/4 / 1024) = 0.016,
// and only penumbra pixels have any.
constexpr int kSamples = 1024;

// One technique on one case: its frame against the reference (traced where the scene is
// near the origin: the tracer is single precision), rendered where the case puts it.
struct Outcome {
    ref::SoftMetrics metrics;
    size_t out_of_range = 0;  // not in [0, 1] (NaN included), anywhere in the image
    size_t gross = 0;         // compared pixels off by more than 0.5
    double clean_mae = 0.0;   // against the same scene without the defect
};

Outcome run_case(const HardCase& hc, const char* technique) {
    SoftWorld origin(hc.scene);
    const ref::VisibilityImage& reference = origin.reference(0, hc.camera, kSamples);
    const Camera camera = hardcases::placed_camera(hc);
    World world(hardcases::placed_scene(hc));
    Technique t(technique);
    const Frame f = render(world, t, world.light(0), camera);
    const ref::RasterSurfaces raster = raster_surfaces(f);
    save_mask(std::string("hard_") + technique + "_" + hc.scene.name, f);
    Outcome o;
    o.metrics = ref::compare_soft(reference, f.visibility, &raster);
    for (size_t i = 0; i < f.visibility.size(); ++i) {
        o.out_of_range += !(f.visibility[i] >= 0.0f && f.visibility[i] <= 1.0f);
        const bool compared = reference.covered(i) && raster.instance[i] == reference.instance[i] &&
                              reference.pixel_class[i] == ref::PixelClass::front_facing;
        o.gross += compared && std::fabs(f.visibility[i] - reference.value[i]) > 0.5f;
    }
    if (!hc.clean.instances.empty()) {
        World clean_world(hc.clean);
        Technique ct(technique);
        const Frame c = render(clean_world, ct, clean_world.light(0), camera);
        for (size_t i = 0; i < c.visibility.size(); ++i)
            o.clean_mae += std::fabs(double(c.visibility[i]) - f.visibility[i]) / double(c.visibility.size());
    }
    if (std::getenv("ANTUMBRA_HARD_REPORT"))
        std::printf("hard %s | %s: MAE %.5f max %.3f compared %llu gross %zu clean %.6f\n", technique, hc.name.c_str(),
                    o.metrics.mean_absolute_error, o.metrics.max_error, (unsigned long long)o.metrics.compared,
                    o.gross, o.clean_mae);
    return o;
}

void check_outcome(const HardCase& hc, const char* technique, double mae_bound, double gross_bound = 0.005) {
    INFO(hc.name << " | " << technique);
    const Outcome o = run_case(hc, technique);
    INFO("MAE " << o.metrics.mean_absolute_error << ", max " << o.metrics.max_error << ", compared "
                << o.metrics.compared << ", off by more than 0.5: " << o.gross
                << ", against the scene without the defect: MAE " << o.clean_mae);
    CHECK(o.out_of_range == 0);
    CHECK(o.metrics.not_finite == 0);
    CHECK(o.metrics.compared > uint64_t(kImage * kImage / 8));
    CHECK(o.metrics.mean_absolute_error <= mae_bound);
    // Pixels off by more than 0.5 (a penumbra or shadow in the wrong place): at most 0.5 %
    // of those compared. At most 14 were seen (0.2 %) but in the closed box, where the
    // walls have no thickness and their inner seams tie with the lit outer faces (35, 0.27 %).
    CHECK(double(o.gross) <= gross_bound * double(o.metrics.compared));
    // Degenerate triangles change nothing (measured: bit for bit).
    CHECK(o.clean_mae <= 1e-4);
}

}  // namespace

TEST_CASE("hard cases: arealight and pcss stay finite and within their error bounds", "[arealight][pcss][hard]") {
    // Above the largest MAE measured on these cases (arealight 0.0062 in the closed box,
    // pcss 0.0146 on the sphere but for its closed-box leak; docs/reliability.md), the
    // same order as the ordinary scenes' bounds (docs/arealight.md).
    for (const HardCase& hc : hardcases::hard_cases(kImage)) {
        check_outcome(hc, "arealight", 0.01);
        if (!hc.enclosed_receivers) {
            check_outcome(hc, "pcss", 0.03);
        } else {
            // pcss's one filtered map leaks light into a closed box through the floor
            // outside it (HardCase::enclosed_receivers; docs/reliability.md): measured MAE
            // 0.096 with 1.9 % of the pixels off by more than 0.5, in a band as wide as its
            // penumbra estimate along the walls. Held there so that a worse leak shows.
            check_outcome(hc, "pcss", 0.15, 0.03);
        }
    }
}

TEST_CASE("hard cases under a point light at the area light's centre: the exact hybrid", "[hybrid][hard]") {
    // An exact technique: only pixels whose shadow test is a tie may differ from the
    // reference's hard shadow (edge pixels), a fraction of a percent of the image.
    for (HardCase hc : hardcases::hard_cases(kImage)) {
        antumbra_light_desc point = blank_light(ANTUMBRA_LIGHT_POINT);
        for (int k = 0; k < 3; ++k) point.position[k] = hc.scene.lights[0].position[k];
        hc.scene.lights = {point};
        if (!hc.clean.instances.empty()) hc.clean.lights = {point};
        hc.name += " (point light)";
        check_outcome(hc, "hybrid", 0.002);
    }
}
