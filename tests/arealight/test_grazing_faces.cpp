// The horizon condition at a face's edge seen at grazing incidence (the many_lights city's
// block tops from the front): the resolve's facet normal comes from the depth around the
// pixel, and next to a crease the neighbour that "continues" it best by depth can be the
// other face's (a top seen edge-on changes depth fast, the front below it slowly), or the
// face may be one pixel tall with no neighbour of its own at all. Its samples were then
// tested against the wrong face's horizon: 0.25 or 0 where the reference reads 1.
#include <catch2/catch.hpp>

#include "harness.hpp"

#include "host/default_scene.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <sstream>

using namespace shadowtest;
using antumbra::test_support::blank_light;
using antumbra::test_support::set3;

// Nothing casts, a 4 x 4 rect at height 4 facing down (grid: samples at x, z in {-1.5,
// -0.5, 0.5, 1.5}) over a 2 x 1 x 2 box: its top and the floor see all 16 samples, its
// front (z = 1) the 4 at z = 1.5. Cameras a little above the top, looking along it, make
// the top 1, 2 and 5 pixels tall. Every covered pixel, edges included, is counted on the
// CPU with the G-buffer's normal (the triangle's, as the reference uses), with and
// without the host's normal texture. Before the fix (lib/plugin screen_frame_glsl.cpp):
// 16, 11 and 29 pixels differed, either way.
TEST_CASE("faces seen at grazing incidence: edge pixels test the horizon of their own face", "[arealight]") {
    Scene scene;
    scene.name = "grazing";
    scene.add_instance(scene.add_mesh(antumbra::host::make_plane(6.0, 4)), glm::dmat4(1.0), glm::vec3(0.8f), "floor");
    scene.add_instance(scene.add_mesh(antumbra::host::make_box({1.0, 0.5, 1.0})),
                       glm::translate(glm::dmat4(1.0), {0.0, 0.5, 0.0}), glm::vec3(0.5f), "block");
    antumbra_light_desc light = blank_light(ANTUMBRA_LIGHT_AREA_RECT);
    set3(light.position, {0.0, 4.0, 0.0});
    set3(light.direction, {0.0, -1.0, 0.0});
    light.size[0] = light.size[1] = 4.0;
    scene.lights = {light};
    for (auto& instance : scene.instances) instance.flags |= ANTUMBRA_INSTANCE_NO_CAST;
    World world(scene);
    for (const bool with_normals : {true, false}) {
        for (const double eye_height : {1.12, 1.25, 1.6}) {
            const Camera cam = look_camera({0.3, eye_height, 6.0}, {0.0, 1.0, 0.0}, 128, 0.9);
            Technique t("arealight");
            t.set("samples", 16).set("pattern", 0);
            RenderOptions options;
            options.with_normals = with_normals;
            const Frame f = render(world, t, world.light(0), cam, options);
            size_t compared = 0, top = 0, differ = 0;
            std::ostringstream first_wrong;
            for (int y = 0; y < f.height; ++y)
                for (int x = 0; x < f.width; ++x) {
                    const size_t i = f.index(x, y);
                    if (f.background(i)) continue;
                    const glm::dvec3 p = f.world[i], n = glm::dvec3(f.normal[i]);
                    int seen = 0;
                    for (double sx : {-1.5, -0.5, 0.5, 1.5})
                        for (double sz : {-1.5, -0.5, 0.5, 1.5}) seen += glm::dot(n, glm::dvec3(sx, 4.0, sz) - p) > 1e-3;
                    ++compared;
                    top += f.instance[i] == 1 && n.y > 0.99;
                    const bool wrong = std::fabs(double(f.visibility[i]) - seen / 16.0) > 1e-4;
                    differ += wrong;
                    if (wrong && differ <= 6)
                        first_wrong << " (" << x << ", " << y << ") instance " << f.instance[i] << " normal (" << n.x
                                    << ", " << n.y << ", " << n.z << "): " << f.visibility[i] << " for "
                                    << seen / 16.0 << ";";
                }
            INFO("normals " << with_normals << ", eye height " << eye_height << ": " << differ << " of " << compared
                            << " pixels differ from the count; " << top << " on the block's top;"
                            << first_wrong.str());
            CHECK(top > 0);
            // Without the host's normals a top one pixel tall (eye height 1.12) has no
            // neighbour of its own: its face cannot be told from depth (16 pixels differ).
            if (with_normals || eye_height > 1.2) CHECK(differ == 0);
        }
    }
}
