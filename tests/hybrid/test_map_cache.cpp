// The hybrid's per-light map cache: a static light seen by a moving camera keeps its map,
// edge map and cell bounds (only the classification and the count run again), each light
// keeps its own, and a light that is re-submitted redraws. Every cached frame is held to the
// reference like a fresh one, and agrees with a fresh technique's frame.
#include <catch2/catch.hpp>

#include "hybrid_frames.hpp"
#include "scenes.hpp"

#include "host/camera.hpp"

#include <cstring>

using namespace hybrid_test;
using antumbra::host::Camera;

namespace {

constexpr int kWidth = 160, kHeight = 128;

bool has_pass(const antumbra_stats& stats, const char* prefix) {
    for (uint32_t i = 0; i < stats.pass_count && i < ANTUMBRA_MAX_PASSES; ++i)
        if (std::strncmp(stats.passes[i].name, prefix, std::strlen(prefix)) == 0) return true;
    return false;
}
bool drew_map(const Frame& f) {
    return has_pass(f.stats, "shadow_map") || has_pass(f.stats, "edge_map") || has_pass(f.stats, "cube_face");
}

struct KeptTechnique {
    antumbra_technique* technique = nullptr;
    KeptTechnique() {
        World& w = World::get();
        REQUIRE(antumbra_technique_create(w.context(), w.plugin(hybrid_plugin_path()), &technique) == ANTUMBRA_OK);
    }
    ~KeptTechnique() { antumbra_technique_destroy(technique); }
    RenderOptions options(size_t light = 0) const {
        RenderOptions o;
        o.technique = technique;
        o.light = light;
        o.params = {{"classify", 1.0}};  // always_classify: the map path on every call
        return o;
    }
};

size_t classes_differing(const Frame& a, const Frame& b) {
    size_t differ = 0;
    for (size_t i = 0; i < a.visibility.size(); ++i) differ += (a.visibility[i] < 0.5f) != (b.visibility[i] < 0.5f);
    return differ;
}

}  // namespace

TEST_CASE("a static light keeps its maps while the camera moves round it", "[cache]") {
    for (antumbra_light_type type : {ANTUMBRA_LIGHT_SPOT, ANTUMBRA_LIGHT_POINT}) {
        SceneUnderTest sut(model_on_ground("simple/teapot.glb", type), kWidth, kHeight, {}, hybrid_plugin_path());
        const std::vector<Camera> views = antumbra::host::standard_views(sut.scene().bounds(), kWidth, kHeight);
        REQUIRE(views.size() == 4);
        KeptTechnique kept;
        int maps_drawn = 0;
        for (int round = 0; round < 2; ++round) {
            for (const Camera& view : views) {
                const Frame f = sut.render(view, kept.options());
                REQUIRE(f.status == ANTUMBRA_OK);
                const std::string label = std::string(antumbra::host::light_type_name(type)) + " | round " +
                                          std::to_string(round) + " | " + view.name;
                INFO(label);
                CHECK(has_pass(f.stats, "classify"));
                maps_drawn += drew_map(f);
                // A spot's fit does not depend on the camera: one map for every view. A point
                // light draws the faces a view needs, then their union: never in round two.
                if (type == ANTUMBRA_LIGHT_SPOT) CHECK(drew_map(f) == (round == 0 && &view == &views.front()));
                if (round == 1) CHECK(!drew_map(f));
                if (round == 1) {
                    const ReferenceImage reference(sut.scene(), view, sut.scene().lights[0], f);
                    check_exact(reference, f, label, kWidth * kHeight / 10);
                    const Frame fresh = sut.render(view);
                    REQUIRE(fresh.status == ANTUMBRA_OK);
                    CHECK(classes_differing(f, fresh) <= f.visibility.size() / 1000);
                }
            }
        }
        report(std::string(antumbra::host::light_type_name(type)) + ": maps drawn over 8 calls at 4 views: " +
               std::to_string(maps_drawn));
        CHECK(maps_drawn >= 1);
    }
}

