// The per-light cache of the shadow-map techniques: lights A, A, B, A reuse A's map; a
// memory budget evicts least recently used maps and never changes a mask; moving one
// instance re-makes exactly the maps of the lights whose reach it enters, leaves or moves
// inside; a static spot light is not re-rendered when only the camera moves.
#include <catch2/catch.hpp>

#include "harness.hpp"

#include "host/image_io.hpp"

#include <glm/gtc/matrix_transform.hpp>

using namespace shadowtest;

namespace {

// A ground plane, a sphere under each of two spot lights (left, right) and one sphere far
// from both cones; a directional light over everything, and a point light on the right.
Scene two_spots_scene() {
    Scene s;
    const uint32_t plane = s.add_mesh(antumbra::host::make_plane(8.0, 8));
    s.add_instance(plane, glm::dmat4(1.0), glm::vec3(0.8f), "ground");
    const uint32_t sphere = s.add_mesh(antumbra::host::make_uv_sphere(0.25, 24, 48));
    s.add_instance(sphere, glm::translate(glm::dmat4(1.0), {-1.5, 0.6, 0.0}), glm::vec3(0.7f), "left");
    s.add_instance(sphere, glm::translate(glm::dmat4(1.0), {1.5, 0.6, 0.0}), glm::vec3(0.7f), "right");
    s.add_instance(sphere, glm::translate(glm::dmat4(1.0), {0.0, 0.6, -3.5}), glm::vec3(0.7f), "far");
    s.lights.push_back(spot_light({-1.5, 2.5, 0.0}, {-1.5, 0.0, 0.0}, 0.35, 4.0));  // A: left
    s.lights.push_back(spot_light({1.5, 2.5, 0.0}, {1.5, 0.0, 0.0}, 0.35, 4.0));    // B: right
    s.lights.push_back(directional_light({0.2, -1.0, 0.1}));
    return s;
}

constexpr size_t kLeft = 1, kRight = 2, kFar = 3;
constexpr size_t kSpotA = 0, kSpotB = 1, kSun = 2;

Camera overview(int size = 128) { return look_camera({0.0, 5.0, 4.0}, {0.0, 0.0, 0.0}, size); }

glm::dmat4 at(const glm::dvec3& p) { return glm::translate(glm::dmat4(1.0), p); }

size_t differing(const Frame& a, const Frame& b) {
    size_t n = 0;
    for (size_t i = 0; i < a.visibility.size(); ++i) n += a.visibility[i] != b.visibility[i];
    return n;
}


}  // namespace

TEST_CASE("lights A, A, B, A give cached 0, 1, 0, 1", "[light_cache]") {
    World world(two_spots_scene());
    Technique t("shadowmap");
    const Camera camera = overview();
    std::vector<uint32_t> cached;
    for (size_t light : {kSpotA, kSpotA, kSpotB, kSpotA, kSun, kSpotB, kSun})
        cached.push_back(render(world, t, world.light(light), camera).stats.cached);
    CHECK(cached == std::vector<uint32_t>{0, 1, 0, 1, 0, 1, 1});
    const antumbra_cache_info info = cache_info(t);
    CHECK(info.per_light == 1);
    CHECK(info.entries == 3);
    CHECK(info.hits == 4);
    CHECK(info.misses == 3);
    CHECK(info.evictions == 0);
}

TEST_CASE("a point light keeps its cube map beside other lights", "[light_cache]") {
    Scene s = two_spots_scene();
    s.lights.push_back(point_light({1.5, 2.0, 0.5}, 5.0));
    s.lights.push_back(point_light({-1.5, 2.0, 0.5}, 5.0));
    World world(std::move(s));
    Technique t("cubemap");
    const Camera camera = overview();
    std::vector<uint32_t> cached;
    for (size_t light : {size_t(3), size_t(3), size_t(4), size_t(3)})
        cached.push_back(render(world, t, world.light(light), camera).stats.cached);
    CHECK(cached == std::vector<uint32_t>{0, 1, 0, 1});
}

