// The hard cases of tests/volumes (eye inside a volume, near plane cutting one, a caster
// beyond the far plane, 10^4 units out, light inside a closed room, grazing light,
// reversed-Z with an infinite far plane, orthographic camera, ...) rendered by the hybrid:
// exact, and nothing misclassified where the map decided.
#include <catch2/catch.hpp>

#include "hard_cases.hpp"
#include "hybrid_frames.hpp"
#include "scenes.hpp"

#include <glm/gtc/matrix_transform.hpp>

using namespace hybrid_test;

namespace {

constexpr int kSize = 128;

void check_case(const HardCase& hc, const std::string& label, uint64_t min_compared,
                std::vector<std::pair<std::string, double>> params = {}) {
    SceneUnderTest sut(hc.scene, kSize, kSize, gbuffer_options_for(hc), hybrid_plugin_path());
    const Frame first = sut.render(hc.camera);
    REQUIRE(first.status == ANTUMBRA_OK);
    const ReferenceImage reference(sut.scene(), hc.camera, sut.scene().lights[0], first);
    for (int counting : {kZFail, kAutomatic}) {
        RenderOptions o;
        o.counting = counting;
        o.params = params;
        check_hybrid(reference, render_hybrid(sut, hc.camera, o), label + " | " + counting_name(counting), min_compared);
    }
}

}  // namespace

TEST_CASE("hard cases: the hybrid matches the reference", "[hard]") {
    for (const HardCase& hc : hard_cases(kSize, kSize)) check_case(hc, hc.name, uint64_t(kSize * kSize / 8));
}

TEST_CASE("hard cases lit by point lights, lit by a spot at the same place", "[hard]") {
    // The 2D map's perspective path on the same geometry as the cube's: a wide spot at the
    // point light's position, aimed at the scene's centre.
    for (HardCase& hc : hard_cases(kSize, kSize)) {
        if (hc.scene.lights[0].type != ANTUMBRA_LIGHT_POINT) continue;
        const antumbra_light_desc& point = hc.scene.lights[0];
        const glm::dvec3 position(point.position[0], point.position[1], point.position[2]);
        hc.scene.lights = {spot_light(position, hc.scene.bounds().center(), 1.1)};
        check_case(hc, hc.name + " (spot)", uint64_t(kSize * kSize / 16));
    }
}

TEST_CASE("hard cases lit by other lights, lit by a point light instead", "[hard]") {
    // Every hard case under the cube map too: a directional light becomes a point light 6
    // scene radii back along its direction (the grazing wall stays grazed, at 3-4 degrees),
    // a spot the point light at its position.
    for (HardCase& hc : hard_cases(kSize, kSize)) {
        const antumbra_light_desc& light = hc.scene.lights[0];
        if (light.type == ANTUMBRA_LIGHT_POINT) continue;
        glm::dvec3 position(light.position[0], light.position[1], light.position[2]);
        if (light.type == ANTUMBRA_LIGHT_DIRECTIONAL) {
            const glm::dvec3 d = glm::normalize(glm::dvec3(light.direction[0], light.direction[1], light.direction[2]));
            const auto bounds = hc.scene.bounds();
            position = bounds.center() - d * (6.0 * bounds.radius());
        }
        hc.scene.lights = {point_light(position)};
        check_case(hc, hc.name + " (point)", uint64_t(kSize * kSize / 16));
    }
}

TEST_CASE("a point light's shadows across cube-face seams and through the cube's corners", "[hard][seams]") {
    // A point light 1.5 above a ground: its -y face covers |x|, |z| < 1.5 there, so the seams
    // run along x = +-1.5 and z = +-1.5 and the cube's corners stand over (+-1.5, +-1.5).
    // Thin posts throw shadows radially outward across the seams (one along each axis)
    // and through a corner (on the diagonal), a box straddles a seam, and the light sits
    // exactly on the seam directions of a second cube (the post at the light's height).
    // A coarse map (256 texels per face) makes the border bands wide on screen.
    HardCase hc;
    hc.name = "point light: shadows across seams and corners";
    antumbra::host::Scene& s = hc.scene;
    using antumbra::host::make_box;
    auto at = [](const glm::dvec3& p) { return glm::translate(glm::dmat4(1.0), p); };
    s.add_instance(s.add_mesh(antumbra::host::make_plane(4.0, 8)), glm::dmat4(1.0), glm::vec3(0.8f), "ground");
    const uint32_t post = s.add_mesh(make_box({0.04, 0.5, 0.04}));
    s.add_instance(post, at({0.9, 0.5, 0.0}), glm::vec3(0.7f), "post +x");
    s.add_instance(post, at({0.0, 0.5, -0.9}), glm::vec3(0.7f), "post -z");
    s.add_instance(post, at({0.7, 0.5, 0.7}), glm::vec3(0.7f), "post on the diagonal");
    s.add_instance(post, at({-0.8, 0.5, 0.75}), glm::vec3(0.7f), "post near the diagonal");
    s.add_instance(s.add_mesh(make_box({0.2, 0.15, 0.3})), at({-1.5, 0.15, -0.4}), glm::vec3(0.7f), "box on a seam");
    // A wire a quarter of a texel thick in the coarse map (the depth map catches it only
    // here and there), its shadow crossing the seam x = 1.5: only the faces' edge maps make
    // its shadow unsure. Without them, 3 pixels of it are missed outside the unsure mask.
    s.add_instance(s.add_mesh(make_box({0.8, 0.0005, 0.0005})), at({0.6, 1.0, -0.45}), glm::vec3(0.7f), "wire");
    s.lights = {point_light({0.0, 1.5, 0.0})};
    hc.camera = camera_at({0.5, 4.5, 4.0}, {0.0, 0.0, 0.2}, kSize, kSize, 0.1, 30.0);
    for (double resolution : {256.0, 1024.0})
        check_case(hc, hc.name + " | resolution " + std::to_string(int(resolution)), uint64_t(kSize * kSize / 4),
                   {{"resolution", resolution}});

}
