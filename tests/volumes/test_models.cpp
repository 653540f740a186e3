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

struct Model {
    const char* name;
    Scene scene;
};

std::vector<Model> models() {
    std::vector<Model> out;
    out.push_back({"default scene", antumbra::host::default_scene()});
    out.push_back({"spot", model_on_ground("spot/spot.glb", ANTUMBRA_LIGHT_SPOT)});
    out.push_back({"bunny", model_on_ground("bunny_closed_144k/bunny_closed_144k.glb", ANTUMBRA_LIGHT_POINT)});
    out.push_back({"cube_no_bottom", model_on_ground("simple/cube_no_bottom.glb", ANTUMBRA_LIGHT_POINT)});
    out.push_back({"teapot", model_on_ground("simple/teapot.glb", ANTUMBRA_LIGHT_DIRECTIONAL)});
    out.push_back({"plane_holes", model_on_ground("plane_holes/plane_holes.glb", ANTUMBRA_LIGHT_SPOT)});
    out.push_back({"suzanne", model_on_ground("simple/suzanne.glb", ANTUMBRA_LIGHT_DIRECTIONAL)});
    return out;
}

}  // namespace

TEST_CASE("models: every variant matches the reference", "[models]") {
    for (Model& model : models()) {
        SceneUnderTest sut(std::move(model.scene), kWidth, kHeight);
        // Framing the model rather than the whole ground, so self-shadowing fills the frame.
        antumbra::host::Bounds framed;
        for (size_t i = 1; i < sut.scene().instances.size(); ++i) {
            const auto& inst = sut.scene().instances[i];
            const auto& mesh = sut.scene().meshes[inst.mesh];
            for (size_t v = 0; v + 2 < mesh.positions.size(); v += 3)
                framed.add(glm::dvec3(inst.model * glm::dvec4(mesh.positions[v], mesh.positions[v + 1], mesh.positions[v + 2], 1.0)));
        }
        const Camera camera = antumbra::host::orbit_camera(framed, 0.5, 0.55, kWidth, kHeight, 1.4);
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
