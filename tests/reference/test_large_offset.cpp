// The reference at large world coordinates: the same scene, camera and lights moved by
// 10^5 units on every axis must give the same images. Float has 2^-24 relative precision,
// 0.008 units at 10^5, so this holds only because the scene is traced in a local frame
// around its own centre and the offsets scale with local, not world, coordinates.
//
// Tolerance. Moving the world changes the local coordinates by double rounding only
// (~1e-11), which flips a float to its neighbour in about one coordinate in 10^4; a pixel
// changes only where such a flip moves a ray across an edge. So surfaces and hard classes
// may differ in at most 0.1% of the pixels, a soft value by at most 2 of its samples. The
// float ray itself moves by about 1e-7 of the scene's size, and the hit point with it:
// positions may differ (beyond the offset) by 1e-5 units, depth by 1e-8, a sixth of a
// 24-bit depth buffer's step.
#include <cmath>
#include <vector>

#include <catch2/catch.hpp>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

#include "test_scenes.hpp"

using namespace antumbra::reference;
using namespace antumbra::reference::testing;

namespace {

constexpr int kWidth = 96;
constexpr int kHeight = 72;
constexpr int kSoftSamples = 64;

struct World {
    Scene scene;
    Camera camera;
    std::vector<antumbra_light_desc> lights;
};

// A floor with a box standing on it (contact shadows), a sphere, and a plate 0.02 above
// the floor (a thin gap), seen obliquely, lit by one light of each kind, all moved by
// `offset`.
World make_world(const glm::dvec3& offset) {
    World w;
    w.scene.meshes.push_back(horizontal_rect(-10.0, 10.0, -10.0, 10.0));
    w.scene.meshes.push_back(box({-1.0, 0.0, -1.0}, {1.0, 1.5, 1.0}));
    w.scene.meshes.push_back(uv_sphere({3.0, 1.0, 2.0}, 1.0, 24, 48));
    w.scene.meshes.push_back(horizontal_rect(-6.0, -3.0, -2.0, 2.0, 0.02));
    const glm::dmat4 move = glm::translate(glm::dmat4(1.0), offset);
    for (uint32_t m = 0; m < 4; ++m) w.scene.instances.push_back({m, move, 0});
    w.camera.view = glm::lookAt(glm::dvec3(8.0, 7.0, 12.0) + offset, offset, glm::dvec3(0.0, 1.0, 0.0));
    w.camera.projection = glm::perspective(0.9, double(kWidth) / kHeight, 0.1, 100.0);
    w.camera.width = kWidth;
    w.camera.height = kHeight;
    w.lights.push_back(directional_light({0.4, -1.0, 0.3}));
    w.lights.push_back(point_light(glm::dvec3(2.0, 6.0, -3.0) + offset));
    w.lights.push_back(spot_light(glm::dvec3(-4.0, 5.0, 0.0) + offset, {0.6, -1.0, 0.0}, 0.6));
    w.lights.push_back(rect_light(glm::dvec3(0.0, 6.0, 0.0) + offset, {0.0, -1.0, 0.0}, glm::dvec3(0.0), 2.0, 2.0));
    w.lights.push_back(disc_light(glm::dvec3(-2.0, 4.0, 1.0) + offset, {0.3, -1.0, 0.0}, 1.0));
    w.lights.push_back(sphere_light(glm::dvec3(1.0, 4.0, 3.0) + offset, 0.7));
    return w;
}

Settings offset_settings() {
    Settings settings = test_settings();
    settings.area_samples = kSoftSamples;
    settings.ao_samples = kSoftSamples;
    settings.ao_radius = 1.5;
    return settings;
}

template <typename T>
int count_differences(const std::vector<T>& a, const std::vector<T>& b) {
    int differences = 0;
    for (size_t i = 0; i < a.size(); ++i) differences += !(a[i] == b[i]);
    return differences;
}

void check_same_visibility(const VisibilityImage& near_origin, const VisibilityImage& far_away, bool fractional) {
    const int allowed = int(near_origin.value.size() / 1000);
    CHECK(count_differences(near_origin.pixel_class, far_away.pixel_class) <= allowed);
    int class_flips = 0;
    float worst = 0.0f;
    for (size_t i = 0; i < near_origin.value.size(); ++i) {
        class_flips += (near_origin.value[i] < 0.5f) != (far_away.value[i] < 0.5f);
        worst = std::max(worst, std::fabs(near_origin.value[i] - far_away.value[i]));
    }
    INFO("pixels whose lit/shadowed class differs: " << class_flips << ", largest difference " << worst);
    if (fractional) {
        CHECK(worst <= 2.0f / kSoftSamples + 1e-6f);
    } else {
        CHECK(class_flips <= allowed);
    }
}

}  // namespace

TEST_CASE("a scene moved by 10^5 units gives the same reference images", "[reference][offset]") {
    const World near_origin = make_world(glm::dvec3(0.0));
    const World far_away = make_world(glm::dvec3(1e5, 1e5, 1e5));
    Tracer near_tracer(near_origin.scene);
    Tracer far_tracer(far_away.scene);
    const Settings settings = offset_settings();

    const SurfaceImage a = near_tracer.surfaces(near_origin.camera, settings);
    const SurfaceImage b = far_tracer.surfaces(far_away.camera, settings);
    const int allowed = kWidth * kHeight / 1000;
    CHECK(count_differences(a.instance, b.instance) <= allowed);
    CHECK(count_differences(a.triangle, b.triangle) <= allowed);
    double worst_depth = 0.0, worst_position = 0.0;
    for (size_t i = 0; i < a.depth.size(); ++i) {
        if (a.instance[i] != b.instance[i] || !a.covered(i)) continue;
        worst_depth = std::max(worst_depth, std::fabs(a.depth[i] - b.depth[i]));
        worst_position = std::max(worst_position, glm::length(b.position[i] - glm::dvec3(1e5) - a.position[i]));
    }
    CHECK(worst_depth <= 1e-8);
    CHECK(worst_position <= 1e-5);

    for (size_t l = 0; l < near_origin.lights.size(); ++l) {
        INFO("light " << l << " of type " << near_origin.lights[l].type);
        const VisibilityImage va = near_tracer.visibility(a, near_origin.lights[l], settings);
        const VisibilityImage vb = far_tracer.visibility(b, far_away.lights[l], settings);
        // The scene must actually cast shadows for the comparison to mean anything.
        int lit = 0, shadowed = 0;
        for (size_t i = 0; i < va.value.size(); ++i) {
            if (va.pixel_class[i] != PixelClass::front_facing) continue;
            lit += va.value[i] == 1.0f;
            shadowed += va.value[i] == 0.0f;
        }
        CHECK(lit > 500);
        CHECK(shadowed > 50);
        check_same_visibility(va, vb, near_origin.lights[l].type >= ANTUMBRA_LIGHT_AREA_RECT);
    }

    const VisibilityImage ao_a = near_tracer.ambient_occlusion(a, settings);
    const VisibilityImage ao_b = far_tracer.ambient_occlusion(b, settings);
    check_same_visibility(ao_a, ao_b, true);
}
