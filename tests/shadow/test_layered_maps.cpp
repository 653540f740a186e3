// The maps a batch of lights must re-make are drawn by one layered caster pass (shadowmap,
// lib/shadow/layered_maps): every mask is the single render's bit for bit, under every bias
// mode and depth format, whether the batch draws all its maps, a few of them (the others'
// layers kept), or new lights beside lights already in an array; the pass draws each caster
// once (instanced over the layers that see it), not once per map.
#include <catch2/catch.hpp>

#include "harness.hpp"

#include "host/gbuffer.hpp"
#include "host/image_io.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>

using namespace shadowtest;

namespace {

// A ground, a ring of closed spheres and open boxes, five spot lights aimed into the ring
// (their cones overlap, so a caster falls into several layers) and two directional lights
// (orthographic maps: their own layered pass, with depth clamp).
Scene ring_scene() {
    Scene s;
    s.add_instance(s.add_mesh(antumbra::host::make_plane(6.0, 6)), glm::dmat4(1.0), glm::vec3(0.8f), "ground");
    const uint32_t sphere = s.add_mesh(antumbra::host::make_uv_sphere(0.3, 16, 32));
    const uint32_t box = s.add_mesh(antumbra::host::make_box({0.25, 0.4, 0.25}));
    for (int i = 0; i < 6; ++i) {
        const double a = 6.2831853 * i / 6.0;
        const glm::dvec3 c(1.8 * std::cos(a), 0.5, 1.8 * std::sin(a));
        s.add_instance(i % 2 ? box : sphere, glm::translate(glm::dmat4(1.0), c), glm::vec3(0.7f), "caster");
    }
    for (int i = 0; i < 5; ++i) {
        const double a = 6.2831853 * i / 5.0 + 0.3;
        const glm::dvec3 p(2.6 * std::cos(a), 2.8, 2.6 * std::sin(a));
        s.lights.push_back(spot_light(p, {0.8 * std::cos(a), 0.0, 0.8 * std::sin(a)}, 0.6, 7.0));
    }
    s.lights.push_back(directional_light({0.3, -1.0, 0.2}));
    s.lights.push_back(directional_light({-0.4, -1.0, -0.1}));
    return s;
}

struct BatchResult {
    std::vector<std::vector<float>> masks;
    std::vector<antumbra_light_stats> per_light;
    antumbra_stats stats{};
    uint32_t pass_named(const char* name) const {
        uint32_t n = 0;
        for (uint32_t p = 0; p < stats.pass_count && p < ANTUMBRA_MAX_PASSES; ++p)
            n += std::strcmp(stats.passes[p].name, name) == 0;
        return n;
    }
    uint32_t resolve_draws() const {
        for (uint32_t p = 0; p < stats.pass_count && p < ANTUMBRA_MAX_PASSES; ++p)
            if (std::strcmp(stats.passes[p].name, "resolve") == 0) return stats.passes[p].draw_calls;
        return 0;
    }
    uint32_t layered_draws() const {
        for (uint32_t p = 0; p < stats.pass_count && p < ANTUMBRA_MAX_PASSES; ++p)
            if (std::strcmp(stats.passes[p].name, "shadow_maps_layered") == 0) return stats.passes[p].draw_calls;
        return 0;
    }
};

BatchResult render_batch(World& world, Technique& t, const std::vector<antumbra_light>& lights, const Camera& camera) {
    BatchTargets targets(world, camera, lights.size(), -7.0f);
    BatchResult r;
    r.per_light.resize(lights.size());
    for (auto& s : r.per_light) s.struct_size = sizeof s;
    r.stats.struct_size = sizeof r.stats;
    const antumbra_status st = antumbra_technique_render_lights(t.get(), world.handle(), lights.data(),
                                                                uint32_t(lights.size()), &targets.frame,
                                                                &targets.out, &r.stats, r.per_light.data());
    INFO(antumbra_get_error_message(Gl::get().context()));
    REQUIRE(st == ANTUMBRA_OK);
    for (size_t l = 0; l < lights.size(); ++l) r.masks.push_back(targets.read(l));
    return r;
}

size_t differing(const std::vector<float>& a, const std::vector<float>& b) {
    size_t n = 0;
    for (size_t i = 0; i < a.size(); ++i) n += std::memcmp(&a[i], &b[i], sizeof(float)) != 0;
    return n;
}

// Single renders of every light by a technique of the given settings.
std::vector<std::vector<float>> singles(World& world, const std::vector<antumbra_light>& lights, const Camera& camera,
                                        const std::function<void(Technique&)>& configure, size_t& shadowed) {
    Technique single("shadowmap");
    configure(single);
    std::vector<std::vector<float>> masks;
    for (antumbra_light l : lights) {
        masks.push_back(render(world, single, l, camera).visibility);
        for (float v : masks.back()) shadowed += v >= 0.0f && v < 0.5f;
    }
    return masks;
}

void check_masks(const BatchResult& got, const std::vector<std::vector<float>>& expected) {
    for (size_t i = 0; i < expected.size(); ++i) {
        INFO("light " << i);
        CHECK(differing(got.masks[i], expected[i]) == 0);
    }
}

const Camera& overview() {
    static const Camera c = look_camera({0.0, 6.0, 5.0}, {0.0, 0.0, 0.0}, 128);
    return c;
}

}  // namespace

