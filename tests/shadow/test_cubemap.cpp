// The cubemap plugin against exact sphere and box shadows: a light at the centre of a
// spherical room (its wall is met by every direction, so by every cube-face border and
// corner, exactly diagonal directions included), spheres whose shadows straddle face
// borders, a light 0.01 above the ground, a light
// inside a closed box; the three fill methods give the same image bit for bit; error
// falls with resolution.
#include <catch2/catch.hpp>

#include "analytic.hpp"
#include "harness.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstring>

using namespace shadowtest;

namespace {

struct Room {
    Scene scene;
    Occluders occluders;  // what can shadow the walls (the spheres)
};

// A spherical room of radius 3 centred on the light at the origin (a smooth receiver with
// no corners of its own, so only the cube's borders are tested), with spheres on
// face-border and corner directions, so shadows fall across borders of the cube map.
Room room(bool with_spheres) {
    Room r;
    const uint32_t wall = r.scene.add_mesh(antumbra::host::make_uv_sphere(3.0, 96, 192));
    r.scene.add_instance(wall, glm::dmat4(1.0), glm::vec3(0.8f), "room");
    if (with_spheres) {
        const uint32_t sphere = r.scene.add_mesh(antumbra::host::make_uv_sphere(0.3, 32, 64));
        for (const glm::dvec3& c : {glm::dvec3(1.0, 1.0, 0.2), glm::dvec3(-0.9, 0.9, 0.9), glm::dvec3(0.8, -0.8, -0.8),
                                    glm::dvec3(1.1, 0.0, 1.1), glm::dvec3(0.0, -1.0, 1.0), glm::dvec3(-1.2, -0.3, 0.0),
                                    glm::dvec3(0.9, 0.9, -0.9), glm::dvec3(-1.0, -1.0, -0.3),
                                    // and two whose centres lie inside one face, reaching into the next
                                    glm::dvec3(1.3, 1.0, -0.4), glm::dvec3(-0.5, 1.25, 0.9)}) {
            r.scene.add_instance(sphere, glm::translate(glm::dmat4(1.0), c), glm::vec3(0.7f), "sphere");
            r.occluders.spheres.push_back({c, 0.3});
        }
    }
    r.scene.lights.push_back(point_light({0.0, 0.0, 0.0}));
    return r;
}

// Cameras inside the room looking at directions where three cube faces meet (corners)
// and where two do (edges).
std::vector<Camera> room_views(int size) {
    std::vector<Camera> v;
    for (const glm::dvec3& target : {glm::dvec3(2, 2, 2), glm::dvec3(-2, 2, -2), glm::dvec3(2, -2, 0),
                                     glm::dvec3(-2, -2, 2), glm::dvec3(0, 2, -2), glm::dvec3(2, 0.3, -2),
                                     glm::dvec3(2, 1.55, -0.6), glm::dvec3(-0.8, 2, 1.45)})
        v.push_back(look_camera(-0.3 * target + glm::dvec3(0.05, 0.03, 0.02), target, size, 1.3, 0.05, 20.0));
    return v;
}

struct Classified {
    size_t lit_expected = 0, lit_wrong = 0, shadow_expected = 0, shadow_wrong = 0;
};

// Pixels of `instance` (-1 = any) more than `margin` world units from every exact shadow
// edge: lit ones must be >= 0.5, shadowed ones < 0.5. `shrunk` defaults to the occluders
// shrunk by the margin.
Classified classify(const Frame& f, const Occluders& occ, const antumbra_light_desc& light, double margin,
                    int instance = -1, const Occluders* shrunk_occluders = nullptr) {
    Classified c;
    const Occluders grown = occ.grown(margin), shrunk = shrunk_occluders ? *shrunk_occluders : occ.grown(-margin);
    for (size_t i = 0; i < f.visibility.size(); ++i) {
        if (f.background(i) || (instance >= 0 && f.instance[i] != instance)) continue;
        if (!blocked(grown, f.world[i], light)) {
            ++c.lit_expected;
            c.lit_wrong += f.visibility[i] < 0.5f;
        } else if (blocked(shrunk, f.world[i], light)) {
            ++c.shadow_expected;
            c.shadow_wrong += f.visibility[i] >= 0.5f;
        }
    }
    return c;
}

}  // namespace

TEST_CASE("an empty room around the light is lit everywhere, across every face border and corner",
          "[cubemap][seams]") {
    Room r = room(false);
    World world(r.scene);
    for (int filter : {0, 2, 6}) {
        INFO("filter " << filter);
        Technique t("cubemap");
        t.set("filter", filter).set("resolution", 256);
        size_t pixels = 0, dark = 0;
        int view = 0;
        for (const Camera& cam : room_views(96)) {
            const Frame f = render(world, t, world.light(), cam);
            save_mask("empty_room_f" + std::to_string(filter) + "_v" + std::to_string(view++), f);
            for (size_t i = 0; i < f.visibility.size(); ++i) {
                if (f.background(i)) continue;
                ++pixels;
                dark += f.visibility[i] < 0.999f;
            }
        }
        INFO("pixels " << pixels << ", darkened " << dark);
        REQUIRE(pixels > 30000);
        CHECK(dark == 0);
    }
}

