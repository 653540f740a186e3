// Hard cases and bookkeeping of the shadowmap plugin: large world offsets, every depth
// convention of the host camera, missing normals, caching (and what invalidates it),
// NO_CAST instances, NO_SHADOWS lights, the memory it reports.
#include <catch2/catch.hpp>

#include "harness.hpp"

#include "host/default_scene.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

using namespace shadowtest;

namespace {

Camera translated(Camera c, const glm::dvec3& offset) {
    c.view = c.view * glm::translate(glm::dmat4(1.0), -offset);
    return c;
}

// Pixels where both frames see the same instance and classify differently (>= 0.5 lit).
struct Agreement {
    size_t compared = 0, differ = 0;
    double fraction() const { return compared ? double(differ) / double(compared) : 1.0; }
};
Agreement compare_classes(const Frame& a, const Frame& b) {
    Agreement r;
    for (size_t i = 0; i < a.visibility.size(); ++i) {
        if (a.instance[i] < 0 || a.instance[i] != b.instance[i]) continue;
        ++r.compared;
        r.differ += (a.visibility[i] >= 0.5f) != (b.visibility[i] >= 0.5f);
    }
    return r;
}

size_t shadowed_pixels(const Frame& f) {
    size_t n = 0;
    for (size_t i = 0; i < f.visibility.size(); ++i) n += f.instance[i] >= 0 && f.visibility[i] < 0.5f;
    return n;
}

}  // namespace

TEST_CASE("the default scene moved 1e4 and 1e5 units away gives the same shadows", "[shadowmap][precision]") {
    const Scene base = antumbra::host::default_scene();
    const Camera cam = antumbra::host::standard_views(base.bounds(), 160, 160).front();
    for (antumbra_light_type type : {ANTUMBRA_LIGHT_DIRECTIONAL, ANTUMBRA_LIGHT_SPOT}) {
        Scene near_origin = base;
        if (type == ANTUMBRA_LIGHT_SPOT) near_origin.lights = {antumbra::host::spot_light_for(base.bounds())};
        World world0(near_origin);
        Technique t0("shadowmap");
        const Frame f0 = render(world0, t0, world0.light(), cam);
        REQUIRE(shadowed_pixels(f0) > 200);
        for (double offset : {1e4, 1e5}) {
            INFO((type == ANTUMBRA_LIGHT_SPOT ? "spot" : "directional") << ", offset " << offset);
            Scene moved = near_origin;
            const glm::dvec3 d(offset, 0.37 * offset, -offset);
            moved.translate(d);
            World world(moved);
            Technique t("shadowmap");
            const Frame f = render(world, t, world.light(), translated(cam, d));
            save_mask("offset_" + std::to_string(int(offset)) + (type == ANTUMBRA_LIGHT_SPOT ? "_spot" : ""), f);
            const Agreement a = compare_classes(f0, f);
            INFO("compared " << a.compared << ", differ " << a.differ);
            REQUIRE(a.compared > 5000);
            // The host's own G-buffer at 1e5 rounds positions by ~0.01 units; what differs is
            // the odd pixel on a shadow edge.
            CHECK(a.fraction() < 0.005);
        }
    }
}

TEST_CASE("reversed-Z, infinite far and [0,1] depth cameras give the same shadows", "[shadowmap][precision]") {
    const Scene scene = antumbra::host::default_scene();
    World world(scene);
    const Camera base = antumbra::host::standard_views(scene.bounds(), 160, 160).front();
    Technique t("shadowmap");
    const Frame f0 = render(world, t, world.light(), base);
    REQUIRE(shadowed_pixels(f0) > 200);
    struct Variant {
        const char* name;
        uint32_t range;
        double far_plane;
    };
    for (const Variant v : {Variant{"standard, infinite far", ANTUMBRA_DEPTH_NEGATIVE_ONE_TO_ONE, 0.0},
                            Variant{"reversed-Z", ANTUMBRA_DEPTH_ZERO_TO_ONE, 30.0},
                            Variant{"reversed-Z, infinite far", ANTUMBRA_DEPTH_ZERO_TO_ONE, 0.0}}) {
        INFO(v.name);
        Camera c = base;
        c.depth_range = v.range;
        c.projection = antumbra::host::perspective(0.8, 1.0, 0.5, v.far_plane, v.range);
        const Frame f = render(world, t, world.light(), c);
        const Agreement a = compare_classes(f0, f);
        INFO("compared " << a.compared << ", differ " << a.differ);
        REQUIRE(a.compared > 5000);
        CHECK(a.fraction() < 0.003);
    }
}

TEST_CASE("normals reconstructed from depth serve as well as the host's", "[shadowmap][bias]") {
    const Scene scene = antumbra::host::default_scene();
    World world(scene);
    const Camera cam = antumbra::host::standard_views(scene.bounds(), 160, 160).front();
    for (int mode : {1, 2}) {  // slope_scaled (default), normal_offset
        INFO("bias mode " << mode);
        Technique t("shadowmap");
        t.set("bias_mode", mode);
        RenderOptions no_normals;
        no_normals.with_normals = false;
        const Frame with = render(world, t, world.light(), cam);
        const Frame without = render(world, t, world.light(), cam, no_normals);
        const Agreement a = compare_classes(with, without);
        INFO("compared " << a.compared << ", differ " << a.differ);
        CHECK(a.fraction() < 0.003);
    }
}

