// The hard cases of tests/shadow/hard_case_scenes.hpp for ssao, against the ray-traced
// ambient-occlusion reference: the camera inside a caster, the far plane cutting the
// floor, an open mesh, degenerate triangles mixed into a sphere, a receiver 1e5 units from
// the origin (and the grazing-light scene, which for AO is one more box on a floor).
// Every output is finite and in [0, 1], the error within the bound the project's scenes
// are held to, and degenerate triangles change nothing.
#include <catch2/catch.hpp>

#include "hard_case_scenes.hpp"
#include "harness.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace ssaotest;

namespace {

constexpr int kImage = 128;
constexpr double kRadius = 0.4;

}  // namespace

TEST_CASE("hard cases: ssao stays finite and within its error bound", "[ssao][hard]") {
    for (const hardcases::HardCase& hc : hardcases::hard_cases(kImage)) {
        INFO(hc.name);
        AoWorld origin(hc.scene);
        AoWorld placed(hardcases::placed_scene(hc));
        const AoFrame f = placed.render(hardcases::placed_camera(hc), {{"radius", kRadius}});
        // The reference is traced near the origin (the tracer is single precision).
        const Comparison c = origin.compare(f, hc.camera, kRadius);
        size_t out_of_range = 0;
        for (float v : f.ao) out_of_range += !(v >= 0.0f && v <= 1.0f);
        double clean_mae = 0.0;
        if (!hc.clean.instances.empty()) {
            AoWorld clean(hc.clean);
            const AoFrame g = clean.render(hc.camera, {{"radius", kRadius}});
            for (size_t i = 0; i < g.ao.size(); ++i) clean_mae += std::fabs(double(g.ao[i]) - f.ao[i]) / double(g.ao.size());
        }
        if (std::getenv("ANTUMBRA_HARD_REPORT"))
            std::printf("hard ssao | %s: MAE %.5f max %.3f compared %llu clean %.6f\n", hc.name.c_str(),
                        c.soft.mean_absolute_error, c.soft.max_error, (unsigned long long)c.soft.compared, clean_mae);
        INFO("MAE " << c.soft.mean_absolute_error << ", compared " << c.soft.compared << ", against the scene "
                    << "without the defect: MAE " << clean_mae);
        CHECK(out_of_range == 0);
        CHECK(c.soft.not_finite == 0);
        CHECK(c.soft.compared > uint64_t(kImage * kImage / 8));
        // The bound of the project's scenes (test_scenes.cpp, docs/ssao.md).
        CHECK(c.soft.mean_absolute_error <= 0.06);
        CHECK(clean_mae <= 1e-4);
    }
}
