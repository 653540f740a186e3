// What the stencil holds after the volumes are counted, checked against the CPU oracle's
// exact count on every compared pixel: the count itself (not only zero / not zero), for
// both constructions and every counting mode, on closed, open and non-manifold casters,
// mirrored instances, partial stencil grants and every light type.
#include <catch2/catch.hpp>

#include "cpu_visibility.hpp"
#include "harness.hpp"
#include "scenes.hpp"

#include "host/default_scene.hpp"
#include "host/gltf_loader.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cstdlib>

using namespace volumes_test;
using antumbra::host::Camera;
using antumbra::host::Scene;

namespace {

constexpr int kSize = 128;

void dump(const std::string& name, const std::vector<PixelTruth>& truth, const Frame& f) {
    if (const char* dir = std::getenv("VOLUMES_TEST_IMAGES"); dir && *dir)
        write_comparison_png(std::string(dir) + "/" + name + ".png", truth, f);
}

struct Variant {
    int construction, counting;
};
const Variant kAllVariants[] = {{kPerTriangle, kZPass}, {kPerTriangle, kZFail}, {kPerTriangle, kAutomatic},
                                {kSilhouette, kZPass},  {kSilhouette, kZFail},  {kSilhouette, kAutomatic}};

// A scene with an open box (cube_no_bottom), suzanne (boundary and a non-manifold edge), a
// closed box with degenerate triangles, an inconsistently wound box, three fins on one edge
// and a mirrored closed box: every kind of mesh the multiplicities have to get right.
Scene mixed_scene(const antumbra_light_desc& light) {
    Scene s = blocks_scene();
    s.name = "mixed";
    s.lights = {light};
    Scene open_box;
    antumbra::host::load_gltf(antumbra::host::asset_path("simple/cube_no_bottom.glb"), open_box);
    const uint32_t cube = s.add_mesh(open_box.meshes.at(0));
    const antumbra::host::Bounds cb = open_box.bounds();
    const double cube_scale = 0.35 / cb.radius();
    s.add_instance(cube, glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(0.2, 0.9, 1.2)), glm::dvec3(cube_scale)),
                   glm::vec3(0.6f), "open box");
    Scene monkey;
    antumbra::host::load_gltf(antumbra::host::asset_path("simple/suzanne.glb"), monkey);
    const uint32_t suzanne = s.add_mesh(monkey.meshes.at(0));
    const double monkey_scale = 0.45 / monkey.bounds().radius();
    s.add_instance(suzanne,
                   glm::rotate(glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(1.3, 0.8, 1.0)),
                                          glm::dvec3(monkey_scale)),
                               0.7, glm::dvec3(0, 1, 0)),
                   glm::vec3(0.6f), "suzanne");
    const uint32_t degenerate = s.add_mesh(box_with_degenerate_triangles(glm::dvec3(0.2, 0.25, 0.2)));
    s.add_instance(degenerate, glm::translate(glm::dmat4(1.0), glm::dvec3(-1.6, 0.25, -1.0)), glm::vec3(0.6f),
                   "degenerate box");
    const uint32_t flipped = s.add_mesh(box_with_one_face_flipped(glm::dvec3(0.3, 0.2, 0.25)));
    s.add_instance(flipped, glm::translate(glm::dmat4(1.0), glm::dvec3(1.5, 1.5, -0.8)), glm::vec3(0.6f),
                   "inconsistent box");
    const uint32_t fins = s.add_mesh(three_fins(0.5));
    s.add_instance(fins, glm::translate(glm::dmat4(1.0), glm::dvec3(-0.3, 1.6, 1.3)), glm::vec3(0.6f), "fins");
    // Mirrored: a negative determinant turns every winding around on screen.
    const uint32_t box = s.add_mesh(antumbra::host::make_box(glm::dvec3(0.25, 0.3, 0.2)));
    s.add_instance(box, glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(-1.4, 1.3, 1.0)), glm::dvec3(-1, 1, 1)),
                   glm::vec3(0.6f), "mirrored box");
    return s;
}

}  // namespace

TEST_CASE("the stencil holds the exact count of crossed casters", "[counting]") {
    const antumbra_light_desc lights[] = {point_light({0.4, 3.2, 0.9}), directional_light({-0.35, -1.0, -0.45}),
                                          spot_light({1.5, 3.0, 2.0}, {0.0, 0.0, 0.3}, 0.75)};
    for (const antumbra_light_desc& light : lights) {
        SceneUnderTest sut(mixed_scene(light), kSize, kSize);
        const Camera camera = camera_at({1.0, 2.8, 4.6}, {0.0, 0.5, 0.3}, kSize, kSize, 0.1, 20.0);
        Frame probe = sut.render(camera);
        const std::vector<PixelTruth> truth = cpu_visibility(sut.scene(), camera, light, probe);
        for (const Variant& v : kAllVariants) {
            INFO("light " << antumbra::host::light_type_name(light.type) << ", " << construction_name(v.construction)
                          << " " << counting_name(v.counting));
            RenderOptions o;
            o.construction = v.construction;
            o.counting = v.counting;
            const Frame f = sut.render(camera, o);
            REQUIRE(f.status == ANTUMBRA_OK);
            const Comparison c = compare(truth, f);
            dump(std::string("counts_") + antumbra::host::light_type_name(light.type) + "_" +
                     construction_name(v.construction) + "_" + counting_name(v.counting),
                 truth, f);
            INFO("compared " << c.compared << ", shadowed " << c.shadowed << ", wrong counts " << c.wrong_count
                             << ", misclassified " << c.misclassified);
            report(std::string("counts | ") + antumbra::host::light_type_name(light.type) + " | " +
                   construction_name(v.construction) + " " + counting_name(v.counting) + " | compared " +
                   std::to_string(c.compared) + " shadowed " + std::to_string(c.shadowed) + " wrong counts " +
                   std::to_string(c.wrong_count) + " misclassified " + std::to_string(c.misclassified));
            CHECK(c.compared > size_t(kSize * kSize / 4));
            CHECK(c.shadowed > c.compared / 50);
            CHECK(c.wrong_count_fraction() <= 0.0005);
            CHECK(c.misclassified_fraction() <= 0.0005);
        }
    }
}
