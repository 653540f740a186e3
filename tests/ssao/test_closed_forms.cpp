// ssao against the closed forms of planes (docs/ssao.md, "Tests"): an open plane, a floor
// beside a wall, the corner of three planes, for every method and halo treatment, with
// the host's normals and with normals reconstructed from depth.
#include "closed_forms.hpp"
#include "harness.hpp"
#include "scenes.hpp"

#include <catch2/catch.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <vector>
#include <cstdio>

using namespace ssaotest;

namespace {

constexpr int kWidth = 160, kHeight = 120;
constexpr double kRadius = 1.0;

struct Figures {
    double mae = 0.0, min = 1.0, mean = 0.0;
    double low_percentile = 0.0;  // 1 % of the pixels read less
    size_t pixels = 0;
};

// Over the covered pixels at least `border` pixels inside the image (samples of pixels
// nearer the edge fall off the screen, which no screen-space method can help) for which
// `expected` gives a value (>= 0).
template <typename Expected>
Figures measure(const AoFrame& f, int border, Expected expected) {
    Figures out;
    std::vector<float> values;
    for (int y = border; y < f.height - border; ++y)
        for (int x = border; x < f.width - border; ++x) {
            const size_t i = f.index(x, y);
            if (!f.covered(i)) continue;
            const double e = expected(f.world[i]);
            if (e < 0.0) continue;
            out.mae += std::fabs(f.ao[i] - e);
            out.mean += f.ao[i];
            out.min = std::min(out.min, double(f.ao[i]));
            values.push_back(f.ao[i]);
            ++out.pixels;
        }
    if (out.pixels) {
        std::nth_element(values.begin(), values.begin() + values.size() / 100, values.end());
        out.low_percentile = values[values.size() / 100];
        out.mae /= double(out.pixels);
        out.mean /= double(out.pixels);
    }
    return out;
}

}  // namespace

TEST_CASE("an open plane reads >= 0.98 for every method but crytek, which greys it", "[ssao][closed_form]") {
    AoWorld world(open_plane());
    const Camera views[] = {look_camera({0, 3, 6}, {0, 0, 0}, kWidth, kHeight),
                            look_camera({0, 0.4, 8}, {0, 0, 0}, kWidth, kHeight)};  // grazing
    for (const Camera& camera : views)
        for (int method = 0; method < 4; ++method)
            for (int halo = 0; halo < 4; ++halo)
                for (bool normals : {true, false}) {
                    const AoFrame f = world.render(camera, {{"method", method}, {"halo", halo}, {"radius", kRadius}, {"samples", 16}, {"blur", 2}, {"resolution_scale", 0}}, normals);
                    save(std::string("plane_") + kMethods[method] + "_" + kHalos[halo] + (&camera == views ? "" : "_grazing"), f);
                    const Figures fig = measure(f, 0, [](const glm::dvec3&) { return 1.0; });
                    INFO(kMethods[method] << " / " << kHalos[halo] << (normals ? " host normals" : " reconstructed")
                                          << ": mean " << fig.mean << ", min " << fig.min);
                    std::printf("plane  %-12s %-14s %-14s %-8s mean %.4f, 1st percentile %.4f, min %.4f\n", kMethods[method],
                                kHalos[halo], normals ? "host normals" : "reconstructed", &camera == views ? "" : "grazing",
                                fig.mean, fig.low_percentile, fig.min);
                    REQUIRE(fig.pixels > 1000);
                    if (method == 0) {
                        // Half the sphere about every point lies under the plane: grey (less
                        // where the range test drops the plane's points far behind a sample).
                        CHECK(fig.mean > 0.35);
                        CHECK(fig.mean < 0.8);
                    } else {
                        CHECK(fig.mean >= 0.98);
                        CHECK(fig.low_percentile >= 0.95);
                    }
                }
}

// At half resolution without a blur pass, the occlusion pass averages each 2x2 quad of the
// grid (depth-aware) with the pattern turned a quarter between its four pixels. Crytek's
// per-pixel estimate on an open plane scatters widely about its (grey) mean, so the spread
// over the plane shows the averaging: full resolution without blur has none; the half
// resolution upsample alone (bilinear between grid pixels) leaves about 0.75 of the
// spread; with the quad's four rotations it is about 0.4.
TEST_CASE("without the blur, half resolution averages each quad's four rotations", "[ssao][closed_form]") {
    AoWorld world(open_plane());
    const Camera camera = look_camera({0, 3, 6}, {0, 0, 0}, kWidth, kHeight);
    auto spread = [&](int scale, double& mean) {
        const AoFrame f = world.render(camera, {{"method", 0}, {"halo", 0}, {"radius", kRadius}, {"samples", 4},
                                                {"blur", 0}, {"resolution_scale", scale}});
        double sum = 0.0, sum2 = 0.0;
        int n = 0;
        for (int y = 8; y < f.height - 8; ++y)
            for (int x = 8; x < f.width - 8; ++x) {
                const size_t i = f.index(x, y);
                if (!f.covered(i)) continue;
                sum += f.ao[i];
                sum2 += double(f.ao[i]) * f.ao[i];
                ++n;
            }
        REQUIRE(n > 1000);
        mean = sum / n;
        return std::sqrt(std::max(sum2 / n - mean * mean, 0.0));
    };
    double mean_full = 0.0, mean_half = 0.0;
    const double full = spread(0, mean_full), half = spread(1, mean_half);
    std::printf("crytek plane, 4 samples, no blur: spread full resolution %.4f (mean %.4f), half %.4f (mean %.4f)\n",
                full, mean_full, half, mean_half);
    CHECK(full > 0.05);
    CHECK(half < 0.6 * full);
    // Averaging moves no mean.
    CHECK(std::fabs(mean_half - mean_full) < 0.03);

    // An odd size leaves the grid's last column and row without quad partners inside it
    // (their helper pixels lie past the grid): the plane still reads open there.
    const Camera odd = look_camera({0, 3, 6}, {0, 0, 0}, kWidth + 1, kHeight + 1);
    const AoFrame f = world.render(odd, {{"method", 2}, {"radius", kRadius}, {"blur", 0}, {"resolution_scale", 1}});
    double last = 0.0;
    int n = 0;
    for (int y = 0; y < f.height; ++y)
        for (int x = f.width - 2; x < f.width; ++x) {
            const size_t i = f.index(x, y);
            REQUIRE(std::isfinite(f.ao[i]));
            if (f.covered(i)) last += f.ao[i], ++n;
        }
    REQUIRE(n > 50);
    CHECK(last / n >= 0.98);
}

