// The project's models against the ray-traced reference: the default scene, spot, bunny
// (144k triangles), cube_no_bottom (open), teapot (open, 3 components), plane_holes (an
// open sheet with holes) and suzanne (open, one non-manifold edge), each standing on a
// ground plane. Every variant that claims exactness misclassifies at most 0.05% of the
// compared pixels; z-pass is held to it too, the eye being outside every volume here.
#include <catch2/catch.hpp>

#include "harness.hpp"
#include "exactness.hpp"
#include "reference_check.hpp"
#include "scenes.hpp"

#include "host/default_scene.hpp"
#include "host/gltf_loader.hpp"

using namespace volumes_test;
using antumbra::host::Camera;
using antumbra::host::Scene;

namespace {

constexpr int kWidth = 160, kHeight = 128;

}  // namespace

TEST_CASE("models: every variant matches the reference", "[models]") {
    for (NamedScene& model : exactness_models()) {
        SceneUnderTest sut(std::move(model.scene), kWidth, kHeight);
        const Camera camera = framing_camera(sut.scene(), kWidth, kHeight);
        const Frame first = sut.render(camera);
        REQUIRE(first.status == ANTUMBRA_OK);
        const antumbra_light_desc& light = sut.scene().lights[0];
        const ReferenceImage reference(sut.scene(), camera, light, first);
        for (int construction : {kPerTriangle, kSilhouette}) {
            for (int counting : {kZPass, kZFail, kAutomatic}) {
                RenderOptions o;
                o.construction = construction;
                o.counting = counting;
                check_exact(reference, sut.render(camera, o),
                            std::string(model.name) + " (" + antumbra::host::light_type_name(light.type) + ") | " +
                                construction_name(construction) + " " + counting_name(counting),
                            uint64_t(kWidth * kHeight / 5));
            }
        }
    }
}

TEST_CASE("bunny at the benchmark's size and views matches the reference", "[models]") {
    // 144k triangles at 640x360 put a mesh edge within a pixel or two of most surface pixels:
    // every side quad starts on the surface there, so the two opposite quads of an interior
    // edge (per-triangle volumes) must rasterize bit for bit alike to cancel (shaders.cpp).
    Scene scene;
    antumbra::host::load_gltf(antumbra::host::asset_path("bunny_closed_144k/bunny_closed_144k.glb"), scene);
    scene.lights = {antumbra::host::directional_light_for(scene.bounds())};
    const int width = 640, height = 360;
    SceneUnderTest sut(std::move(scene), width, height);
    const std::vector<Camera> views = antumbra::host::standard_views(sut.scene().bounds(), width, height);
    for (size_t v = 0; v < 2; ++v) {
        const Frame first = sut.render(views[v]);
        const ReferenceImage reference(sut.scene(), views[v], sut.scene().lights[0], first);
        for (int construction : {kPerTriangle, kSilhouette}) {
            for (int counting : {kZFail, kAutomatic}) {
                RenderOptions o;
                o.construction = construction;
                o.counting = counting;
                check_exact(reference, sut.render(views[v], o),
                            "bunny 640x360 " + views[v].name + " | " + construction_name(construction) + " " +
                                counting_name(counting),
                            uint64_t(width * height / 8));
            }
        }
    }
}