TEST_CASE("each light keeps its own maps, and a re-submitted light redraws", "[cache]") {
    antumbra::host::Scene scene = model_on_ground("simple/teapot.glb", ANTUMBRA_LIGHT_SPOT);
    antumbra_light_desc second = scene.lights[0];
    second.position[0] = 1.7;  // the other side
    second.direction[0] = -second.direction[0];
    scene.lights.push_back(second);
    SceneUnderTest sut(std::move(scene), kWidth, kHeight, {}, hybrid_plugin_path());
    const Camera camera = framing_camera(sut.scene(), kWidth, kHeight);
    KeptTechnique kept;
    // A, B, A, B: each light's map is drawn once; the second use of each forms its bounds.
    const bool expect_drawn[] = {true, true, false, false};
    const bool expect_bounds[] = {false, false, true, true};
    Frame frames[4];
    for (int call = 0; call < 4; ++call) {
        frames[call] = sut.render(camera, kept.options(size_t(call % 2)));
        REQUIRE(frames[call].status == ANTUMBRA_OK);
        INFO("call " << call << " (light " << (call % 2 ? "B" : "A") << ")");
        CHECK(drew_map(frames[call]) == expect_drawn[call]);
        CHECK(has_pass(frames[call].stats, "cell_bounds") == expect_bounds[call]);
    }
    for (int light = 0; light < 2; ++light) {
        // The cached call equals the call that drew the map, up to ties on silhouettes.
        CHECK(classes_differing(frames[light], frames[light + 2]) <= frames[light].visibility.size() / 1000);
        const ReferenceImage reference(sut.scene(), camera, sut.scene().lights[size_t(light)], frames[light + 2]);
        check_exact(reference, frames[light + 2], light ? "light B, cached" : "light A, cached", kWidth * kHeight / 10);
    }
    // Re-submitting light A (a new generation, as a moved light gets) redraws its map; B keeps its own.
    REQUIRE(antumbra_light_update(sut.registered().get(), sut.registered().lights()[0], &sut.scene().lights[0]) ==
            ANTUMBRA_OK);
    const Frame redrawn = sut.render(camera, kept.options(0));
    REQUIRE(redrawn.status == ANTUMBRA_OK);
    CHECK(drew_map(redrawn));
    CHECK(!has_pass(redrawn.stats, "cell_bounds"));
    const Frame still = sut.render(camera, kept.options(1));
    REQUIRE(still.status == ANTUMBRA_OK);
    CHECK(!drew_map(still));
}

TEST_CASE("a prepare call reports cached only when it ran no pass", "[cache]") {
    SceneUnderTest sut(model_on_ground("simple/teapot.glb", ANTUMBRA_LIGHT_SPOT), kWidth, kHeight, {},
                       hybrid_plugin_path());
    const Camera camera = framing_camera(sut.scene(), kWidth, kHeight);
    KeptTechnique kept;
    for (const auto& [name, value] : kept.options().params)
        REQUIRE(antumbra_technique_set_param(kept.technique, World::get().param_id(name.c_str(), hybrid_plugin_path()),
                                             value) == ANTUMBRA_OK);
    // The map is drawn and classified once, so the next use of it forms its cell bounds.
    REQUIRE(sut.render(camera, kept.options()).status == ANTUMBRA_OK);
    auto prepare = [&] {
        antumbra_frame_desc frame = sut.gbuffer().frame(camera, 0xFF);
        antumbra_stats stats{};
        stats.struct_size = sizeof stats;
        REQUIRE(antumbra_technique_prepare(kept.technique, sut.registered().get(), sut.registered().lights().at(0),
                                           &frame, &stats) == ANTUMBRA_OK);
        return stats;
    };
    // This prepare forms the bounds: a pass ran, so nothing was simply reused.
    const antumbra_stats forming = prepare();
    CHECK(has_pass(forming, "cell_bounds"));
    CHECK(forming.cached == 0);
    // The next finds everything made: no pass, cached.
    const antumbra_stats kept_all = prepare();
    CHECK(kept_all.pass_count == 0);
    CHECK(kept_all.cached == 1);
}
