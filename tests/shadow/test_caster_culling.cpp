// A spot's map leaves out the casters that cannot shadow any receiver from the light
// (lib/shadow/caster_cull, shadowmap's caster_culling): the ground under everything is not
// drawn (draws counted), the slab over a box is. The mask changes only where the ground
// darkened a filter tap though it occludes no point of any receiver (its own acne under a
// grazing spot, taps behind its own depth, receiver planes extrapolated below it at a
// contact): those taps are lit now, and under a steep spot with a constant offset or back
// faces nothing changes. A receiver moving under a culled caster brings it back into the
// map (the cached map is re-made).
#include <catch2/catch.hpp>

#include "harness.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>
#include <string>
#include <vector>

using namespace shadowtest;

namespace {

// The ground (casts and receives), a sphere on it, a slab floating over a box: the slab
// and the sphere shadow; the ground shadows nothing, being under every receiver and the
// light. The last instance is a NO_CAST receiver parked far to the side, inside the
// ground's extent, moved under the ground by the cache test.
Scene culling_scene() {
    Scene s;
    s.add_instance(s.add_mesh(antumbra::host::make_plane(4.0, 4)), glm::dmat4(1.0), glm::vec3(0.8f), "ground");
    s.add_instance(s.add_mesh(antumbra::host::make_sphere_with_triangles(0.4, 800)),
                   glm::translate(glm::dmat4(1.0), {-0.8, 0.4, 0.3}), glm::vec3(0.7f), "sphere");
    const uint32_t box = s.add_mesh(antumbra::host::make_box({0.3, 0.3, 0.3}));
    s.add_instance(box, glm::translate(glm::dmat4(1.0), {0.9, 0.3, -0.2}), glm::vec3(0.7f), "box");
    s.add_instance(s.add_mesh(antumbra::host::make_box({0.5, 0.05, 0.5})),
                   glm::translate(glm::dmat4(1.0), {0.9, 1.2, -0.2}), glm::vec3(0.6f), "slab");
    s.add_instance(box, glm::translate(glm::dmat4(1.0), {-3.0, 0.3, -3.0}), glm::vec3(0.5f), "receiver",
                   ANTUMBRA_INSTANCE_NO_CAST);
    s.lights.push_back(spot_light({0.2, 3.0, 0.6}, {0.0, 0.0, 0.0}, 0.75, 6.0));
    s.lights.push_back(spot_light({-2.5, 1.6, 1.5}, {-0.5, 0.0, 0.0}, 0.6, 0.0));
    return s;
}

uint32_t map_draws(const Frame& f) {
    for (uint32_t p = 0; p < f.stats.pass_count && p < ANTUMBRA_MAX_PASSES; ++p)
        if (std::string(f.stats.passes[p].name) == "shadow_map") return f.stats.passes[p].draw_calls;
    return 0;
}

size_t shadowed(const Frame& f) {
    size_t n = 0;
    for (size_t i = 0; i < f.visibility.size(); ++i) n += !f.background(i) && f.visibility[i] > 0.0f && f.visibility[i] < 0.5f;
    return n;
}

size_t differing(const Frame& a, const Frame& b) {
    size_t n = 0;
    for (size_t i = 0; i < a.visibility.size(); ++i) n += std::memcmp(&a.visibility[i], &b.visibility[i], sizeof(float)) != 0;
    return n;
}

}  // namespace