TEST_CASE("a batch draws its re-made maps in one layered pass, each mask as its single render",
          "[layered_maps][batch]") {
    World world(ring_scene());
    std::vector<antumbra_light> lights;
    for (size_t i = 0; i < world.scene().lights.size(); ++i) lights.push_back(world.light(i));
    size_t shadowed = 0;
    for (int bias = 0; bias < 4; ++bias)
        for (int format : {0, 2}) {
            INFO("bias_mode " << bias << ", depth_format " << format);
            auto configure = [&](Technique& t) {
                t.set("bias_mode", bias).set("depth_format", format).set("resolution", 256).set("filter", 2);
                REQUIRE(antumbra_technique_set_culling(t.get(), ANTUMBRA_CULLING_OFF) == ANTUMBRA_OK);
            };
            Technique batched("shadowmap");
            configure(batched);
            const std::vector<std::vector<float>> expected = singles(world, lights, overview(), configure, shadowed);
            // Fresh: every map is made, spots in one pass and the two suns in another.
            const BatchResult fresh = render_batch(world, batched, lights, overview());
            for (const auto& l : fresh.per_light) CHECK(l.result == ANTUMBRA_LIGHT_RESULT_RAN);
            CHECK(fresh.pass_named("shadow_maps_layered") == 1);
            // Each caster is drawn once per projection, whatever the number of maps: 7 casting
            // instances, at most 14 draws, where 7 maps drawn one by one would take up to 49.
            CHECK(fresh.layered_draws() <= 14);
            CHECK(fresh.layered_draws() >= 7);
            // The spots' maps are now layers of one array, so their resolve is the per-pixel
            // light list over the tiles they reach: one fill of their outsides, the depth
            // reduction and the tiles' light test (two dispatches), one draw of the tiles;
            // the suns' full-screen draw is one more.
            CHECK(fresh.resolve_draws() == 5);
            check_masks(fresh, expected);

            // Every light moved: the same array is drawn again, no new storage.
            antumbra_cache_info before{};
            before.struct_size = sizeof before;
            REQUIRE(antumbra_technique_get_cache_info(batched.get(), &before) == ANTUMBRA_OK);
            REQUIRE(antumbra_technique_invalidate(batched.get(), world.handle(), antumbra_light{}) == ANTUMBRA_OK);
            const BatchResult moved = render_batch(world, batched, lights, overview());
            for (const auto& l : moved.per_light) CHECK(l.result == ANTUMBRA_LIGHT_RESULT_RAN);
            antumbra_cache_info after{};
            after.struct_size = sizeof after;
            REQUIRE(antumbra_technique_get_cache_info(batched.get(), &after) == ANTUMBRA_OK);
            CHECK(after.bytes == before.bytes);
            check_masks(moved, expected);

            // Two spots re-made, the others cached: only those two layers are cleared and drawn.
            REQUIRE(antumbra_technique_invalidate(batched.get(), world.handle(), lights[1]) == ANTUMBRA_OK);
            REQUIRE(antumbra_technique_invalidate(batched.get(), world.handle(), lights[3]) == ANTUMBRA_OK);
            const BatchResult some = render_batch(world, batched, lights, overview());
            for (size_t i = 0; i < lights.size(); ++i)
                CHECK(some.per_light[i].result ==
                      (i == 1 || i == 3 ? ANTUMBRA_LIGHT_RESULT_RAN : ANTUMBRA_LIGHT_RESULT_CACHED));
            check_masks(some, expected);
        }
    // The masks have shadows to get wrong.
    CHECK(shadowed > 5000);
}

TEST_CASE("lights new to a batch get an array of their own beside lights already in one", "[layered_maps][batch]") {
    World world(ring_scene());
    std::vector<antumbra_light> all;
    for (size_t i = 0; i < 5; ++i) all.push_back(world.light(i));
    auto configure = [](Technique& t) {
        t.set("resolution", 256);
        REQUIRE(antumbra_technique_set_culling(t.get(), ANTUMBRA_CULLING_OFF) == ANTUMBRA_OK);
    };
    Technique batched("shadowmap");
    configure(batched);
    const std::vector<antumbra_light> first(all.begin(), all.begin() + 3);
    render_batch(world, batched, first, overview());
    // Lights 3 and 4 are new; light 0 re-made with them moves into their array; 1 and 2 stay.
    REQUIRE(antumbra_technique_invalidate(batched.get(), world.handle(), all[0]) == ANTUMBRA_OK);
    const BatchResult mixed = render_batch(world, batched, all, overview());
    CHECK(mixed.pass_named("shadow_maps_layered") == 1);
    size_t shadowed = 0;
    const std::vector<std::vector<float>> expected = singles(world, all, overview(), configure, shadowed);
    check_masks(mixed, expected);
    // Single renders of lights whose maps are layers read and write those layers.
    REQUIRE(antumbra_technique_invalidate(batched.get(), world.handle(), all[2]) == ANTUMBRA_OK);
    for (size_t i : {size_t(2), size_t(0)}) {
        INFO("single render of light " << i << " through the batch's technique");
        CHECK(differing(render(world, batched, all[i], overview()).visibility, expected[i]) == 0);
    }
    // And a batch after them still agrees (light 2's layer was redrawn by a single render).
    check_masks(render_batch(world, batched, all, overview()), expected);
    // A budget below one array evicts after the call and still writes the same masks.
    REQUIRE(antumbra_technique_set_cache_budget(batched.get(), 1) == ANTUMBRA_OK);
    REQUIRE(antumbra_technique_invalidate(batched.get(), world.handle(), antumbra_light{}) == ANTUMBRA_OK);
    check_masks(render_batch(world, batched, all, overview()), expected);
    antumbra_cache_info info{};
    info.struct_size = sizeof info;
    REQUIRE(antumbra_technique_get_cache_info(batched.get(), &info) == ANTUMBRA_OK);
    CHECK(info.bytes == 0);
    CHECK(shadowed > 1000);
}
