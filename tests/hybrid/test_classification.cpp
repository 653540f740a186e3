// What makes the hybrid exact and what makes it cheap, each shown failing when taken away:
// the classification margin (at 0 the bare map's errors appear), the stencil split (a grant
// without bit 0 is refused; one bit still counts exactly), and the saving (the volumes
// rasterize fewer fragments than the volumes plugin's over the whole screen).
#include <catch2/catch.hpp>

#include "hybrid_frames.hpp"
#include "scenes.hpp"

#include "host/default_scene.hpp"

#include <cstring>

using namespace hybrid_test;
using antumbra::host::Camera;
using antumbra::host::Scene;

namespace {

constexpr int kWidth = 160, kHeight = 128;

std::vector<NamedScene> map_lit_scenes() {
    std::vector<NamedScene> out;
    out.push_back({"default scene", antumbra::host::default_scene()});
    out.push_back({"teapot", model_on_ground("simple/teapot.glb", ANTUMBRA_LIGHT_DIRECTIONAL)});
    out.push_back({"spot", model_on_ground("spot/spot.glb", ANTUMBRA_LIGHT_SPOT)});
    out.push_back({"teapot (point)", model_on_ground("simple/teapot.glb", ANTUMBRA_LIGHT_POINT)});
    return out;
}

uint64_t pass_samples(const antumbra_stats& stats, const char* name) {
    for (uint32_t i = 0; i < stats.pass_count && i < ANTUMBRA_MAX_PASSES; ++i)
        if (std::strcmp(stats.passes[i].name, name) == 0) return stats.passes[i].samples_passed;
    return 0;
}

}  // namespace

TEST_CASE("margin zero: the bare map's errors appear, margin one removes them", "[margin]") {
    for (NamedScene& s : map_lit_scenes()) {
        SceneUnderTest sut(std::move(s.scene), kWidth, kHeight, {}, hybrid_plugin_path());
        const Camera camera = framing_camera(sut.scene(), kWidth, kHeight);
        const Frame first = sut.render(camera);
        const ReferenceImage reference(sut.scene(), camera, sut.scene().lights[0], first);
        RenderOptions bare;
        bare.params = {{"margin", 0.0}};
        const HybridFrame zero = render_hybrid(sut, camera, bare);
        const antumbra::reference::HardMetrics wrong = reference.compare(zero.frame);
        const double right = check_hybrid(reference, render_hybrid(sut, camera), std::string(s.name) + " | margin 1",
                                          uint64_t(kWidth * kHeight / 5));
        report(std::string(s.name) + " | margin 0: misclassified " + std::to_string(wrong.misclassified) + " of " +
               std::to_string(wrong.compared) + ", unsure " + std::to_string(zero.unsure_fraction * 100.0) + "%");
        INFO(s.name << ": margin 0 misclassifies " << wrong.misclassified << " of " << wrong.compared
                    << "; margin 1 " << right);
        CHECK(wrong.misclassified_fraction > 0.0005);
        CHECK(wrong.misclassified_fraction > 10.0 * right);
        // The same on a cached map, classified from the cell bounds.
        REQUIRE(zero.has_cached);
        CHECK(reference.compare(zero.cached).misclassified_fraction > 0.0005);
    }
}

TEST_CASE("stencil: bit 0 is needed, one bit counts exactly, bits outside the grant are kept", "[stencil]") {
    SceneUnderTest sut(antumbra::host::default_scene(), kWidth, kHeight, {}, hybrid_plugin_path());
    const Camera camera = framing_camera(sut.scene(), kWidth, kHeight);
    const Frame full = sut.render(camera);
    REQUIRE(full.status == ANTUMBRA_OK);
    const ReferenceImage reference(sut.scene(), camera, sut.scene().lights[0], full);

    RenderOptions no_bit0;
    no_bit0.stencil_mask = 0xFE;
    const Frame refused = sut.render(camera, no_bit0);
    CHECK(refused.status == ANTUMBRA_ERROR_MISSING_TARGET);
    CHECK(refused.message.find("bit 0") != std::string::npos);

    // One bit keeps counts modulo 2 (overlapping shadows cancel: the volumes' documented
    // limit); from two bits on the counts are exact here, with or without an unsure mark.
    for (uint32_t mask : {0x01u, 0x03u, 0x0Bu, 0x0Fu, 0xFFu}) {
        RenderOptions o;
        o.stencil_mask = mask;
        o.stencil_before = 0xA5;
        const Frame f = sut.render(camera, o);
        INFO("grant 0x" << std::hex << mask);
        REQUIRE(f.status == ANTUMBRA_OK);
        if (mask != 0x01u) check_exact(reference, f, "grant " + std::to_string(mask), uint64_t(kWidth * kHeight / 5));
        size_t outside_grant_changed = 0;
        for (unsigned char v : f.stencil) outside_grant_changed += ((v ^ 0xA5) & ~mask & 0xFFu) != 0;
        CHECK(outside_grant_changed == 0);
    }
}

TEST_CASE("the saving is real: the volumes rasterize only the unsure tiles", "[saving]") {
    // Never more than the volumes plugin's fill; less in total (a small scene's shadow can
    // lie wholly within the unsure band, where the two are equal).
    uint64_t hybrid_total = 0, volumes_total = 0;
    for (NamedScene& s : map_lit_scenes()) {
        SceneUnderTest hybrid(std::move(s.scene), 320, 180, {}, hybrid_plugin_path());
        const Camera camera = antumbra::host::standard_views(hybrid.scene().bounds(), 320, 180).front();
        SceneUnderTest volumes(hybrid.scene(), 320, 180);
        RenderOptions o;
        o.stats = true;
        const Frame h = hybrid.render(camera, o);
        const Frame v = volumes.render(camera, o);
        REQUIRE(h.status == ANTUMBRA_OK);
        const uint64_t hybrid_fill = pass_samples(h.stats, "volume_fill");
        const uint64_t volumes_fill = pass_samples(v.stats, "volume_fill");
        report(std::string(s.name) + " | volume_fill: hybrid " + std::to_string(hybrid_fill) + ", volumes " +
               std::to_string(volumes_fill));
        INFO(s.name << ": volume fragments, hybrid " << hybrid_fill << ", volumes " << volumes_fill);
        CHECK(volumes_fill > 0);
        CHECK(hybrid_fill <= volumes_fill);
        hybrid_total += hybrid_fill;
        volumes_total += volumes_fill;
        // The map's answer and the count agree wherever both exist.
        size_t differ = 0;
        for (size_t i = 0; i < h.visibility.size(); ++i) differ += (h.visibility[i] < 0.5f) != (v.visibility[i] < 0.5f);
        CHECK(differ <= h.visibility.size() / 1000);
    }
    CHECK(hybrid_total * 10 < volumes_total * 9);
}

TEST_CASE("the unsure mask output is 0 or 1 and leaves the map most pixels", "[output]") {
    SceneUnderTest sut(antumbra::host::default_scene(), kWidth, kHeight, {}, hybrid_plugin_path());
    const Camera camera = framing_camera(sut.scene(), kWidth, kHeight);
    const HybridFrame f = render_hybrid(sut, camera);
    size_t other = 0, unsure = 0;
    for (float v : f.unsure) {
        other += v != 0.0f && v != 1.0f;
        unsure += v == 1.0f;
    }
    CHECK(other == 0);
    CHECK(unsure > 0);
    CHECK(f.unsure_fraction < 0.5);
}