TEST_CASE("a floor beside a wall matches 1 - (acos a - a sqrt(1 - a^2)) / pi", "[ssao][closed_form]") {
    AoWorld world(floor_and_wall());
    Camera orthographic = look_camera({3.2, 2.2, 2.5}, {0, 0.4, 0}, kWidth, kHeight);
    orthographic.projection = glm::ortho(-2.0, 2.0, -1.5, 1.5, 0.05, 50.0);
    const Camera cameras[] = {look_camera({3.2, 2.2, 2.5}, {0, 0.4, 0}, kWidth, kHeight), orthographic};
    for (const Camera& camera : cameras) {
    const char* projection = &camera == &cameras[1] ? "orthographic" : "perspective";
    // Stated tolerance per method (mean absolute error over the pixels within 2 r of the
    // seam, away from the image border); crytek is not held to the closed form.
    const double tolerance[4] = {1.0, 0.10, 0.05, 0.045};
    for (int method = 1; method < 4; ++method)
        for (int halo = 0; halo < 4; ++halo)
            for (bool normals : {true, false}) {
                const AoFrame f = world.render(camera, {{"method", method}, {"halo", halo}, {"radius", kRadius}, {"samples", 16}, {"blur", 2}, {"resolution_scale", 0}}, normals);
                save(std::string("wall_") + kMethods[method] + "_" + kHalos[halo], f);
                const Figures fig = measure(f, 16, [](const glm::dvec3& p) {
                    const double d = std::max(0.0, p.x) + std::max(0.0, p.y);  // one of them is ~0
                    return d <= 2.0 * kRadius ? beside_wall(d, kRadius) : -1.0;
                });
                std::printf("wall   %-12s %-12s %-14s %-14s MAE %.4f over %zu pixels\n", projection, kMethods[method],
                            kHalos[halo], normals ? "host normals" : "reconstructed", fig.mae, fig.pixels);
                INFO(projection << " " << kMethods[method] << " / " << kHalos[halo]
                                << (normals ? " host normals" : " reconstructed"));
                REQUIRE(fig.pixels > 1000);
                CHECK(fig.mae <= tolerance[method]);
            }
    }
}

TEST_CASE("the corner of three planes matches its closed form", "[ssao][closed_form]") {
    AoWorld world(three_plane_corner());
    const Camera camera = look_camera({3.0, 2.6, 3.0}, {0, 0.3, 0}, kWidth, kHeight);
    const double tolerance[4] = {1.0, 0.13, 0.06, 0.045};
    for (int method = 1; method < 4; ++method)
        for (int halo = 0; halo < 4; ++halo) {
            const AoFrame f = world.render(camera, {{"method", method}, {"halo", halo}, {"radius", kRadius}, {"samples", 16}, {"blur", 2}, {"resolution_scale", 0}});
            save(std::string("corner_") + kMethods[method] + "_" + kHalos[halo], f);
            const Figures fig = measure(f, 16, [](const glm::dvec3& p) {
                // The two coordinates other than the (near-zero) one of the point's own plane.
                double c[3] = {std::max(0.0, p.x), std::max(0.0, p.y), std::max(0.0, p.z)};
                std::sort(c, c + 3);
                return c[1] <= 2.0 * kRadius ? in_corner(c[1], c[2], kRadius) : -1.0;
            });
            std::printf("corner %-12s %-14s MAE %.4f over %zu pixels\n", kMethods[method], kHalos[halo], fig.mae,
                        fig.pixels);
            INFO(kMethods[method] << " / " << kHalos[halo]);
            REQUIRE(fig.pixels > 1000);
            CHECK(fig.mae <= tolerance[method]);
        }
}

TEST_CASE("the corner closed form has the known limits", "[ssao][closed_form]") {
    CHECK(in_corner(0.0, 0.0, 1.0) == Approx(0.25).margin(1e-4));
    CHECK(in_corner(0.3, 5.0, 1.0) == Approx(beside_wall(0.3, 1.0)).margin(1e-4));
    CHECK(in_corner(2.0, 2.0, 1.0) == Approx(1.0).margin(1e-6));
}
