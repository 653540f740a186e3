// The resolve bounded by the light's reach (lib/shadow/reach_rect, MapTechniqueOf's
// resolve_rect): the rectangle holds every pixel a point of the reach can project to, for
// random lights and cameras of every projection; and a bounded render's mask is the
// unbounded one's bit for bit (reach_bound 0), for spots and point lights seen from above,
// from inside the reach, with the reach around or behind the camera, off screen, and with
// reversed-Z, infinite far and orthographic cameras, in single renders and in a batch.
#include <catch2/catch.hpp>

#include "harness.hpp"

#include "shadow/reach_rect.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstring>
#include <optional>
#include <random>
#include <string>
#include <vector>

using namespace shadowtest;
using antumbra::shadow::PixelRect;
using antumbra::shadow::reach_rect;

namespace {

// The frame of `camera` over its viewport placed at (x, y) of the target.
antumbra_plugin_frame frame_of(const Camera& camera, int x = 0, int y = 0) {
    antumbra_plugin_frame f{};
    f.struct_size = sizeof f;
    f.depth_range = camera.depth_range;
    std::memcpy(f.view, &camera.view[0][0], sizeof f.view);
    std::memcpy(f.projection, &camera.projection[0][0], sizeof f.projection);
    f.viewport[0] = x;
    f.viewport[1] = y;
    f.viewport[2] = camera.width;
    f.viewport[3] = camera.height;
    return f;
}

// The pixel a world point projects to, when it is in front of the near plane and on screen.
std::optional<std::pair<int, int>> pixel_of(const Camera& camera, const glm::dvec3& world) {
    const glm::dvec4 c = camera.projection * camera.view * glm::dvec4(world, 1.0);
    if (!(c.w > 0.0)) return std::nullopt;
    const glm::dvec3 ndc = glm::dvec3(c) / c.w;
    const double z_near = camera.depth_range == ANTUMBRA_DEPTH_ZERO_TO_ONE ? 1.0 : -1.0;
    const bool reversed = camera.depth_range == ANTUMBRA_DEPTH_ZERO_TO_ONE;
    if (reversed ? ndc.z > z_near : ndc.z < z_near) return std::nullopt;
    if (std::abs(ndc.x) >= 1.0 || std::abs(ndc.y) >= 1.0) return std::nullopt;
    return std::make_pair(int(std::floor((ndc.x + 1.0) * 0.5 * camera.width)),
                          int(std::floor((ndc.y + 1.0) * 0.5 * camera.height)));
}

bool inside(const PixelRect& r, std::pair<int, int> px) {
    return px.first >= r.x && px.first < r.x + r.width && px.second >= r.y && px.second < r.y + r.height;
}

uint32_t resolve_draws(const Frame& f) { return pass_draws(f, "resolve"); }

Scene reach_scene() {
    Scene s = ground_with_three_boxes();
    // Spots aimed at the boxes, ranges short of the whole ground; one wide, one whose range
    // ends inside the ground plane's lit disc.
    s.lights.push_back(spot_light({0.8, 2.2, 0.6}, {0.0, 0.0, 0.0}, 0.45, 3.5));
    s.lights.push_back(spot_light({3.5, 1.5, 2.0}, {2.5, 0.0, 1.0}, 1.1, 2.5));
    s.lights.push_back(spot_light({-2.0, 2.0, -1.5}, {-2.0, 0.0, -2.5}, 0.6, 2.05));
    s.lights.push_back(point_light({0.5, 1.2, 0.8}, 2.0));
    s.lights.push_back(point_light({2.0, 0.9, 1.8}, 1.6));
    return s;
}

struct View {
    const char* what;
    Camera camera;
};

std::vector<View> views(int size) {
    return {
        {"overview", look_camera({0.0, 7.0, 7.5}, {0.0, 0.0, 0.0}, size, 1.0)},
        {"inside the first spot's reach", look_camera({0.5, 1.4, 0.4}, {-0.5, 0.0, -0.5}, size, 1.2)},
        // The camera stands between the lights and looks away: reaches around and behind it.
        {"reaches around and behind the camera", look_camera({1.0, 0.6, 0.8}, {-5.0, 0.2, -3.0}, size, 1.0)},
        {"looking away from every light", look_camera({-4.0, 1.5, -4.0}, {-6.0, 0.0, -6.0}, size, 0.5)},
        {"reversed-Z, infinite far", reversed_infinite_camera({5.0, 4.0, 6.0}, {0.5, 0.0, 0.0}, size)},
        {"orthographic", orthographic_camera({2.0, 8.0, 3.0}, {0.5, 0.0, 0.0}, size, 4.5)},
    };
}

}  // namespace