TEST_CASE("a budget below one map evicts and renders the unbudgeted masks", "[light_cache]") {
    World world(two_spots_scene());
    Technique free_cache("shadowmap"), tight("shadowmap");
    free_cache.set("resolution", 512);
    tight.set("resolution", 512);
    const Camera camera = overview();
    REQUIRE(antumbra_technique_set_cache_budget(tight.get(), 1000) == ANTUMBRA_OK);  // a 512^2 map is 1 MiB
    for (size_t light : {kSpotA, kSpotB, kSpotA, kSun, kSpotA}) {
        INFO("light " << light);
        const Frame expected = render(world, free_cache, world.light(light), camera);
        const Frame got = render(world, tight, world.light(light), camera);
        CHECK(got.stats.cached == 0);
        CHECK(differing(expected, got) == 0);
        // The map evicted after its call; the split resolve's depth buffer (2 bytes a pixel of
        // the viewport) stays, outside the cache's budget.
        CHECK(got.stats.gpu_memory_bytes == uint64_t(camera.width) * camera.height * 2);
    }
    const antumbra_cache_info info = cache_info(tight);
    CHECK(info.entries == 0);
    CHECK(info.bytes == 0);
    CHECK(info.evictions == 5);
    CHECK(cache_info(free_cache).entries == 3);
}

TEST_CASE("a budget of two maps keeps the two most recently used", "[light_cache]") {
    World world(two_spots_scene());
    Technique t("shadowmap");
    t.set("resolution", 256);
    const Camera camera = overview();
    (void)render(world, t, world.light(kSpotA), camera);
    const uint64_t one_map = cache_info(t).bytes;
    REQUIRE(one_map > 0);
    REQUIRE(antumbra_technique_set_cache_budget(t.get(), 2 * one_map) == ANTUMBRA_OK);
    std::vector<uint32_t> cached;
    // B, sun: A (least recently used) is evicted; then each new light evicts the oldest.
    for (size_t light : {kSpotB, kSun, kSpotB, kSun, kSpotA, kSun, kSpotB})
        cached.push_back(render(world, t, world.light(light), camera).stats.cached);
    CHECK(cached == std::vector<uint32_t>{0, 0, 1, 1, 0, 1, 0});
    const antumbra_cache_info info = cache_info(t);
    CHECK(info.entries == 2);
    CHECK(info.bytes == 2 * one_map);
    CHECK(info.evictions == 3);  // A (for sun), B (for A), A (for B)
    // Lowering the budget evicts at once.
    REQUIRE(antumbra_technique_set_cache_budget(t.get(), one_map) == ANTUMBRA_OK);
    CHECK(cache_info(t).entries == 1);
}

TEST_CASE("moving one instance re-makes exactly the lights whose reach it enters or leaves", "[light_cache]") {
    World world(two_spots_scene());
    Technique t("shadowmap");
    const Camera camera = overview();
    auto cached_after = [&](size_t light) { return render(world, t, world.light(light), camera).stats.cached; };
    auto check_fresh = [&](size_t light) {  // the cached or re-made mask is a fresh technique's
        Technique fresh("shadowmap");
        CHECK(differing(render(world, fresh, world.light(light), camera), render(world, t, world.light(light), camera)) == 0);
    };
    for (size_t l : {kSpotA, kSpotB}) (void)cached_after(l);

    SECTION("outside both cones: neither spot is re-made") {
        world.update_instance(kFar, at({0.3, 0.6, -3.5}), 0);
        CHECK(cached_after(kSpotA) == 1);
        CHECK(cached_after(kSpotB) == 1);
    }
    SECTION("inside A's cone: A only") {
        world.update_instance(kLeft, at({-1.4, 0.6, 0.1}), 0);
        CHECK(cached_after(kSpotA) == 0);
        CHECK(cached_after(kSpotB) == 1);
        check_fresh(kSpotA);
    }
    SECTION("from A's cone into B's: both") {
        world.update_instance(kLeft, at({1.2, 0.9, 0.3}), 0);
        CHECK(cached_after(kSpotA) == 0);
        CHECK(cached_after(kSpotB) == 0);
        check_fresh(kSpotA);
        check_fresh(kSpotB);
    }
    SECTION("from outside into B's cone: B only") {
        world.update_instance(kFar, at({1.6, 1.0, -0.2}), 0);
        CHECK(cached_after(kSpotA) == 1);
        CHECK(cached_after(kSpotB) == 0);
        check_fresh(kSpotB);
    }
    SECTION("leaving A's cone: A only") {
        world.update_instance(kLeft, at({0.0, 0.6, 3.0}), 0);
        CHECK(cached_after(kSpotA) == 0);
        CHECK(cached_after(kSpotB) == 1);
        check_fresh(kSpotA);
    }
    SECTION("beyond A's range counts as outside") {
        world.update_instance(kFar, at({-1.5, -5.0, 0.0}), 0);  // below the cone's apex range of 4
        CHECK(cached_after(kSpotA) == 1);
        CHECK(cached_after(kSpotB) == 1);
    }
}

