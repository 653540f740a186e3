// Adaptive sampling inside a host viewport that is offset in its targets and not a whole
// number of the refinement's 16 x 16 tiles: the mask must be the one the same camera gives
// over a whole target of the viewport's size, and nothing outside the viewport may be
// written. The refinement pass draws only the tiles the classify pass listed
// (unsure_region.hpp), so this checks that the tile grid, the flags and the quads all follow
// the viewport, partial tiles at its far edges included.
//
// Not bit for bit: the G-buffer drawn at an offset rasterises depth a few ulps apart, and a
// few comparisons of the maps flip. Fixed sampling shows the same (measured at 64 samples:
// 233-258 pixels differ, mean 1.3-2.4e-5, at most 2 by more than 0.05, the largest 0.078),
// so the bounds are those, for fixed and adaptive alike. Volumes (seventh session): fixed
// and adaptive alike too, and adaptive's refined pixels equal fixed volumes' exactly.
//
// Planted fault (how this test was shown to fail): list_tile taking the tile of the window
// position instead of the viewport-relative one (`px / kUnsureTileSize`) leaves flagged
// pixels of the offset render unrefined: mean 5.3e-4 / 8.5e-4 (rect / sphere), 38 / 75
// pixels more than 0.05 apart, the largest 0.15 / 0.17. Adaptive volumes' scissor box
// taken viewport-relative instead of in window coordinates fails 8 of the 64 assertions
// (rect: mean 0.022, 318 pixels apart, 317 refined pixels off fixed volumes').
#include "harness.hpp"
#include "scenes.hpp"

#include "host/image_io.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace shadowtest;

namespace {

constexpr int kWidth = 120, kHeight = 90;  // 7.5 x 5.6 tiles
constexpr int kOffsetX = 13, kOffsetY = 9;
constexpr int kTargetWidth = kWidth + kOffsetX + 11, kTargetHeight = kHeight + kOffsetY + 6;
constexpr float kSentinel = -5.0f;

Scene spot_under(antumbra_light_type type) {
    Scene s = model_on_ground("spot/spot.glb", "spot");
    antumbra_light_desc light = antumbra::host::area_light_for(s.bounds(), type);
    light.size[0] *= 2.0;  // a wide penumbra: many tiles flagged, some at the viewport's edges
    light.size[1] *= 2.0;
    s.lights = {light};
    return s;
}

// The technique's mask of `camera` in a target of width x height, drawn inside `viewport`.
std::vector<float> render_in(World& world, Technique& t, const Camera& camera, int width, int height,
                             const int viewport[4]) {
    const GladGLContext& gl = Gl::get().gl();
    antumbra::host::GBuffer gbuffer(gl, width, height);
    world.renderer().draw_gbuffer(gbuffer, camera, viewport);
    const antumbra_frame_desc frame = gbuffer.frame(camera, 0xFF, viewport);
    gl.ClearTexImage(gbuffer.visibility(), 0, GL_RED, GL_FLOAT, &kSentinel);
    REQUIRE(antumbra_technique_render(t.get(), world.handle(), world.light(0), &frame, nullptr) == ANTUMBRA_OK);
    return antumbra::host::read_red_float(gl, gbuffer.visibility(), width, height);
}

}  // namespace

TEST_CASE("adaptive in an offset viewport of partial tiles: the whole target's mask, nothing written outside",
          "[arealight][adaptive]") {
    struct Config {
        const char* name;
        bool adaptive, volumes;
    };
    // Adaptive volumes also scissor each refinement sample's count to the listed tiles'
    // bounding box, in window coordinates: the offset must follow there too.
    const Config configs[] = {{"64 fixed samples", false, false},
                              {"adaptive 16 of 64", true, false},
                              {"64 fixed volumes", false, true},
                              {"adaptive volumes 16 of 64", true, true}};
    for (antumbra_light_type type : {ANTUMBRA_LIGHT_AREA_RECT, ANTUMBRA_LIGHT_AREA_SPHERE}) {
        std::vector<float> fixed_volumes_inset;  // the offset render of 64 fixed volumes
        for (const Config& config : configs) {
            INFO((type == ANTUMBRA_LIGHT_AREA_RECT ? "rect light, " : "sphere light, ") << config.name);
            World world(spot_under(type));
            const double d = world.scene().bounds().radius() / 2.1;
            Camera cam = look_camera({1.1 * d, 0.8 * d, 1.5 * d}, {0.0, 0.25 * d, 0.0}, kWidth, 0.9, 0.01 * d,
                                     20.0 * d);
            cam.width = kWidth;  // the same (square) projection in both renders, stretched alike
            cam.height = kHeight;
            Technique t("arealight");
            t.set("samples", 64).set("adaptive", config.adaptive ? 1 : 0).set("coarse_samples", 16);
            t.set("sample_technique", config.volumes ? 1 : 0);

            const int whole[4] = {0, 0, kWidth, kHeight};
            const std::vector<float> plain = render_in(world, t, cam, kWidth, kHeight, whole);
            const int offset[4] = {kOffsetX, kOffsetY, kWidth, kHeight};
            const std::vector<float> inset = render_in(world, t, cam, kTargetWidth, kTargetHeight, offset);

            size_t penumbra = 0, far_apart = 0, outside_written = 0;
            double largest = 0.0, sum = 0.0;
            for (int y = 0; y < kHeight; ++y)
                for (int x = 0; x < kWidth; ++x) {
                    const float a = plain[size_t(y) * kWidth + size_t(x)];
                    const float b = inset[size_t(y + kOffsetY) * kTargetWidth + size_t(x + kOffsetX)];
                    penumbra += a > 0.0f && a < 1.0f;
                    const double e = std::abs(double(a) - double(b));
                    largest = std::max(largest, e);
                    sum += e;
                    far_apart += e > 0.05;
                }
            for (int y = 0; y < kTargetHeight; ++y)
                for (int x = 0; x < kTargetWidth; ++x) {
                    const bool inside =
                        x >= kOffsetX && x < kOffsetX + kWidth && y >= kOffsetY && y < kOffsetY + kHeight;
                    if (!inside) outside_written += inset[size_t(y) * kTargetWidth + size_t(x)] != kSentinel;
                }
            const double mean = sum / double(kWidth * kHeight);
            // Volumes count each sample exactly against depth that differs by ulps: a
            // sample flips at a few more silhouette pixels (fixed volumes, sphere: 7
            // pixels more than 0.05 apart, the largest 1/15).
            const size_t far_apart_bound = config.volumes ? 10 : 5;
            // The refined pixels of adaptive volumes hold fixed volumes' exact sums in the
            // same offset render: a tile or scissor box off the viewport breaks this.
            size_t refined_differ = 0;
            if (config.volumes && !config.adaptive) fixed_volumes_inset = inset;
            if (config.volumes && config.adaptive)
                for (size_t i = 0; i < inset.size(); ++i)
                    refined_differ += inset[i] > 0.0f && inset[i] < 1.0f && inset[i] != fixed_volumes_inset[i];
            INFO(penumbra << " penumbra pixels; offset vs whole: mean " << mean << ", largest " << largest << ", "
                          << far_apart << " pixels more than 0.05 apart; " << refined_differ
                          << " refined pixels differ from fixed volumes");
            CHECK(penumbra > 200);
            CHECK(mean <= 1e-4);
            CHECK(far_apart <= far_apart_bound);
            CHECK(largest <= 0.1);
            CHECK(outside_written == 0);
            CHECK(refined_differ == 0);
        }
    }
}
