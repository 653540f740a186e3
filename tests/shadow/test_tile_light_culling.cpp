// The tiled light culling of a batch's resolve (lib/shadow/tile_light_culling): the list
// of tiles each group of lights reaches is conservative (every tile holding a pixel whose
// surface point lies in a light's reach carries that light's bit; a light left out of a
// tile reaches none of its pixels, computed here in double from the host's depth) and
// useful (it holds few tiles beyond those: the point of the culling), over perspective,
// reversed-Z infinite and orthographic cameras, viewports at an offset and with partial
// tiles at their edges. The masks a batch writes through it are checked against single
// renders by [layered_maps], [reach_bound][batch] and conformance [batch].
#include <catch2/catch.hpp>

#include "harness.hpp"

#include "host/gbuffer.hpp"
#include "host/image_io.hpp"

#include "gl/state.hpp"
#include "plugin/frame_math.hpp"
#include "shadow/tile_light_culling.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>
#include <random>

using namespace shadowtest;
using antumbra::shadow::TileLightCulling;
using antumbra::shadow::TileLightReach;

namespace {

// A ground with nine blocks, every length times `scale`.
Scene blocks_scene(double scale = 1.0) {
    Scene s;
    const glm::dmat4 scaled = glm::scale(glm::dmat4(1.0), glm::dvec3(scale));
    s.add_instance(s.add_mesh(antumbra::host::make_plane(8.0, 8)), scaled, glm::vec3(0.8f), "ground");
    const uint32_t box = s.add_mesh(antumbra::host::make_box({0.3, 0.6, 0.3}));
    for (int i = 0; i < 9; ++i) {
        const glm::dvec3 at(-2.5 + 2.5 * (i % 3), 0.6, -2.5 + 2.5 * (i / 3));
        s.add_instance(box, scaled * glm::translate(glm::dmat4(1.0), at), glm::vec3(0.7f), "box");
    }
    return s;
}

// Whether the surface point of a pixel is in the light's reach, exactly (no margin), as
// the resolve's surface_visibility() decides it: within the range, and for a spot in the cone.
bool in_reach(const antumbra_light_desc& light, const glm::dvec3& world) {
    const glm::dvec3 position(light.position[0], light.position[1], light.position[2]);
    const glm::dvec3 l = world - position;
    const double dist = glm::length(l);
    if (!(dist > 0.0)) return true;
    if (dist > light.range) return false;
    if (light.type != ANTUMBRA_LIGHT_SPOT) return true;
    const glm::dvec3 axis = glm::normalize(glm::dvec3(light.direction[0], light.direction[1], light.direction[2]));
    return glm::dot(l / dist, axis) >= std::cos(light.spot_angle);
}

}  // namespace

