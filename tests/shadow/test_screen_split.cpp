// The split resolve (lib/plugin/screen_split, MapTechniqueOf::resolve_split_by_reach): a
// sort pass writes the pixels the map cannot change and the filtered lookup runs only on
// the rest, rejected by an early depth test. The mask must be the unsplit one bit for bit
// (screen_split 0), for spots, point lights and a directional light, every filter kind, at
// reach bound on and off, from cameras of every projection; it costs one more draw and
// 2 bytes a pixel, reported in gpu_memory_bytes; the host's GL state is unchanged.
#include <catch2/catch.hpp>

#include "harness.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>
#include <string>

using namespace shadowtest;

namespace {

uint32_t resolve_draws(const Frame& f) { return pass_draws(f, "resolve"); }

Scene split_scene() {
    Scene s = ground_with_three_boxes();
    s.lights.push_back(spot_light({0.8, 2.2, 0.6}, {0.0, 0.0, 0.0}, 0.45, 3.5));
    s.lights.push_back(spot_light({3.5, 1.5, 2.0}, {2.5, 0.0, 1.0}, 1.1, 0.0));  // no range: the cone alone
    s.lights.push_back(directional_light({-0.3, -1.0, -0.2}));
    s.lights.push_back(point_light({0.5, 1.2, 0.8}, 2.0));
    s.lights.push_back(point_light({2.0, 0.9, 1.8}, 0.0));  // unlimited: the background alone is sorted out
    return s;
}

size_t differing(const Frame& a, const Frame& b) {
    size_t n = 0;
    for (size_t i = 0; i < a.visibility.size(); ++i)
        n += std::memcmp(&a.visibility[i], &b.visibility[i], sizeof(float)) != 0;
    return n;
}

}  // namespace

TEST_CASE("a split resolve writes the unsplit mask bit for bit, with one more draw and its depth buffer's bytes",
          "[screen_split]") {
    World world(split_scene());
    const int size = 128;
    const struct {
        const char* what;
        Camera camera;
    } views[] = {
        {"overview", look_camera({0.0, 7.0, 7.5}, {0.0, 0.0, 0.0}, size, 1.0)},
        {"inside the first spot's reach", look_camera({0.5, 1.4, 0.4}, {-0.5, 0.0, -0.5}, size, 1.2)},
        {"reversed-Z, infinite far", reversed_infinite_camera({5.0, 4.0, 6.0}, {0.5, 0.0, 0.0}, size)},
        {"orthographic", orthographic_camera({2.0, 8.0, 3.0}, {0.5, 0.0, 0.0}, size, 4.5)},
    };
    size_t sorted_out_views = 0;
    for (const auto& view : views) {
        for (size_t li = 0; li < world.scene().lights.size(); ++li) {
            const bool point = world.scene().lights[li].type == ANTUMBRA_LIGHT_POINT;
            for (int filter : {0, 2, 6}) {
                for (int reach_bound : {1, 0}) {
                    INFO(view.what << ", light " << li << ", filter " << filter << ", reach_bound " << reach_bound);
                    Technique split(point ? "cubemap" : "shadowmap"), whole(point ? "cubemap" : "shadowmap");
                    for (Technique* t : {&split, &whole})
                        t->set("filter", filter).set("resolution", 256).set("reach_bound", reach_bound);
                    whole.set("screen_split", 0);
                    RenderOptions options;
                    options.check_state = true;
                    options.stats_flags = ANTUMBRA_STATS_SAMPLES;
                    const Frame a = render(world, split, world.light(li), view.camera, options);
                    const Frame b = render(world, whole, world.light(li), view.camera, options);
                    REQUIRE(a.visibility.size() == b.visibility.size());
                    CHECK(differing(a, b) == 0);
                    CHECK(a.state_changes.empty());
                    // Without a map nothing is split; with one, the sort pass is one draw more
                    // and its depth buffer covers the viewport at 2 bytes a pixel.
                    const bool has_map = a.stats.gpu_memory_bytes != 0;
                    if (has_map && resolve_draws(b) > 0) {
                        CHECK(resolve_draws(a) == resolve_draws(b) + 1);
                        CHECK(a.stats.gpu_memory_bytes == b.stats.gpu_memory_bytes + uint64_t(size) * size * 2);
                        // The full pass ran on fewer pixels than the unsplit one where the
                        // background or the reach ruled some out: its fragments are the sort
                        // pass's (all of the box) plus the marked ones.
                        if (a.stats.samples_passed < 2 * b.stats.samples_passed) ++sorted_out_views;
                    }
                }
            }
        }
    }
    // The test means something: most cases split, and pixels were sorted out.
    CHECK(sorted_out_views > 40);
}
