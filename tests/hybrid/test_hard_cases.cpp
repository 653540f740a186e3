// The hard cases of tests/volumes (eye inside a volume, near plane cutting one, a caster
// beyond the far plane, 10^4 units out, light inside a closed room, grazing light,
// reversed-Z with an infinite far plane, orthographic camera, ...) rendered by the hybrid:
// exact, and nothing misclassified where the map decided.
#include <catch2/catch.hpp>

#include "hard_cases.hpp"
#include "hybrid_frames.hpp"
#include "scenes.hpp"

using namespace hybrid_test;

namespace {

constexpr int kSize = 128;

void check_case(const HardCase& hc, const std::string& label, uint64_t min_compared) {
    SceneUnderTest sut(hc.scene, kSize, kSize, gbuffer_options_for(hc), hybrid_plugin_path());
    const Frame first = sut.render(hc.camera);
    REQUIRE(first.status == ANTUMBRA_OK);
    const ReferenceImage reference(sut.scene(), hc.camera, sut.scene().lights[0], first);
    for (int counting : {kZFail, kAutomatic}) {
        RenderOptions o;
        o.counting = counting;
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