TEST_CASE("shadows across cube-face borders are neither cracked nor doubled", "[cubemap][seams]") {
    Room r = room(true);
    World world(r.scene);
    for (int filter : {0, 1, 4, 6}) {
        INFO("filter " << filter);
        Technique t("cubemap");
        t.set("filter", filter).set("resolution", 512);
        Classified total;
        int view = 0;
        for (const Camera& cam : room_views(128)) {
            const Frame f = render(world, t, world.light(), cam);
            save_mask("room_f" + std::to_string(filter) + "_v" + std::to_string(view++), f);
            // The wall only; a texel there is at most 2 * 3 / 512 = 0.012 wide.
            const Classified c = classify(f, r.occluders, r.scene.lights[0], 0.05, 0);
            total.lit_expected += c.lit_expected;
            total.lit_wrong += c.lit_wrong;
            total.shadow_expected += c.shadow_expected;
            total.shadow_wrong += c.shadow_wrong;
        }
        INFO("lit " << total.lit_expected << " (wrong " << total.lit_wrong << "), shadowed " << total.shadow_expected
                    << " (wrong " << total.shadow_wrong << ")");
        REQUIRE(total.lit_expected > 30000);
        REQUIRE(total.shadow_expected > 2000);
        CHECK(total.lit_wrong == 0);
        CHECK(total.shadow_wrong == 0);
    }
}

TEST_CASE("the three fill methods give the same image bit for bit", "[cubemap][fill]") {
    Room r = room(true);
    // And a receiver the light is close to, with an occluder on the ground.
    World world(r.scene);
    const std::vector<Camera> views = room_views(96);
    for (int filter : {0, 2}) {
        for (int bias : {1, 3}) {
            INFO("filter " << filter << ", bias mode " << bias);
            std::vector<std::vector<float>> images[3];
            for (int method = 0; method < 3; ++method) {
                Technique t("cubemap");
                t.set("fill_method", method).set("filter", filter).set("bias_mode", bias).set("resolution", 256);
                for (const Camera& cam : views) {
                    const Frame f = render(world, t, world.light(), cam);
                    images[method].push_back(f.visibility);
                    if (&cam != &views.front()) continue;  // later views reuse the map
                    CHECK(f.stats.pass_count == (method == 0 ? 7u : 2u));  // six faces or one, and the resolve
                }
            }
            for (size_t v = 0; v < views.size(); ++v) {
                INFO("view " << v);
                const size_t bytes = images[0][v].size() * sizeof(float);
                CHECK(std::memcmp(images[0][v].data(), images[1][v].data(), bytes) == 0);
                CHECK(std::memcmp(images[0][v].data(), images[2][v].data(), bytes) == 0);
            }
        }
    }
}

TEST_CASE("six passes skip instances outside a face; the fan-out methods draw each instance once",
          "[cubemap][fill]") {
    Room r = room(true);
    World world(r.scene);
    const Camera cam = room_views(64).front();
    Technique six("cubemap"), fanout("cubemap");
    fanout.set("fill_method", 1);
    const Frame a = render(world, six, world.light(), cam);
    const Frame b = render(world, fanout, world.light(), cam);
    uint32_t face_draws = 0;
    for (uint32_t p = 0; p < 6; ++p) face_draws += a.stats.passes[p].draw_calls;
    // The room meets every face; each sphere a few faces (never all six).
    CHECK(face_draws > 6 + 10);
    CHECK(face_draws < 6 * 11);
    CHECK(b.stats.passes[0].draw_calls == 11);
    // The six faces, and the split resolve's depth buffer over the 64x64 viewport.
    CHECK(a.stats.gpu_memory_bytes == 6ull * 1024 * 1024 * 4 + 64ull * 64 * 2);
}

