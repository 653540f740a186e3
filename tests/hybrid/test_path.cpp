// The hybrid's `classify` parameter end to end: each forced path is exact and reported by
// antumbra.hybrid_path/1; automatic follows a cost the test injects (so the decision
// cannot flake), draws no map while plain volumes are cheaper, and times itself without a
// cost source; a point light classifies through its cube map; with nothing casting no
// path runs and the call says so.
#include <catch2/catch.hpp>

#include "hybrid_frames.hpp"
#include "scenes.hpp"

#include "host/default_scene.hpp"

#include <antumbra/ext/hybrid_path.h>

#include <cstring>

using namespace hybrid_test;
using antumbra::host::Camera;

namespace {

constexpr int kWidth = 160, kHeight = 128;
enum Classify { kAuto = 0, kAlways = 1, kNever = 2 };

bool has_pass(const antumbra_stats& stats, const char* name) {
    for (uint32_t i = 0; i < stats.pass_count && i < ANTUMBRA_MAX_PASSES; ++i)
        if (std::strcmp(stats.passes[i].name, name) == 0) return true;
    return false;
}

// A technique kept across calls, with the extension.
struct Kept {
    antumbra_technique* technique = nullptr;
    const antumbra_ext_hybrid_path* ext = nullptr;
    void* instance = nullptr;
    Kept() {
        World& w = World::get();
        REQUIRE(antumbra_technique_create(w.context(), w.plugin(hybrid_plugin_path()), &technique) == ANTUMBRA_OK);
        ext = static_cast<const antumbra_ext_hybrid_path*>(
            antumbra_technique_get_extension(technique, ANTUMBRA_EXT_HYBRID_PATH, &instance));
        REQUIRE(ext);
        REQUIRE(instance);
    }
    ~Kept() { antumbra_technique_destroy(technique); }
    antumbra_hybrid_path_info last() const {
        antumbra_hybrid_path_info info{};
        REQUIRE(ext->last_call(instance, &info) == ANTUMBRA_OK);
        return info;
    }
};

RenderOptions kept_options(const Kept& k, Classify mode) {
    RenderOptions o;
    o.technique = k.technique;
    o.params = {{"classify", double(mode)}};
    return o;
}

size_t pixels_differing(const Frame& a, const Frame& b) {
    size_t differ = 0;
    for (size_t i = 0; i < a.visibility.size(); ++i) differ += (a.visibility[i] < 0.5f) != (b.visibility[i] < 0.5f);
    return differ;
}

struct Costs {
    double classify_ms, volumes_ms;
    int calls = 0;
};
double injected(void* user, uint32_t, antumbra_hybrid_path path) {
    Costs* c = static_cast<Costs*>(user);
    ++c->calls;
    return path == ANTUMBRA_HYBRID_PATH_CLASSIFY ? c->classify_ms : c->volumes_ms;
}

}  // namespace