TEST_CASE("a light's reach rectangle holds every pixel its reach projects to", "[reach_bound]") {
    std::mt19937 rng(15);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto vec = [&](double s) { return glm::dvec3(u(rng), u(rng), u(rng)) * s; };
    int bounded = 0, samples_seen = 0;
    for (int trial = 0; trial < 600; ++trial) {
        Camera camera;
        const glm::dvec3 eye = vec(6.0);
        const glm::dvec3 target = eye + vec(1.0) + glm::dvec3(0.0, 0.0, 1e-3);
        switch (trial % 3) {
        case 0: camera = look_camera(eye, target, 160, 0.4 + 1.6 * std::abs(u(rng))); break;
        case 1: camera = reversed_infinite_camera(eye, target, 160); break;
        default: camera = orthographic_camera(eye, target, 160, 1.0 + 5.0 * std::abs(u(rng))); break;
        }
        camera.width = 96 + (trial % 5) * 20;  // non-square viewports too
        const bool spot = trial % 2 == 0;
        const glm::dvec3 position = vec(5.0);
        const double range = 0.2 + 4.0 * std::abs(u(rng));
        const double angle = 0.05 + 1.5 * std::abs(u(rng));
        const antumbra_light_desc desc =
            spot ? spot_light(position, position + vec(1.0) + glm::dvec3(1e-3, 0.0, 0.0), angle, range)
                 : point_light(position, range);
        // The viewport at an offset in the target on some trials: the rectangle is in the
        // target's pixels.
        const int ox = trial % 7 == 3 ? 37 : 0, oy = trial % 7 == 3 ? 11 : 0;
        const std::optional<PixelRect> rect = reach_rect(frame_of(camera, ox, oy), plugin_light_desc(desc));
        if (!rect) continue;
        ++bounded;
        const glm::dvec3 axis(desc.direction[0], desc.direction[1], desc.direction[2]);
        for (int s = 0; s < 400; ++s) {
            // A point of the reach: within the range, and for a spot within the cone; every
            // fourth on its surface (the full range, the cone's edge), where the bound is tightest.
            const bool surface = s % 4 == 0;
            const double len = range * (surface ? 1.0 : std::abs(u(rng)));
            glm::dvec3 d = glm::normalize(vec(1.0) + glm::dvec3(1e-9));
            if (spot) {
                const glm::dvec3 side = glm::normalize(glm::cross(axis, d) + glm::dvec3(1e-12));
                const double theta = desc.spot_angle * (s % 8 == 1 ? 1.0 : std::sqrt(std::abs(u(rng))));
                d = axis * std::cos(theta) + side * std::sin(theta);
            }
            auto px = pixel_of(camera, position + d * len);
            if (!px) continue;
            px->first += ox;
            px->second += oy;
            ++samples_seen;
            INFO("trial " << trial << " rect " << rect->x << "," << rect->y << " " << rect->width << "x"
                          << rect->height << " pixel " << px->first << "," << px->second);
            REQUIRE(inside(*rect, *px));
        }
    }
    // The test means something: most trials are bounded, many samples land on screen.
    CHECK(bounded > 400);
    CHECK(samples_seen > 10000);
}

TEST_CASE("a resolve bounded by the light's reach writes the unbounded mask bit for bit", "[reach_bound]") {
    World world(reach_scene());
    int smaller = 0;
    for (const View& view : views(128)) {
        for (size_t li = 0; li < world.scene().lights.size(); ++li) {
            const bool spot = world.scene().lights[li].type == ANTUMBRA_LIGHT_SPOT;
            for (int filter : {2, 6}) {
                INFO(view.what << ", light " << li << ", filter " << filter);
                Technique bounded(spot ? "shadowmap" : "cubemap"), whole(spot ? "shadowmap" : "cubemap");
                for (Technique* t : {&bounded, &whole}) {
                    t->set("filter", filter).set("resolution", 256);
                    REQUIRE(antumbra_technique_set_culling(t->get(), ANTUMBRA_CULLING_OFF) == ANTUMBRA_OK);
                }
                // The baseline is the plain full-screen resolve: neither bounded nor split.
                whole.set("reach_bound", 0).set("screen_split", 0);
                const Frame a = render(world, bounded, world.light(li), view.camera);
                const Frame b = render(world, whole, world.light(li), view.camera);
                REQUIRE(a.visibility.size() == b.visibility.size());
                size_t differ = 0;
                for (size_t i = 0; i < a.visibility.size(); ++i)
                    differ += std::memcmp(&a.visibility[i], &b.visibility[i], sizeof(float)) != 0;
                CHECK(differ == 0);
                const std::optional<PixelRect> rect =
                    reach_rect(frame_of(view.camera), plugin_light_desc(world.scene().lights[li]));
                if (rect && rect->width * rect->height < view.camera.width * view.camera.height / 2) ++smaller;
                // Unbounded: one resolve draw; bounded: the fill's bands and the resolve, or the
                // fill alone when the reach is off screen.
                CHECK(resolve_draws(b) == 1);
                if (rect && !rect->empty()) CHECK(resolve_draws(a) >= 2);
            }
        }
    }
    // The bound did something: most light and view pairs resolve under half the screen.
    CHECK(smaller > 30);
}

TEST_CASE("a batch bounded by its lights' reach writes the unbounded single masks", "[reach_bound][batch]") {
    World world(reach_scene());
    for (const View& view : views(96)) {
        for (const char* plugin : {"shadowmap", "cubemap"}) {
            INFO(view.what << ", " << plugin);
            const antumbra_light_type type = std::string(plugin) == "shadowmap" ? ANTUMBRA_LIGHT_SPOT : ANTUMBRA_LIGHT_POINT;
            std::vector<antumbra_light> lights;
            for (size_t li = 0; li < world.scene().lights.size(); ++li)
                if (world.scene().lights[li].type == type) lights.push_back(world.light(li));
            Technique batched(plugin), whole(plugin);
            for (Technique* t : {&batched, &whole}) {
                t->set("resolution", 256);
                REQUIRE(antumbra_technique_set_culling(t->get(), ANTUMBRA_CULLING_OFF) == ANTUMBRA_OK);
            }
            whole.set("reach_bound", 0);
            std::vector<Frame> singles;
            for (antumbra_light l : lights) singles.push_back(render(world, whole, l, view.camera));

            // The batch into the layers of one array, over the G-buffer of the same camera (the
            // last single render left it drawn; draw it again to be sure).
            const std::vector<size_t> differ =
                batch_differs_from_singles(world, batched, lights, view.camera, singles);
            for (size_t l = 0; l < lights.size(); ++l) {
                INFO("light " << l);
                CHECK(differ[l] == 0);
            }
        }
    }
}
