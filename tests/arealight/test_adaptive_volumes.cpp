// Adaptive sampling with sample_technique = volumes (issue 13): each coarse sample's count
// is exact, so where the coarse samples agree the pixel is final, and the others are
// counted only in the screen tiles where they disagree. Against fixed volumes of the same
// N: the same value at every refined pixel (the same samples, counted exactly), and at the
// others the coarse samples' unanimous 0 or 1; the MAE against the reference within a
// stated margin of fixed N's, the host's stencil outside the granted run and its GL state
// untouched.
#include <catch2/catch.hpp>

#include "scenes.hpp"
#include "soft_compare.hpp"

#include "host/default_scene.hpp"
#include "host/image_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace arealighttest;

namespace {

constexpr int kImage = 128;

Camera close_view(const Scene& s) { return arealighttest::close_view(s, kImage); }

Technique& volumes(Technique& t, int samples, bool adaptive) {
    t.set("samples", samples).set("sample_technique", 1).set("adaptive", adaptive ? 1 : 0).set("coarse_samples", 16);
    return t;
}

struct Agreement {
    size_t refined_differ = 0;  // pixels neither 0 nor 1 in the adaptive mask that differ from fixed N
    size_t coarse_differ = 0;   // pixels the coarse samples settled (0 or 1) where fixed N reads otherwise
    size_t settled = 0;         // covered pixels the adaptive mask reads 0 or 1
    size_t covered = 0;
};

Agreement agreement(const Frame& adaptive, const Frame& fixed) {
    Agreement a;
    for (size_t i = 0; i < adaptive.visibility.size(); ++i) {
        if (adaptive.instance[i] < 0) continue;
        ++a.covered;
        const float v = adaptive.visibility[i], f = fixed.visibility[i];
        const bool settled = v == 0.0f || v == 1.0f;
        a.settled += settled;
        if (!settled)
            a.refined_differ += std::fabs(v - f) > 1e-6f;
        else
            a.coarse_differ += v != f;
    }
    return a;
}

}  // namespace

// Planted fault: a refinement that draws only every other listed tile (the skipped tiles'
// pixels keep the coarse sums but are divided by N) fails 11 of the 20 assertions (every
// case's refined-pixel and MAE checks). Refining only the flagged pixels of a listed tile,
// not all of them, fails the bunny + sphere's MAE (0.00607 vs 0.00525 fixed) and the
// settled-pixel bound on the disc and the bunny (54-137 pixels).
TEST_CASE("adaptive volumes: fixed N's value at every refined pixel, the coarse samples' 0 or 1 elsewhere",
          "[arealight][volumes][adaptive][reference]") {
    struct Case {
        const char* model;
        const char* name;
        antumbra_light_type type;
        int samples[2];
    };
    // Spot at 64 and 256 samples; the bunny (144k triangles, each sample's silhouettes
    // extracted afresh) at 64 only, to keep the test short.
    const Case cases[] = {{"spot/spot.glb", "spot", ANTUMBRA_LIGHT_AREA_RECT, {64, 256}},
                          {"spot/spot.glb", "spot", ANTUMBRA_LIGHT_AREA_DISC, {64, 256}},
                          {"bunny_closed_144k/bunny_closed_144k.glb", "bunny", ANTUMBRA_LIGHT_AREA_SPHERE, {64, 0}}};
    for (const Case& c : cases) {
        SoftWorld sw(model_with_light(c.model, c.name, c.type, 2.0));
        const Camera cam = close_view(sw.scene());
        for (int n : c.samples) {
            if (n == 0) continue;
            Technique fixed("arealight"), adaptive("arealight");
            volumes(fixed, n, false);
            volumes(adaptive, n, true);
            const Soft f = sw.compare(fixed, 0, cam);
            const Soft a = sw.compare(adaptive, 0, cam,
                                      std::string("arealight_adaptive_volumes_") + c.name + std::to_string(c.type) +
                                          "_" + std::to_string(n));
            const Agreement g = agreement(a.frame, f.frame);
            const double fa = f.metrics.mean_absolute_error, aa = a.metrics.mean_absolute_error;
            INFO(c.name << " light " << c.type << ", " << n << " samples: MAE fixed " << fa << ", adaptive 16 of " << n
                        << " " << aa << " (max " << a.metrics.max_error << "); " << g.settled << " of " << g.covered
                        << " pixels settled by the coarse samples, " << g.coarse_differ
                        << " of them differ from fixed, " << g.refined_differ << " refined pixels differ");
            // The refined pixels summed the same samples, each counted exactly: the same value.
            CHECK(g.refined_differ == 0);
            // Where 16 well-spread samples all agree, the other N - 16 rarely see otherwise
            // (a caster slipping between them): at most 0.5 % of the covered pixels.
            CHECK(g.coarse_differ <= g.covered / 200);
            // So the error is fixed N's within a few per cent (the settled pixels that missed
            // a thin penumbra), and most pixels end at the coarse stage.
            CHECK(aa <= fa * 1.05 + 2e-5);
            CHECK(g.settled > g.covered / 2);
        }
    }
}

TEST_CASE("adaptive volumes: only the granted run of stencil bits is written, GL state unchanged, repeatable",
          "[arealight][volumes][adaptive]") {
    World world(model_with_light("spot/spot.glb", "spot", ANTUMBRA_LIGHT_AREA_DISC, 2.0));
    const Camera cam = close_view(world.scene());
    Gl& g = Gl::get();
    const GladGLContext& gl = g.gl();
    antumbra::host::GBuffer gbuffer(gl, cam.width, cam.height);
    world.renderer().draw_gbuffer(gbuffer, cam);
    // The host keeps its own bits above the granted run (0x0F): 0xA0 everywhere, and 0x05
    // in the run, which the technique may overwrite. Each render is a fresh adaptive 16 of 64.
    const GLint host_stencil = 0xA5;
    auto render_granting = [&](uint32_t stencil_mask) {
        gl.ClearNamedFramebufferiv(gbuffer.framebuffer(), GL_STENCIL, 0, &host_stencil);
        Technique t("arealight");
        volumes(t, 64, true);
        antumbra_frame_desc frame = gbuffer.frame(cam, stencil_mask);
        REQUIRE(antumbra_technique_render(t.get(), world.handle(), world.light(0), &frame, nullptr) == ANTUMBRA_OK);
        return antumbra::host::read_red_float(gl, gbuffer.visibility(), cam.width, cam.height);
    };
    const std::vector<float> first = render_granting(0x0F);
    std::vector<uint8_t> stencil(size_t(cam.width) * cam.height);
    gl.GetTextureImage(gbuffer.depth_stencil(), 0, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, GLsizei(stencil.size()),
                       stencil.data());
    size_t outside_run_changed = 0;
    for (uint8_t s : stencil) outside_run_changed += (s & 0xF0u) != 0xA0u;
    CHECK(outside_run_changed == 0);
    // A 4-bit count is exact up to 15 overlapping volumes: the mask equals the 8-bit one's.
    CHECK(render_granting(0xFF) == first);

    RenderOptions check_state;
    check_state.check_state = true;
    Technique twin("arealight");
    volumes(twin, 64, true);
    const Frame again = render(world, twin, world.light(0), cam, check_state);
    CHECK(again.visibility == first);
    for (const std::string& d : again.state_changes) FAIL_CHECK("GL state changed: " << d);
    size_t partial = 0;
    for (float v : again.visibility) partial += v > 0.0f && v < 1.0f;
    CHECK(partial > 100);  // a penumbra was refined
}