TEST_CASE("a light 0.01 above the ground lights and shadows it like the exact answer", "[cubemap][hard]") {
    Scene scene;
    const uint32_t plane = scene.add_mesh(antumbra::host::make_plane(3.0, 8));
    scene.add_instance(plane, glm::dmat4(1.0), glm::vec3(0.8f), "ground");
    const uint32_t box = scene.add_mesh(antumbra::host::make_box(glm::dvec3(0.2, 0.15, 0.3)));
    const glm::dvec3 c(0.6, 0.15, -0.2);
    scene.add_instance(box, glm::translate(glm::dmat4(1.0), c), glm::vec3(0.7f), "box");
    scene.lights.push_back(point_light({0.0, 0.01, 0.0}));
    Occluders occ;
    occ.boxes.push_back({c - glm::dvec3(0.2, 0.15, 0.3), c + glm::dvec3(0.2, 0.15, 0.3)});
    World world(scene);
    Technique t("cubemap");
    const Camera cam = look_camera({-0.8, 2.5, 1.8}, {0.3, 0, -0.3}, 192);
    const Frame f = render(world, t, world.light(), cam);
    save_mask("light_near_ground", f);
    // Shadow rays from the ground hug it (the light is 0.01 up): the box is shrunk at its
    // sides and top only for "deep in shadow".
    Occluders inner = occ;
    inner.boxes[0].min += glm::dvec3(0.02, 0.0, 0.02);
    inner.boxes[0].max -= glm::dvec3(0.02);
    const Classified k = classify(f, occ, scene.lights[0], 0.02, 0, &inner);
    INFO("lit " << k.lit_expected << " (wrong " << k.lit_wrong << "), shadowed " << k.shadow_expected << " (wrong "
                << k.shadow_wrong << ")");
    REQUIRE(k.lit_expected > 10000);
    REQUIRE(k.shadow_expected > 2000);
    CHECK(k.lit_wrong == 0);
    CHECK(k.shadow_wrong == 0);
}

TEST_CASE("a light inside a closed box leaves everything outside it in shadow", "[cubemap][hard]") {
    Scene scene;
    const uint32_t plane = scene.add_mesh(antumbra::host::make_plane(3.0, 8));
    scene.add_instance(plane, glm::dmat4(1.0), glm::vec3(0.8f), "ground");
    const uint32_t box = scene.add_mesh(antumbra::host::make_box(glm::dvec3(0.3)));
    scene.add_instance(box, glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, 0.8, 0.0)), glm::vec3(0.7f), "box");
    const uint32_t sphere = scene.add_mesh(antumbra::host::make_uv_sphere(0.3, 16, 32));
    scene.add_instance(sphere, glm::translate(glm::dmat4(1.0), glm::dvec3(1.0, 0.3, 0.5)), glm::vec3(0.7f), "sphere");
    scene.lights.push_back(point_light({0.05, 0.85, -0.02}));
    World world(scene);
    for (int bias : {1, 2, 3}) {
        INFO("bias mode " << bias);
        Technique t("cubemap");
        t.set("bias_mode", bias);
        const Frame f = render(world, t, world.light(), look_camera({1.5, 2.5, 2.5}, {0, 0.3, 0}, 160));
        size_t outside = 0, lit = 0;
        for (size_t i = 0; i < f.visibility.size(); ++i) {
            if (f.background(i) || f.instance[i] == 1) continue;  // the box's outside faces away from the light
            ++outside;
            lit += f.visibility[i] >= 0.5f;
        }
        INFO("outside pixels " << outside << ", lit " << lit);
        REQUIRE(outside > 10000);
        CHECK(lit == 0);
    }
}

TEST_CASE("cube-map error falls as resolution grows", "[cubemap][accuracy]") {
    Room r = room(true);
    World world(r.scene);
    double previous = 1.0;
    for (int res : {128, 512, 2048}) {
        Technique t("cubemap");
        t.set("resolution", res).set("filter", 0);
        size_t compared = 0, wrong = 0;
        for (const Camera& cam : room_views(128)) {
            const Frame f = render(world, t, world.light(), cam);
            for (size_t i = 0; i < f.visibility.size(); ++i) {
                if (f.instance[i] != 0) continue;
                ++compared;
                wrong += (f.visibility[i] >= 0.5f) == blocked(r.occluders, f.world[i], r.scene.lights[0]);
            }
        }
        const double fraction = double(wrong) / double(compared);
        INFO("resolution " << res << ": " << wrong << " of " << compared << " wall pixels misclassified");
        CHECK(fraction < previous);
        CHECK(fraction < 0.5);
        previous = fraction;
    }
    CHECK(previous < 0.005);
}

TEST_CASE("the room moved 1e5 units away gives the same cube-map shadows", "[cubemap][precision]") {
    const Room base = room(true);
    World world0(base.scene);
    Scene moved = base.scene;
    const glm::dvec3 offset(1e5, -3.7e4, 6e4);
    moved.translate(offset);
    World world1(moved);
    Technique t0("cubemap"), t1("cubemap");
    size_t compared = 0, differ = 0;
    for (const Camera& cam : room_views(96)) {
        Camera far_cam = cam;
        far_cam.view = cam.view * glm::translate(glm::dmat4(1.0), -offset);
        const Frame a = render(world0, t0, world0.light(), cam);
        const Frame b = render(world1, t1, world1.light(), far_cam);
        for (size_t i = 0; i < a.visibility.size(); ++i) {
            if (a.instance[i] < 0 || a.instance[i] != b.instance[i]) continue;
            ++compared;
            differ += (a.visibility[i] >= 0.5f) != (b.visibility[i] >= 0.5f);
        }
    }
    INFO("compared " << compared << ", differ " << differ);
    REQUIRE(compared > 50000);
    CHECK(double(differ) < 0.002 * double(compared));
}