TEST_CASE("a prepared map is reused until the light, the casters, the settings or the fitted frustum change",
          "[shadowmap][cache]") {
    Scene scene = antumbra::host::default_scene();
    scene.lights.push_back(antumbra::host::spot_light_for(scene.bounds()));
    World world(scene);
    const Camera cam = antumbra::host::standard_views(scene.bounds(), 96, 96).front();
    Technique t("shadowmap");
    auto cached = [&](antumbra_light light, const Camera& c) {
        RenderOptions o;
        o.prepare_first = true;
        const Frame f = render(world, t, light, c, o);
        // The render after a prepare reuses what the prepare made.
        CHECK(f.stats.cached == 1);
        return f.prepare_stats.cached;
    };
    const antumbra_light sun = world.light(0), spot = world.light(1);
    cached(sun, cam);
    CHECK(cached(sun, cam) == 1);
    // A tiny camera move keeps the snapped frustum; a large one refits it.
    CHECK(cached(sun, translated(cam, {1e-5, 0, 0})) == 1);
    CHECK(cached(sun, translated(cam, {0.8, 0.0, 0.4})) == 0);
    // A spot map does not depend on the camera at all.
    cached(spot, cam);
    CHECK(cached(spot, translated(cam, {0.8, 0.0, 0.4})) == 1);
    // Light, casters and settings invalidate it.
    world.update_light(1, world.scene().lights[1]);
    CHECK(cached(spot, cam) == 0);
    CHECK(cached(spot, cam) == 1);
    world.update_instance(2, glm::translate(world.scene().instances[2].model, glm::dvec3(0, 0.05, 0)), 0);
    CHECK(cached(spot, cam) == 0);
    t.set("resolution", 1024);
    CHECK(cached(spot, cam) == 0);
    t.set("slope_bias", 2.0);
    CHECK(cached(spot, cam) == 0);
    // The filter's footprint widens the map's margin, hence its matrix.
    t.set("filter", 4);
    CHECK(cached(spot, cam) == 0);
    // Receiver-side amounts do not touch the map.
    t.set("bias_mode", 0);
    CHECK(cached(spot, cam) == 0);
    t.set("constant_bias", 2.5);
    CHECK(cached(spot, cam) == 1);
}

TEST_CASE("NO_CAST instances cast nothing; a directional NO_SHADOWS light leaves everything lit",
          "[shadowmap][flags]") {
    Scene scene = antumbra::host::default_scene();
    const Camera cam = antumbra::host::standard_views(scene.bounds(), 128, 128).front();
    Technique t("shadowmap");
    {
        World world(scene);
        REQUIRE(shadowed_pixels(render(world, t, world.light(), cam)) > 100);
    }
    {
        // Nothing but the ground casts: only pixels the ground itself could shadow remain,
        // and the ground is a plane facing the light.
        Scene no_cast = scene;
        for (size_t i = 1; i < no_cast.instances.size(); ++i) no_cast.instances[i].flags = ANTUMBRA_INSTANCE_NO_CAST;
        World world(no_cast);
        const Frame f = render(world, t, world.light(), cam);
        size_t ground_shadowed = 0;
        for (size_t i = 0; i < f.visibility.size(); ++i) ground_shadowed += f.instance[i] == 0 && f.visibility[i] < 0.5f;
        CHECK(ground_shadowed == 0);
    }
    {
        Scene unshadowed = scene;
        unshadowed.lights[0].flags = ANTUMBRA_LIGHT_NO_SHADOWS;
        World world(unshadowed);
        const Frame f = render(world, t, world.light(), cam);
        size_t not_lit = 0;
        for (float v : f.visibility) not_lit += v != 1.0f;
        CHECK(not_lit == 0);
        CHECK(f.stats.pass_count == 1);
    }
}

TEST_CASE("the map's memory is reported and follows resolution and format", "[shadowmap][stats]") {
    const Scene scene = antumbra::host::default_scene();
    World world(scene);
    const Camera cam = antumbra::host::standard_views(scene.bounds(), 64, 64).front();
    Technique t("shadowmap");
    struct Case {
        int resolution, format;
        uint64_t bytes;
    };
    for (const Case c : {Case{2048, 2, 2048ull * 2048 * 4}, Case{512, 0, 512ull * 512 * 2},
                         Case{1024, 1, 1024ull * 1024 * 4}}) {
        t.set("resolution", c.resolution).set("depth_format", c.format);
        const Frame f = render(world, t, world.light(), cam);
        // The map, and the split resolve's depth buffer over the 64x64 viewport (screen_split.hpp).
        CHECK(f.stats.gpu_memory_bytes == c.bytes + 64ull * 64 * 2);
        REQUIRE(f.stats.pass_count == 2);
        CHECK(std::string(f.stats.passes[0].name) == "shadow_map");
        CHECK(f.stats.passes[0].draw_calls == 3);  // ground, cow, torus
        CHECK(std::string(f.stats.passes[1].name) == "resolve");
    }
}