TEST_CASE("a static spot light is not re-rendered when only the camera moves", "[light_cache]") {
    World world(two_spots_scene());
    Technique t("shadowmap");
    (void)render(world, t, world.light(kSpotA), overview());
    for (const glm::dvec3& eye : {glm::dvec3(3.0, 4.0, 3.0), glm::dvec3(-4.0, 2.0, 1.0), glm::dvec3(0.5, 6.0, -4.0)}) {
        const Camera moved = look_camera(eye, {0.0, 0.0, 0.0}, 128);
        const Frame f = render(world, t, world.light(kSpotA), moved);
        CHECK(f.stats.cached == 1);
        Technique fresh("shadowmap");
        CHECK(differing(f, render(world, fresh, world.light(kSpotA), moved)) == 0);
    }
}

TEST_CASE("invalidation re-makes one light or all", "[light_cache]") {
    World world(two_spots_scene());
    Technique t("shadowmap");
    const Camera camera = overview();
    for (size_t l : {kSpotA, kSpotB}) (void)render(world, t, world.light(l), camera);
    REQUIRE(antumbra_technique_invalidate(t.get(), world.handle(), world.light(kSpotB)) == ANTUMBRA_OK);
    CHECK(render(world, t, world.light(kSpotA), camera).stats.cached == 1);
    CHECK(render(world, t, world.light(kSpotB), camera).stats.cached == 0);
    REQUIRE(antumbra_technique_invalidate(t.get(), world.handle(), antumbra_light{0}) == ANTUMBRA_OK);
    CHECK(render(world, t, world.light(kSpotA), camera).stats.cached == 0);
    CHECK(render(world, t, world.light(kSpotB), camera).stats.cached == 0);
    CHECK(render(world, t, world.light(kSpotB), camera).stats.cached == 1);
}