TEST_CASE("a batch's tile list holds every tile a light reaches, and few others", "[tile_culling][batch]") {
    const GladGLContext& gl = Gl::get().gl();
    struct View {
        const char* what;
        Camera camera;
    };
    std::mt19937 rng(1515);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    size_t truth_pairs = 0, listed_pairs = 0, surface_tiles = 0, checked_tiles = 0;
    // The margins are relative: the same scene a thousand times smaller and larger (with the
    // cameras' near and far planes scaled alike) must stay conservative too.
    for (const double scale : {1.0, 1e-3, 1e3}) {
        INFO("scale " << scale);
        World world(blocks_scene(scale));
        std::vector<View> views = {
            {"perspective", look_camera(glm::dvec3(0.0, 6.5, 7.0) * scale, {0.0, 0.0, 0.0}, 150, 1.0, 0.05 * scale,
                                        100.0 * scale)},
            {"low, looking across", look_camera(glm::dvec3(-4.0, 1.0, 4.5) * scale, glm::dvec3(2.0, 0.3, -2.0) * scale,
                                                150, 1.1, 0.05 * scale, 100.0 * scale)},
        };
        if (scale == 1.0) {
            views.push_back(
                {"reversed-Z, infinite far", reversed_infinite_camera({5.0, 4.0, 6.0}, {0.5, 0.0, 0.0}, 150)});
            views.push_back({"orthographic", orthographic_camera({2.0, 8.0, 3.0}, {0.5, 0.0, 0.0}, 150, 4.5)});
        }
        for (View& v : views) {
            v.camera.height = 100;  // partial tiles at the top and right
            antumbra::host::GBuffer gbuffer(gl, v.camera.width, v.camera.height);
            world.renderer().draw_gbuffer(gbuffer, v.camera);
            const antumbra_frame_desc host = gbuffer.frame(v.camera);
            // The depth the reduction reads, and the points the resolve reconstructs from it.
            std::vector<float> depth(size_t(v.camera.width) * size_t(v.camera.height));
            gl.GetTextureImage(host.depth_texture, 0, GL_DEPTH_COMPONENT, GL_FLOAT,
                               GLsizei(depth.size() * sizeof(float)), depth.data());
            const glm::dmat4 clip_to_world = glm::inverse(v.camera.projection * v.camera.view);
            const bool zero_to_one = v.camera.depth_range == ANTUMBRA_DEPTH_ZERO_TO_ONE;
            const float background = antumbra::plugin::is_reversed_depth(v.camera.projection) ? 0.0f : 1.0f;

            for (int round = 0; round < 3; ++round) {
                // Eight lights of a group: spots and points of assorted sizes over the blocks.
                std::vector<antumbra_light_desc> lights;
                for (int i = 0; i < antumbra::shadow::kMaxTileLights; ++i) {
                    const glm::dvec3 p = glm::dvec3(3.5 * u(rng), 0.8 + 1.5 * std::abs(u(rng)), 3.5 * u(rng)) * scale;
                    const double range = (0.8 + 2.5 * std::abs(u(rng))) * scale;
                    if (i % 3 == 2) lights.push_back(point_light(p, range));
                    else
                        lights.push_back(spot_light(p, p + glm::dvec3(0.6 * u(rng), -1.0, 0.6 * u(rng)) * scale,
                                                    0.2 + 0.7 * std::abs(u(rng)), range));
                }
                antumbra_plugin_frame frame{};
                frame.struct_size = sizeof frame;
                frame.depth_range = host.depth_range;
                std::memcpy(frame.view, host.view, sizeof frame.view);
                std::memcpy(frame.projection, host.projection, sizeof frame.projection);
                std::memcpy(frame.viewport, host.viewport, sizeof frame.viewport);
                if (round == 2) {
                    // A viewport at an offset in the target: tiles count from its corner.
                    const int32_t inner[4] = {17, 9, v.camera.width - 30, v.camera.height - 20};
                    std::memcpy(frame.viewport, inner, sizeof inner);
                }
                const int vx = frame.viewport[0], vy = frame.viewport[1];
                const int vw = frame.viewport[2], vh = frame.viewport[3];
                frame.depth_texture = host.depth_texture;
                TileLightReach reach[antumbra::shadow::kMaxTileLights];
                for (size_t i = 0; i < lights.size(); ++i)
                    reach[i] = antumbra::shadow::tile_light_reach(frame, plugin_light_desc(lights[i]));

                TileLightCulling tiles;
                std::string error;
                REQUIRE(tiles.reduce(gl, frame, 2, error));
                tiles.cull(gl, reach, int(lights.size()), 1);  // the second list: lists are per group
                const std::vector<TileLightCulling::Tile> list = tiles.read_list(gl, 1);
                CHECK(tiles.read_list(gl, 0).empty());
                std::vector<uint32_t> listed(size_t(tiles.columns()) * size_t(tiles.rows()), 0u);
                for (const auto& t : list) {
                    REQUIRE(t.column < tiles.columns());
                    REQUIRE(t.row < tiles.rows());
                    CHECK(t.lights != 0u);
                    CHECK(listed[size_t(t.row) * size_t(tiles.columns()) + size_t(t.column)] == 0u);  // listed once
                    listed[size_t(t.row) * size_t(tiles.columns()) + size_t(t.column)] = t.lights;
                }
                std::vector<uint32_t> truth(listed.size(), 0u);
                std::vector<bool> surface(listed.size(), false);
                // The points as the resolve reconstructs them, over the frame's viewport.
                for (int y = vy; y < vy + vh; ++y)
                    for (int x = vx; x < vx + vw; ++x) {
                        const float d = depth[size_t(y) * size_t(v.camera.width) + size_t(x)];
                        if (d == background) continue;
                        const size_t t = size_t((y - vy) / TileLightCulling::kTile) * size_t(tiles.columns()) +
                                         size_t((x - vx) / TileLightCulling::kTile);
                        surface[t] = true;
                        const glm::dvec4 ndc((x - vx + 0.5) / vw * 2.0 - 1.0, (y - vy + 0.5) / vh * 2.0 - 1.0,
                                             zero_to_one ? double(d) : 2.0 * d - 1.0, 1.0);
                        const glm::dvec4 w = clip_to_world * ndc;
                        const glm::dvec3 world_point = glm::dvec3(w) / w.w;
                        for (size_t i = 0; i < lights.size(); ++i)
                            if (in_reach(lights[i], world_point)) truth[t] |= 1u << i;
                    }
                for (size_t t = 0; t < listed.size(); ++t) {
                    INFO(v.what << ", round " << round << ", tile " << t % size_t(tiles.columns()) << ","
                                << t / size_t(tiles.columns()) << ": reached by " << truth[t] << ", listed "
                                << listed[t]);
                    CHECK((truth[t] & ~listed[t]) == 0u);  // conservative
                    if (!surface[t]) CHECK(listed[t] == 0u);  // background only: nothing to resolve
                    truth_pairs += size_t(__builtin_popcount(truth[t]));
                    listed_pairs += size_t(__builtin_popcount(listed[t]));
                    surface_tiles += surface[t] ? 1 : 0;
                    ++checked_tiles;
                }
            }
        }
    }
    // Useful: the lights' (tile, light) pairs listed stay near those truly reached, far below
    // every light on every tile with a surface (what the union-rectangle draw paid about).
    INFO("pairs reached " << truth_pairs << ", listed " << listed_pairs << ", every light on every surface tile "
                          << surface_tiles * antumbra::shadow::kMaxTileLights << " (" << checked_tiles << " tiles)");
    CHECK(truth_pairs > 100);
    CHECK(double(listed_pairs) <= 2.0 * double(truth_pairs));  // tile granularity, the box's bounding sphere
    CHECK(double(listed_pairs) <= 0.5 * double(surface_tiles * antumbra::shadow::kMaxTileLights));
    WARN("tile culling: pairs reached " << truth_pairs << ", listed " << listed_pairs << ", all "
                                        << surface_tiles * antumbra::shadow::kMaxTileLights);
}

