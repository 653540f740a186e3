// A batch of point lights through cubemap (antumbra.light_batch/1): their cube maps are
// cubes of one cube-map array (lib/shadow/cube_batch_maps), so every light of a group of 8
// is resolved by one per-pixel light list drawn over tiles (the spots' path), and each
// mask is still its single render's bit for bit: fresh, cached, partly re-made, with a
// light joining the batch (the cached cubes copied into a new array), with tile_culling 0,
// and under a budget smaller than the batch. The host's GL state is unchanged.
#include <catch2/catch.hpp>

#include "harness.hpp"

#include "host/gbuffer.hpp"
#include "host/image_io.hpp"

#include "gl/state.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>

using namespace shadowtest;

namespace {

// A ground with a ring of posts and spheres, and point lights with ranges in a ring above
// it, their ranges overlapping their neighbours', none near enough a receiving plane for a
// horizon band (those are resolved alone: test_near_light).
Scene posts_scene(int lights) {
    Scene s;
    s.add_instance(s.add_mesh(antumbra::host::make_plane(9.0, 8)), glm::dmat4(1.0), glm::vec3(0.8f), "ground");
    const uint32_t post = s.add_mesh(antumbra::host::make_box({0.2, 0.7, 0.2}));
    const uint32_t ball = s.add_mesh(antumbra::host::make_uv_sphere(0.3, 16, 32));
    for (int i = 0; i < 8; ++i) {
        const double a = 6.2831853 * (i + 0.5) / 8.0;
        const glm::dvec3 at(2.2 * std::cos(a), 0.7, 2.2 * std::sin(a));
        s.add_instance(i % 2 ? ball : post, glm::translate(glm::dmat4(1.0), at), glm::vec3(0.7f), "caster");
    }
    for (int i = 0; i < lights; ++i) {
        const double a = 6.2831853 * i / 7.0;
        s.lights.push_back(point_light({2.6 * std::cos(a), 2.3 + 0.15 * i, 2.6 * std::sin(a)}, 3.8 + 0.2 * (i % 3)));
    }
    return s;
}

uint32_t pass_draws(const antumbra_stats& stats, const char* name) {
    uint32_t draws = 0;
    for (uint32_t p = 0; p < stats.pass_count && p < ANTUMBRA_MAX_PASSES; ++p)
        if (std::strcmp(stats.passes[p].name, name) == 0) draws += stats.passes[p].draw_calls;
    return draws;
}
bool has_pass(const antumbra_stats& stats, const char* name) {
    for (uint32_t p = 0; p < stats.pass_count && p < ANTUMBRA_MAX_PASSES; ++p)
        if (std::strcmp(stats.passes[p].name, name) == 0) return true;
    return false;
}

// One batch call into 2D outputs of the camera's size, with the host's own bindings where
// the batch binds its own (HostBindings), the GL state compared before and after. Returns the batch's statistics and, per light, its mask.
struct BatchResult {
    antumbra_stats stats{};
    std::vector<antumbra_light_stats> per_light;
    std::vector<std::vector<float>> masks;
};
BatchResult render_batch(World& world, Technique& t, const std::vector<antumbra_light>& lights,
                         const Camera& camera) {
    const GladGLContext& gl = Gl::get().gl();
    BatchTargets targets(world, camera, lights.size());
    const HostBindings host;

    BatchResult r;
    r.stats.struct_size = sizeof r.stats;
    r.per_light.resize(lights.size());
    for (auto& s : r.per_light) s.struct_size = sizeof s;
    const auto before = antumbra::gl::StateSnapshot::capture(gl, antumbra::gl::StateScope::everything(gl));
    const antumbra_status st = antumbra_technique_render_lights(t.get(), world.handle(), lights.data(),
                                                                uint32_t(lights.size()), &targets.frame,
                                                                &targets.out, &r.stats, r.per_light.data());
    const auto after = antumbra::gl::StateSnapshot::capture(gl, antumbra::gl::StateScope::everything(gl));
    INFO(antumbra_get_error_message(Gl::get().context()));
    REQUIRE(st == ANTUMBRA_OK);
    for (const std::string& d : before.differences(after)) FAIL_CHECK("GL state changed: " << d);
    for (size_t l = 0; l < lights.size(); ++l) r.masks.push_back(targets.read(l));

    return r;
}

// Per light, the pixels whose bits differ from its single render; and how many pixels
// the singles light (so the comparison is not of empty masks).
std::vector<size_t> differing(const BatchResult& r, const std::vector<Frame>& singles, size_t& lit) {
    std::vector<size_t> differ(singles.size(), 0);
    for (size_t l = 0; l < singles.size(); ++l) {
        REQUIRE(r.masks[l].size() == singles[l].visibility.size());
        for (size_t i = 0; i < r.masks[l].size(); ++i) {
            differ[l] += std::memcmp(&r.masks[l][i], &singles[l].visibility[i], sizeof(float)) != 0;
            lit += singles[l].visibility[i] > 0.5f;
        }
    }
    return differ;
}

}  // namespace