TEST_CASE("forced paths: both exact, the same mask, each reported", "[path]") {
    std::vector<NamedScene> scenes;
    scenes.push_back({"default scene", antumbra::host::default_scene()});
    scenes.push_back({"teapot", model_on_ground("simple/teapot.glb", ANTUMBRA_LIGHT_DIRECTIONAL)});
    scenes.push_back({"teapot (point)", model_on_ground("simple/teapot.glb", ANTUMBRA_LIGHT_POINT)});
    for (NamedScene& s : scenes) {
        const bool point = s.scene.lights[0].type == ANTUMBRA_LIGHT_POINT;
        SceneUnderTest sut(std::move(s.scene), kWidth, kHeight, {}, hybrid_plugin_path());
        const Camera camera = framing_camera(sut.scene(), kWidth, kHeight);
        Kept kept;
        antumbra_hybrid_path_info none{};
        CHECK(kept.ext->last_call(kept.instance, &none) == ANTUMBRA_ERROR_INVALID_STATE);
        CHECK(kept.ext->last_call(kept.instance, nullptr) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
        CHECK(kept.ext->last_call(nullptr, &none) == ANTUMBRA_ERROR_INVALID_ARGUMENT);

        const Frame classified = sut.render(camera, kept_options(kept, kAlways));
        REQUIRE(classified.status == ANTUMBRA_OK);
        const antumbra_hybrid_path_info a = kept.last();
        const Frame counted = sut.render(camera, kept_options(kept, kNever));
        REQUIRE(counted.status == ANTUMBRA_OK);
        const antumbra_hybrid_path_info n = kept.last();
        INFO(s.name);
        CHECK(a.path == ANTUMBRA_HYBRID_PATH_CLASSIFY);
        CHECK(a.reason == ANTUMBRA_HYBRID_REASON_FORCED);
        CHECK(a.light_id == sut.registered().lights().at(0).id);
        CHECK(has_pass(classified.stats, "classify"));
        // A point light's map is the cube block's, drawn face by face, and its edge map.
        CHECK(has_pass(classified.stats, "edge_map") == point);
        CHECK(has_pass(classified.stats, "cube_face_-y") == point);
        CHECK(n.path == ANTUMBRA_HYBRID_PATH_VOLUMES);
        CHECK(n.reason == ANTUMBRA_HYBRID_REASON_FORCED);
        CHECK(!has_pass(counted.stats, "classify"));
        CHECK(!has_pass(counted.stats, "shadow_map"));
        CHECK(!has_pass(counted.stats, "edge_map"));
        CHECK(has_pass(counted.stats, "volumes"));

        const ReferenceImage reference(sut.scene(), camera, sut.scene().lights[0], classified);
        check_exact(reference, classified, std::string(s.name) + " | always_classify", kWidth * kHeight / 5);
        check_exact(reference, counted, std::string(s.name) + " | never_classify", kWidth * kHeight / 5);
        // The map's answer and the count agree wherever both exist (ties on silhouettes apart).
        CHECK(pixels_differing(classified, counted) <= classified.visibility.size() / 1000);
    }
}

TEST_CASE("auto follows the injected cost: no map while plain volumes are cheaper", "[path][auto]") {
    for (const antumbra_light_type type : {uint32_t(ANTUMBRA_LIGHT_DIRECTIONAL), uint32_t(ANTUMBRA_LIGHT_POINT)}) {
        SceneUnderTest sut(model_on_ground("simple/teapot.glb", type), kWidth, kHeight, {}, hybrid_plugin_path());
        const Camera camera = framing_camera(sut.scene(), kWidth, kHeight);
        const std::string map_pass = type == ANTUMBRA_LIGHT_POINT ? "edge_map" : "shadow_map";
        for (const bool classifying_is_dearer : {true, false}) {
            INFO(antumbra::host::light_type_name(type));
            INFO((classifying_is_dearer ? "classifying costs 30 ms, volumes 10" : "classifying 10 ms, volumes 30"));
            Kept kept;
            Costs costs = classifying_is_dearer ? Costs{30.0, 10.0} : Costs{10.0, 30.0};
            REQUIRE(kept.ext->set_cost_source(kept.instance, &injected, &costs) == ANTUMBRA_OK);
            // Warm-up (3 measured calls on the classify path), then a probe of 3 on the volumes.
            std::vector<uint32_t> paths;
            Frame f;
            for (int call = 0; call < 8; ++call) {
                f = sut.render(camera, kept_options(kept, kAuto));
                REQUIRE(f.status == ANTUMBRA_OK);
                paths.push_back(kept.last().path);
            }
            CHECK(costs.calls == 8);
            const std::vector<uint32_t> c3 = {1, 1, 1}, v3 = {2, 2, 2};
            CHECK(std::vector<uint32_t>(paths.begin(), paths.begin() + 3) == c3);
            CHECK(std::vector<uint32_t>(paths.begin() + 3, paths.begin() + 6) == v3);
            const antumbra_hybrid_path_info info = kept.last();
            CHECK(info.reason == ANTUMBRA_HYBRID_REASON_MEASURED);
            CHECK(info.classify_ms == costs.classify_ms);
            CHECK(info.volumes_ms == costs.volumes_ms);
            CHECK(info.calls_until_probe > 0);
            if (classifying_is_dearer) {
                CHECK(info.path == ANTUMBRA_HYBRID_PATH_VOLUMES);
                CHECK(!has_pass(f.stats, map_pass.c_str()));
                CHECK(!has_pass(f.stats, "classify"));
            } else {
                CHECK(info.path == ANTUMBRA_HYBRID_PATH_CLASSIFY);
                CHECK(has_pass(f.stats, "classify"));
            }
            const ReferenceImage reference(sut.scene(), camera, sut.scene().lights[0], f);
            check_exact(reference, f, "teapot | auto, injected", kWidth * kHeight / 5);
            // A forced mode ignores the source and the chooser.
            const Frame forced = sut.render(camera, kept_options(kept, kAlways));
            CHECK(kept.last().reason == ANTUMBRA_HYBRID_REASON_FORCED);
            CHECK(costs.calls == 8);
            REQUIRE(forced.status == ANTUMBRA_OK);
            CHECK(kept.ext->set_cost_source(nullptr, nullptr, nullptr) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
        }
    }
}

TEST_CASE("auto times itself: both paths get a measured cost", "[path][auto]") {
    SceneUnderTest sut(model_on_ground("simple/teapot.glb", ANTUMBRA_LIGHT_DIRECTIONAL), kWidth, kHeight, {},
                       hybrid_plugin_path());
    const Camera camera = framing_camera(sut.scene(), kWidth, kHeight);
    Kept kept;
    Frame f;
    for (int call = 0; call < 14; ++call) {
        f = sut.render(camera, kept_options(kept, kAuto));
        REQUIRE(f.status == ANTUMBRA_OK);
        const antumbra_hybrid_path_info i = kept.last();
        report("call " + std::to_string(call) + ": path " + std::to_string(i.path) + " reason " +
               std::to_string(i.reason) + ", classify " + std::to_string(i.classify_ms) + " ms, volumes " +
               std::to_string(i.volumes_ms) + " ms");
    }
    const antumbra_hybrid_path_info info = kept.last();
    INFO("classify " << info.classify_ms << " ms, volumes " << info.volumes_ms << " ms");
    report("teapot 160x128, self-timed: classify " + std::to_string(info.classify_ms) + " ms, volumes " +
           std::to_string(info.volumes_ms) + " ms, path " + std::to_string(info.path));
    CHECK(info.classify_ms > 0.0);
    CHECK(info.volumes_ms > 0.0);
    CHECK((info.path == ANTUMBRA_HYBRID_PATH_CLASSIFY || info.path == ANTUMBRA_HYBRID_PATH_VOLUMES));
    const ReferenceImage reference(sut.scene(), camera, sut.scene().lights[0], f);
    check_exact(reference, f, "teapot | auto, self-timed", kWidth * kHeight / 5);
}

TEST_CASE("nothing casting: no map and no path, reported as such", "[path]") {
    for (antumbra_light_type type : {ANTUMBRA_LIGHT_POINT, ANTUMBRA_LIGHT_DIRECTIONAL}) {
        antumbra::host::Scene scene = model_on_ground("simple/teapot.glb", type);
        for (auto& inst : scene.instances) inst.flags |= ANTUMBRA_INSTANCE_NO_CAST;
        SceneUnderTest sut(std::move(scene), kWidth, kHeight, {}, hybrid_plugin_path());
        const Camera camera = framing_camera(sut.scene(), kWidth, kHeight);
        Kept kept;
        const Frame f = sut.render(camera, kept_options(kept, kAlways));
        REQUIRE(f.status == ANTUMBRA_OK);
        INFO(antumbra::host::light_type_name(type));
        CHECK(kept.last().path == ANTUMBRA_HYBRID_PATH_NONE);
        CHECK(kept.last().reason == ANTUMBRA_HYBRID_REASON_NONE);
        CHECK(!has_pass(f.stats, "classify"));
        CHECK(!has_pass(f.stats, "volumes"));
        size_t shadowed = 0;
        for (float v : f.visibility) shadowed += v < 0.5f;
        CHECK(shadowed == 0);
    }
}
