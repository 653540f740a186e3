// Tuning the defaults against the reference (docs/ssao.md, "Tuning"): the horizon method
// at half resolution, its samples and blur radius chosen by the mean MAE over training
// views (the default scene and spot on a ground plane, two views each), then the chosen
// setting's error on scenes not used for tuning (the bunny, the Cornell box, the halo
// scene). Hidden ([.]): it prints a table and asserts only that the search ran; run it
// with  build/bin/antumbra-ssao-tests "[tuning]"
#include "harness.hpp"
#include "scenes.hpp"

#include "host/default_scene.hpp"
#include "../shadow/scenes.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <limits>

using namespace ssaotest;

namespace {

constexpr int kWidth = 192, kHeight = 108;

double mean_mae(std::vector<std::unique_ptr<AoWorld>>& worlds, const Params& base, int views_per_scene) {
    double sum = 0.0;
    int n = 0;
    for (auto& w : worlds) {
        const auto b = w->scene().bounds();
        const auto views = antumbra::host::standard_views(b, kWidth, kHeight);
        const double radius = 0.1 * b.radius();
        for (int v = 0; v < views_per_scene; ++v) {
            Params p = base;
            p["radius"] = radius;
            const AoFrame f = w->render(views.at(size_t(v)), p);
            sum += w->compare(f, views.at(size_t(v)), radius).soft.mean_absolute_error;
            ++n;
        }
    }
    return sum / n;
}

}  // namespace

TEST_CASE("tuning horizon's samples and blur on training scenes", "[.][tuning]") {
    std::vector<std::unique_ptr<AoWorld>> training, unseen;
    training.push_back(std::make_unique<AoWorld>(antumbra::host::default_scene()));
    training.push_back(std::make_unique<AoWorld>(shadowtest::model_on_ground("spot/spot.glb", "spot")));
    unseen.push_back(std::make_unique<AoWorld>(shadowtest::model_on_ground("bunny_closed_144k/bunny_closed_144k.glb", "bunny")));
    unseen.push_back(std::make_unique<AoWorld>(shadowtest::cornell_box_with_model()));
    unseen.push_back(std::make_unique<AoWorld>(halo_scene()));

    double best = std::numeric_limits<double>::infinity();
    Params best_params;
    std::printf("training MAE (default scene and spot, views front and side), horizon at half resolution:\n");
    for (int samples : {8, 16})
        for (int blur : {1, 2, 3, 4, 6}) {
            const Params p{{"samples", samples}, {"blur", blur}};
            const double mae = mean_mae(training, p, 2);
            std::printf("  samples %2d blur %d: %.4f\n", samples, blur, mae);
            if (mae < best) {
                best = mae;
                best_params = p;
            }
        }
    std::printf("best: samples %g blur %g, training MAE %.4f\n", best_params["samples"], best_params["blur"], best);
    std::printf("unseen scenes, front and side views (host normals):\n");
    for (auto& w : unseen) {
        std::vector<std::unique_ptr<AoWorld>> one;
        one.push_back(std::move(w));
        std::printf("  %-12s tuned %.4f, samples 8 blur 2 %.4f\n", one[0]->scene().name.c_str(),
                    mean_mae(one, best_params, 2), mean_mae(one, {{"samples", 8}, {"blur", 2}}, 2));
    }
    CHECK(best < 1.0);
}
