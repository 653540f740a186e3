// The models every exact technique is held to (tests/volumes' list), rendered by the hybrid:
// at most 0.05% misclassified with every counting mode, nothing misclassified where the map
// decided, and most of the frame left to the map (a cube map for the point lights). The
// point lights of that list get the same models lit by a directional light as well.
#include <catch2/catch.hpp>

#include "hybrid_frames.hpp"
#include "scenes.hpp"

using namespace hybrid_test;
using antumbra::host::Camera;

namespace {
constexpr int kWidth = 160, kHeight = 128;

void check_model(antumbra::host::Scene scene, const std::string& name) {
    SceneUnderTest sut(std::move(scene), kWidth, kHeight, {}, hybrid_plugin_path());
    const Camera camera = framing_camera(sut.scene(), kWidth, kHeight);
    const Frame first = sut.render(camera);
    REQUIRE(first.status == ANTUMBRA_OK);
    const antumbra_light_desc& light = sut.scene().lights[0];
    const ReferenceImage reference(sut.scene(), camera, light, first);
    for (int counting : {kZPass, kZFail, kAutomatic}) {
        RenderOptions o;
        o.counting = counting;
        const HybridFrame f = render_hybrid(sut, camera, o);
        check_hybrid(reference, f,
                     name + " (" + antumbra::host::light_type_name(light.type) + ") | " + counting_name(counting),
                     uint64_t(kWidth * kHeight / 5));
        // The map decides most of the frame, for every light type.
        CHECK(f.unsure_fraction < 0.5);
    }
}
}  // namespace

TEST_CASE("models: the hybrid matches the reference", "[models]") {
    for (NamedScene& model : exactness_models()) check_model(std::move(model.scene), model.name);
}

TEST_CASE("models lit by point lights, lit by a directional light instead", "[models]") {
    check_model(model_on_ground("bunny_closed_144k/bunny_closed_144k.glb", ANTUMBRA_LIGHT_DIRECTIONAL), "bunny");
    check_model(model_on_ground("simple/cube_no_bottom.glb", ANTUMBRA_LIGHT_DIRECTIONAL), "cube_no_bottom");
    check_model(model_on_ground("spot/spot.glb", ANTUMBRA_LIGHT_DIRECTIONAL), "spot");
}