TEST_CASE("a batch of point lights is resolved from one cube-map array in one light list, each mask its single render's",
          "[cube_batch][batch]") {
    World world(posts_scene(7));
    std::vector<antumbra_light> all;
    for (size_t i = 0; i < world.scene().lights.size(); ++i) all.push_back(world.light(i));
    const std::vector<antumbra_light> six(all.begin(), all.begin() + 6);
    const Camera camera = look_camera({0.0, 6.0, 6.5}, {0.0, 0.0, 0.0}, 128, 1.0);
    Technique batched("cubemap"), untiled("cubemap"), single("cubemap");
    // The geometry-shader fill (fill_method 1): a batch's queued cubes are filled by the
    // same method as their single renders, whichever it is (six passes elsewhere).
    for (Technique* t : {&batched, &untiled, &single}) t->set("resolution", 128).set("filter", 2).set("fill_method", 1);
    untiled.set("tile_culling", 0);
    std::vector<Frame> singles;
    for (const antumbra_light& l : all) {
        singles.push_back(render(world, single, l, camera));
        for (uint32_t p = 0; p < singles.back().stats.pass_count && p < ANTUMBRA_MAX_PASSES; ++p)
            REQUIRE(std::string(singles.back().stats.passes[p].name).rfind("horizon_band_", 0) != 0);
    }
    const uint64_t cube_bytes = 6ull * 128 * 128 * 4;  // depth32f

    // The per-pixel light list over tiles: the outsides' fill, the depth reduction, the
    // tiles' light test, the tiles' draw (the rectangle per light would be 1 + 6 draws).
    const auto check_masks = [&](const BatchResult& r, size_t count) {
        size_t lit = 0;
        const std::vector<Frame> want(singles.begin(), singles.begin() + std::ptrdiff_t(count));
        const std::vector<size_t> differ = differing(r, want, lit);
        for (size_t l = 0; l < count; ++l) {
            INFO("light " << l);
            CHECK(differ[l] == 0);
        }
        CHECK(lit > 1000);
    };

    SECTION("fresh, cached, partly re-made, a light joining, without tiles") {
        // Fresh: every map drawn, straight into its cube of a new array (no copy).
        BatchResult r = render_batch(world, batched, six, camera);
        for (const auto& s : r.per_light) CHECK(s.result == ANTUMBRA_LIGHT_RESULT_RAN);
        CHECK(has_pass(r.stats, "cube_map_array"));
        CHECK(pass_draws(r.stats, "cube_map_array") == 0);
        CHECK(pass_draws(r.stats, "resolve") == 4);
        CHECK(cache_info(batched).bytes == 6 * cube_bytes);
        check_masks(r, 6);

        // Cached: nothing drawn, allocated or copied.
        r = render_batch(world, batched, six, camera);
        for (const auto& s : r.per_light) CHECK(s.result == ANTUMBRA_LIGHT_RESULT_CACHED);
        CHECK_FALSE(has_pass(r.stats, "cube_map_array"));
        CHECK(pass_draws(r.stats, "resolve") == 4);
        CHECK(cache_info(batched).bytes == 6 * cube_bytes);
        check_masks(r, 6);

        // Two lights re-made in their cubes; the others keep theirs (no clear of the array).
        REQUIRE(antumbra_technique_invalidate(batched.get(), world.handle(), six[1]) == ANTUMBRA_OK);
        REQUIRE(antumbra_technique_invalidate(batched.get(), world.handle(), six[4]) == ANTUMBRA_OK);
        r = render_batch(world, batched, six, camera);
        for (size_t l = 0; l < six.size(); ++l)
            CHECK(r.per_light[l].result == (l == 1 || l == 4 ? ANTUMBRA_LIGHT_RESULT_RAN : ANTUMBRA_LIGHT_RESULT_CACHED));
        CHECK_FALSE(has_pass(r.stats, "cube_map_array"));
        CHECK(cache_info(batched).bytes == 6 * cube_bytes);
        check_masks(r, 6);

        // A seventh light: a new array of 7, the six cached cubes copied (not re-drawn).
        r = render_batch(world, batched, all, camera);
        for (size_t l = 0; l < all.size(); ++l)
            CHECK(r.per_light[l].result == (l == 6 ? ANTUMBRA_LIGHT_RESULT_RAN : ANTUMBRA_LIGHT_RESULT_CACHED));
        CHECK(pass_draws(r.stats, "cube_map_array") == 6);
        CHECK(cache_info(batched).bytes == 7 * cube_bytes);  // the array of 6 is released
        check_masks(r, 7);

        // A subset of the array's lights: read where they are.
        r = render_batch(world, batched, six, camera);
        CHECK_FALSE(has_pass(r.stats, "cube_map_array"));
        CHECK(pass_draws(r.stats, "resolve") == 4);
        check_masks(r, 6);

        // The same list over the union of the rectangles (2 draws), fresh then cached.
        for (int round = 0; round < 2; ++round) {
            r = render_batch(world, untiled, all, camera);
            CHECK(pass_draws(r.stats, "resolve") == 2);
            check_masks(r, 7);
        }
    }

    SECTION("a budget smaller than the batch") {
        // Below one cube: every map made, used and evicted after the call, frame after frame.
        batched.set("resolution", 128);
        REQUIRE(antumbra_technique_set_cache_budget(batched.get(), 1) == ANTUMBRA_OK);
        for (int round = 0; round < 2; ++round) {
            const BatchResult r = render_batch(world, batched, six, camera);
            for (const auto& s : r.per_light) CHECK(s.result == ANTUMBRA_LIGHT_RESULT_RAN);
            CHECK(cache_info(batched).entries == 0);
            CHECK(cache_info(batched).bytes == 0);
            check_masks(r, 6);
        }
        // Room for three cubes: the batch's array of six is over it, so the LRU loop evicts
        // until it is gone (evicting one light of an array frees nothing alone).
        REQUIRE(antumbra_technique_set_cache_budget(batched.get(), 3 * cube_bytes) == ANTUMBRA_OK);
        const BatchResult r = render_batch(world, batched, six, camera);
        CHECK(cache_info(batched).bytes <= 3 * cube_bytes);
        check_masks(r, 6);
        // Single renders beside: each keeps its own cube, three of them fit.
        for (size_t l = 0; l < 3; ++l) render(world, batched, six[l], camera);
        CHECK(cache_info(batched).entries == 3);
        const BatchResult again = render_batch(world, batched, six, camera);
        check_masks(again, 6);
        CHECK(cache_info(batched).bytes <= 3 * cube_bytes);
    }
}