TEST_CASE("a directional map is kept across a small camera move and re-fitted after a large one", "[light_cache]") {
    World world(two_spots_scene());
    Technique warm("shadowmap");
    warm.set("resolution", 1024);
    const glm::dvec3 sun = glm::normalize(glm::dvec3(0.2, -1.0, 0.1));
    const Camera start = overview();
    REQUIRE(render(world, warm, world.light(kSun), start).stats.cached == 0);

    // A step of 1 cm (under a texel of the fitted map at this size): the fitted box still
    // holds everything the moved camera sees, with the filter's margin, at the same texel
    // size, so the matrix and the map are kept.
    const Camera nudged = look_camera({0.01, 5.0, 4.0}, {0.01, 0.0, 0.0}, 128);
    const antumbra::shadow::LightSpace before = directional_fit(world, sun, start, settings_of(warm));
    const antumbra::shadow::LightSpace fresh = directional_fit(world, sun, nudged, settings_of(warm));
    REQUIRE(fresh.texel_x == before.texel_x);  // the step size is the same: no resolution is lost
    const Frame kept = render(world, warm, world.light(kSun), nudged);
    CHECK(kept.stats.cached == 1);
    {
        // A fresh fit snaps to another texel grid, so a few edge pixels differ; shadows do not move.
        Technique cold("shadowmap");
        cold.set("resolution", 1024);
        const Frame refit = render(world, cold, world.light(kSun), nudged);
        CHECK(differing(kept, refit) <= kept.visibility.size() / 200);
    }

    // The camera turns to another part of the scene: the box no longer holds what it sees.
    const Camera turned = look_camera({4.0, 3.0, -2.0}, {1.0, 0.0, -1.0}, 128);
    const Frame moved = render(world, warm, world.light(kSun), turned);
    CHECK(moved.stats.cached == 0);
    Technique cold("shadowmap");
    cold.set("resolution", 1024);
    CHECK(differing(moved, render(world, cold, world.light(kSun), turned)) == 0);  // exactly a fresh fit
    // And back: a re-fit, kept on the next small step again.
    CHECK(render(world, warm, world.light(kSun), start).stats.cached == 0);
    CHECK(render(world, warm, world.light(kSun), nudged).stats.cached == 1);
}

TEST_CASE("a batch culls its lights as single renders do", "[light_cache][batch]") {
    World world(two_spots_scene());
    const int size = 96;
    // Looking away from both spots: their cones reach no receiver the camera sees.
    const Camera away = look_camera({0.0, 2.0, 3.0}, {0.0, 1.5, 10.0}, size);
    const GladGLContext& gl = Gl::get().gl();
    for (antumbra_culling mode : {ANTUMBRA_CULLING_WRITE_ONE, ANTUMBRA_CULLING_WRITE_NOTHING}) {
        INFO("culling " << mode);
        Technique single("shadowmap"), batched("shadowmap");
        REQUIRE(antumbra_technique_set_culling(single.get(), mode) == ANTUMBRA_OK);
        REQUIRE(antumbra_technique_set_culling(batched.get(), mode) == ANTUMBRA_OK);
        antumbra::host::GBuffer gbuffer(gl, size, size);
        world.renderer().draw_gbuffer(gbuffer, away);
        antumbra_frame_desc frame = gbuffer.frame(away);
        frame.output_texture = 0;
        const float sentinel = -7.0f;
        GLuint outputs[2];
        gl.CreateTextures(GL_TEXTURE_2D, 2, outputs);
        for (GLuint o : outputs) {
            gl.TextureStorage2D(o, 1, GL_R32F, size, size);
            gl.ClearTexImage(o, 0, GL_RED, GL_FLOAT, &sentinel);
        }
        const antumbra_light lights[2] = {world.light(kSpotA), world.light(kSpotB)};
        antumbra_light_outputs out{};
        out.struct_size = sizeof out;
        out.kind = ANTUMBRA_LIGHT_OUTPUTS_TEXTURES;
        out.textures = outputs;
        antumbra_light_stats per_light[2];
        for (auto& s : per_light) s.struct_size = sizeof s;
        REQUIRE(antumbra_technique_render_lights(batched.get(), world.handle(), lights, 2, &frame, &out, nullptr,
                                                 per_light) == ANTUMBRA_OK);
        for (int i = 0; i < 2; ++i) {
            const std::vector<float> got = antumbra::host::read_red_float(gl, outputs[i], size, size);
            CHECK(per_light[i].result == ANTUMBRA_LIGHT_RESULT_SKIPPED);
            CHECK(per_light[i].pass_count == 0);
            const Frame alone = render(world, single, lights[i], away);
            REQUIRE(alone.stats.skipped == ANTUMBRA_SKIP_OUT_OF_VIEW);
            size_t wrong = 0;
            for (size_t p = 0; p < got.size(); ++p)
                // WRITE_NOTHING: both leave what the output held (the harness's own sentinel is -7 too).
                wrong += got[p] != alone.visibility[p];
            CHECK(wrong == 0);
        }
        gl.DeleteTextures(2, outputs);
    }
}