TEST_CASE("a batch resolved over tiles writes the single renders' masks and leaves the host's GL state alone",
          "[tile_culling][batch]") {
    const GladGLContext& gl = Gl::get().gl();
    Scene scene = blocks_scene();
    for (int i = 0; i < 6; ++i) {
        const double a = 6.2831853 * i / 6.0;
        const glm::dvec3 p(2.5 * std::cos(a), 2.4, 2.5 * std::sin(a));
        scene.lights.push_back(spot_light(p, p + glm::dvec3(-0.4 * std::cos(a), -1.0, -0.4 * std::sin(a)), 0.5, 4.0));
    }
    World world(std::move(scene));
    std::vector<antumbra_light> lights;
    for (size_t i = 0; i < world.scene().lights.size(); ++i) lights.push_back(world.light(i));
    const Camera camera = look_camera({0.0, 6.5, 7.0}, {0.0, 0.0, 0.0}, 144, 1.0);
    Technique tiled("shadowmap"), untiled("shadowmap"), single("shadowmap");
    for (Technique* t : {&tiled, &untiled, &single}) t->set("resolution", 256).set("filter", 2);
    untiled.set("tile_culling", 0);

    BatchTargets targets(world, camera, lights.size());

    // The host's own bindings where the culling binds its buffers (storage slots 0-2, the
    // indirect buffer, a vertex array).
    const HostBindings host;

    for (int frame_number = 0; frame_number < 4; ++frame_number) {  // maps made, then cached
        // Frames 0-1 tiled, 2-3 with tile_culling 0: the light list over the union of the
        // lights' rectangles, as before tiles (the same masks, two draws fewer).
        const bool tiles_on = frame_number < 2;
        Technique& batched = tiles_on ? tiled : untiled;
        INFO("frame " << frame_number << (tiles_on ? ", tiled" : ", tile_culling 0"));
        antumbra_stats stats{};
        stats.struct_size = sizeof stats;
        const auto before = antumbra::gl::StateSnapshot::capture(gl, antumbra::gl::StateScope::everything(gl));
        const antumbra_status st = antumbra_technique_render_lights(
            batched.get(), world.handle(), lights.data(), uint32_t(lights.size()), &targets.frame, &targets.out, &stats,
            nullptr);
        INFO(antumbra_get_error_message(Gl::get().context()));
        REQUIRE(st == ANTUMBRA_OK);
        const auto after = antumbra::gl::StateSnapshot::capture(gl, antumbra::gl::StateScope::everything(gl));
        for (const std::string& d : before.differences(after)) FAIL_CHECK("GL state changed: " << d);
        // The tiled path: the outsides' fill, the depth reduction, the tiles' light test, the
        // tiles' draw.
        uint32_t resolve_draws = 0;
        for (uint32_t p = 0; p < stats.pass_count && p < ANTUMBRA_MAX_PASSES; ++p)
            if (std::strcmp(stats.passes[p].name, "resolve") == 0) resolve_draws = stats.passes[p].draw_calls;
        CHECK(resolve_draws == (tiles_on ? 4u : 2u));
        size_t lit = 0;
        for (size_t i = 0; i < lights.size(); ++i) {
            INFO("light " << i);
            const std::vector<float> got = targets.read(i);
            const std::vector<float> want = render(world, single, lights[i], camera).visibility;
            REQUIRE(got.size() == want.size());
            size_t differ = 0;
            for (size_t k = 0; k < got.size(); ++k) {
                differ += std::memcmp(&got[k], &want[k], sizeof(float)) != 0;
                lit += want[k] > 0.5f;
            }
            CHECK(differ == 0);
        }
        CHECK(lit > 500);  // the cones light something: the comparison is not of empty masks
    }
}