TEST_CASE("a spot's map leaves out casters that cannot shadow a receiver, and its mask loses only their self-shadowing",
          "[caster_culling]") {
    World world(culling_scene());
    const Camera cameras[] = {look_camera({0.0, 5.0, 5.5}, {0.0, 0.0, 0.0}, 128, 0.9),
                              look_camera({2.5, 1.0, 2.0}, {0.5, 0.3, -0.2}, 128, 0.8)};
    size_t shadow_seen = 0, removed = 0;
    for (size_t li = 0; li < 2; ++li)
        for (const Camera& camera : cameras)
            for (int bias = 0; bias < 4; ++bias)
                for (int filter : {0, 2, 6}) {
                    INFO("light " << li << ", bias mode " << bias << ", filter " << filter);
                    Technique culled("shadowmap"), all("shadowmap");
                    for (Technique* t : {&culled, &all}) t->set("bias_mode", bias).set("filter", filter).set("resolution", 512);
                    all.set("caster_culling", 0);
                    const Frame a = render(world, culled, world.light(li), camera);
                    const Frame b = render(world, all, world.light(li), camera);
                    // Leaving a caster out can only make taps lit. The ground is the one left
                    // out, and no segment from the light to a point of a receiver enters it:
                    // a tap it darkened was an artifact of the filter (its own acne under the
                    // grazing spot, taps behind its own depth at the edge of a penumbra, a
                    // receiver plane extrapolated below it at a contact), and only those
                    // change, towards lit. Under the steep spot, a constant offset or back
                    // faces have none of them.
                    size_t darker = 0;
                    for (size_t i = 0; i < a.visibility.size(); ++i) darker += a.visibility[i] < b.visibility[i];
                    CHECK(darker == 0);
                    if (li == 0 && (bias == 0 || bias == 3)) CHECK(differing(a, b) == 0);
                    removed += differing(a, b);
                    // All four casters meet both spots' frusta; only the ground is left out.
                    CHECK(map_draws(b) == 4);
                    CHECK(map_draws(a) == 3);
                    shadow_seen += shadowed(a);
                }
    CHECK(shadow_seen > 1000);  // the masks compared hold shadows
    CHECK(removed > 0);         // and self-shadowing the culling removed
}

TEST_CASE("a receiver moving under a culled caster brings it back into the cached map", "[caster_culling][light_cache]") {
    World world(culling_scene());
    const Camera camera = look_camera({0.0, 5.0, 5.5}, {0.0, 0.0, 0.0}, 128, 0.9);
    Technique t("shadowmap");
    t.set("resolution", 512);
    const Frame first = render(world, t, world.light(0), camera);
    CHECK(map_draws(first) == 3);
    const Frame again = render(world, t, world.light(0), camera);
    CHECK(again.stats.cached == 1);
    // The NO_CAST receiver moves under the ground, where the ground can shadow it (it is in
    // neither the spot's casters nor its view): the ground must be drawn now.
    world.update_instance(4, glm::translate(glm::dmat4(1.0), {0.0, -0.5, 0.0}), ANTUMBRA_INSTANCE_NO_CAST);
    const Frame moved = render(world, t, world.light(0), camera);
    CHECK(moved.stats.cached == 0);
    CHECK(map_draws(moved) == 4);
    Technique fresh("shadowmap");
    fresh.set("resolution", 512).set("caster_culling", 0);
    CHECK(differing(moved, render(world, fresh, world.light(0), camera)) == 0);
}

TEST_CASE("a point light's cube map leaves out casters that cannot shadow a receiver", "[caster_culling][cubemap]") {
    Scene scene = culling_scene();
    scene.lights.push_back(point_light({0.2, 2.5, 0.6}, 8.0));
    World world(scene);
    const Camera camera = look_camera({0.0, 5.0, 5.5}, {0.0, 0.0, 0.0}, 128, 0.9);
    auto face_draws = [](const Frame& f) {
        uint32_t n = 0;
        for (uint32_t p = 0; p < f.stats.pass_count && p < ANTUMBRA_MAX_PASSES; ++p)
            if (std::string(f.stats.passes[p].name).rfind("cube_face_", 0) == 0) n += f.stats.passes[p].draw_calls;
        return n;
    };
    size_t shadow_seen = 0;
    for (int filter : {0, 2}) {
        INFO("filter " << filter);
        Technique culled("cubemap"), all("cubemap");
        for (Technique* t : {&culled, &all}) t->set("filter", filter).set("resolution", 256);
        all.set("caster_culling", 0);
        const Frame a = render(world, culled, world.light(2), camera);
        const Frame b = render(world, all, world.light(2), camera);
        size_t darker = 0;
        for (size_t i = 0; i < a.visibility.size(); ++i) darker += a.visibility[i] < b.visibility[i];
        CHECK(darker == 0);
        CHECK(differing(a, b) <= a.visibility.size() / 100);
        // The ground lies in the five faces that look down or sideways; it is drawn in none.
        CHECK(face_draws(a) + 5 <= face_draws(b));
        // Every visible point is within the range: a dark pixel is a shadow.
        for (size_t i = 0; i < a.visibility.size(); ++i) shadow_seen += !a.background(i) && a.visibility[i] < 0.5f;
    }
    CHECK(shadow_seen > 500);
}
