// The reference's primary rays: pixel centres, row 0 at the bottom, window depth exactly
// as GL writes it for each projection and depth range, near and far planes respected,
// and instance and triangle ids as an id pass would rasterize them.
#include <cmath>
#include <limits>

#include <catch2/catch.hpp>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>

#include "test_scenes.hpp"

using namespace antumbra::reference;
using namespace antumbra::reference::testing;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A wall facing the camera, which sits at the origin looking down -z.
Scene wall_at_distance(double distance) {
    Scene scene;
    scene.meshes.push_back(wall_z(-distance, -1000.0, 1000.0, -1000.0, 1000.0));
    scene.instances.push_back({0, glm::dmat4(1.0), 0});
    return scene;
}

Camera perspective_camera(const glm::dmat4& projection, int width, int height, uint32_t depth_range) {
    Camera camera;
    camera.view = glm::dmat4(1.0);
    camera.projection = projection;
    camera.width = width;
    camera.height = height;
    camera.depth_range = depth_range;
    return camera;
}

// Every pixel of a camera at the origin, looking down -z through a symmetric frustum of
// vertical half-angle atan(tan_half) and the given aspect, must see the wall at the point
// the pixel centre's NDC names, with the expected window depth. The positions come from
// Embree's float barycentrics over a 2000-unit triangle: 1e-6 of that is the tolerance.
void check_wall_pixels(Tracer& tracer, const Camera& camera, double distance, double tan_half, double aspect,
                       double expected_depth) {
    const SurfaceImage image = tracer.surfaces(camera, test_settings());
    for (int y = 0; y < camera.height; ++y) {
        for (int x = 0; x < camera.width; ++x) {
            const size_t pixel = size_t(y) * camera.width + x;
            INFO("pixel " << x << ", " << y);
            REQUIRE(image.instance[pixel] == 0);
            const double ndc_x = 2.0 * (x + 0.5) / camera.width - 1.0;
            const double ndc_y = 2.0 * (y + 0.5) / camera.height - 1.0;
            CHECK(image.position[pixel].x == Approx(ndc_x * distance * tan_half * aspect).margin(2e-3));
            CHECK(image.position[pixel].y == Approx(ndc_y * distance * tan_half).margin(2e-3));
            CHECK(image.position[pixel].z == Approx(-distance).margin(1e-9));
            CHECK(image.depth[pixel] == Approx(expected_depth).margin(1e-12));
            CHECK(image.normal[pixel].z == Approx(1.0).margin(1e-12));
        }
    }
}

}  // namespace

TEST_CASE("perspective with a finite far plane: pixel centres and GL window depth", "[reference][camera]") {
    const double distance = 10.0, n = 0.5, f = 100.0, fovy = 60.0 * kPi / 180.0, aspect = 2.0;
    Tracer tracer(wall_at_distance(distance));
    const Camera camera =
        perspective_camera(glm::perspective(fovy, aspect, n, f), 16, 8, ANTUMBRA_DEPTH_NEGATIVE_ONE_TO_ONE);
    // glm::perspective: z_ndc = (f + n) / (f - n) - 2 f n / ((f - n) d) at eye distance d.
    const double ndc = (f + n) / (f - n) - 2.0 * f * n / ((f - n) * distance);
    check_wall_pixels(tracer, camera, distance, std::tan(fovy / 2), aspect, 0.5 * ndc + 0.5);
    // Row 0 is the bottom row and x grows to the right.
    const SurfaceImage image = tracer.surfaces(camera, test_settings());
    CHECK(image.position[0].x < 0.0);
    CHECK(image.position[0].y < 0.0);
    CHECK(image.position[image.position.size() - 1].x > 0.0);
    CHECK(image.position[image.position.size() - 1].y > 0.0);
}

TEST_CASE("perspective with an infinite far plane is recognised and looks forward", "[reference][camera]") {
    const double distance = 25.0, n = 0.1, fovy = 45.0 * kPi / 180.0, aspect = 1.0;
    Tracer tracer(wall_at_distance(distance));
    const Camera camera =
        perspective_camera(glm::infinitePerspective(fovy, aspect, n), 8, 8, ANTUMBRA_DEPTH_NEGATIVE_ONE_TO_ONE);
    // P[2][2] = -1, P[3][2] = -2n: z_ndc = 1 - 2n / d.
    check_wall_pixels(tracer, camera, distance, std::tan(fovy / 2), aspect, 0.5 * (1.0 - 2.0 * n / distance) + 0.5);
}

TEST_CASE("reversed infinite perspective with zero-to-one depth", "[reference][camera]") {
    const double distance = 7.0, n = 0.25, fovy = 70.0 * kPi / 180.0, aspect = 1.5;
    const double focal = 1.0 / std::tan(fovy / 2);
    glm::dmat4 reversed(0.0);
    reversed[0][0] = focal / aspect;
    reversed[1][1] = focal;
    reversed[2][3] = -1.0;
    reversed[3][2] = n;  // z_clip = n, w_clip = d: depth = n / d, 1 at the near plane, 0 at infinity
    Tracer tracer(wall_at_distance(distance));
    const Camera camera = perspective_camera(reversed, 12, 8, ANTUMBRA_DEPTH_ZERO_TO_ONE);
    check_wall_pixels(tracer, camera, distance, 1.0 / focal, aspect, n / distance);

    // Nothing drawn looks like what a reversed-depth host clears to: 0.
    Tracer empty_view(wall_at_distance(-5.0));  // behind the camera
    const SurfaceImage background = empty_view.surfaces(camera, test_settings());
    CHECK(background.instance[0] == kNoInstance);
    CHECK(background.triangle[0] == kNoTriangle);
    CHECK(background.depth[0] == 0.0);
}

TEST_CASE("orthographic projection in both depth ranges", "[reference][camera]") {
    const double distance = 30.0, n = 2.0, f = 50.0;
    Tracer tracer(wall_at_distance(distance));
    // Both glm::ortho (GL, -1..1) and orthoRH_ZO put window depth at (d - n) / (f - n).
    for (uint32_t range : {uint32_t(ANTUMBRA_DEPTH_NEGATIVE_ONE_TO_ONE), uint32_t(ANTUMBRA_DEPTH_ZERO_TO_ONE)}) {
        const glm::dmat4 projection = range == ANTUMBRA_DEPTH_ZERO_TO_ONE ? glm::orthoRH_ZO(-4.0, 4.0, -2.0, 2.0, n, f)
                                                                          : glm::ortho(-4.0, 4.0, -2.0, 2.0, n, f);
        const SurfaceImage image = tracer.surfaces(perspective_camera(projection, 16, 8, range), test_settings());
        for (int y = 0; y < 8; ++y) {
            for (int x = 0; x < 16; ++x) {
                const size_t pixel = size_t(y) * 16 + x;
                REQUIRE(image.instance[pixel] == 0);
                CHECK(image.position[pixel].x == Approx(-4.0 + (x + 0.5) * 0.5).margin(2e-3));
                CHECK(image.position[pixel].y == Approx(-2.0 + (y + 0.5) * 0.5).margin(2e-3));
                CHECK(image.depth[pixel] == Approx((distance - n) / (f - n)).margin(1e-12));
            }
        }
    }
}

TEST_CASE("geometry before the near plane and beyond a finite far plane is not seen", "[reference][camera]") {
    Scene scene;
    scene.meshes.push_back(wall_z(-0.5, -10.0, 10.0, -10.0, 10.0));   // before the near plane (1)
    scene.meshes.push_back(wall_z(-10.0, -10.0, 10.0, -10.0, 10.0));  // inside
    scene.instances.push_back({0, glm::dmat4(1.0), 0});
    scene.instances.push_back({1, glm::dmat4(1.0), 0});
    Tracer tracer(scene);
    const Camera inside = perspective_camera(glm::perspective(1.0, 1.0, 1.0, 20.0), 4, 4, ANTUMBRA_DEPTH_NEGATIVE_ONE_TO_ONE);
    const SurfaceImage seen = tracer.surfaces(inside, test_settings());
    for (int32_t id : seen.instance) CHECK(id == 1);

    const Camera short_far = perspective_camera(glm::perspective(1.0, 1.0, 1.0, 8.0), 4, 4, ANTUMBRA_DEPTH_NEGATIVE_ONE_TO_ONE);
    const SurfaceImage clipped = tracer.surfaces(short_far, test_settings());
    for (size_t pixel = 0; pixel < clipped.instance.size(); ++pixel) {
        CHECK(clipped.instance[pixel] == kNoInstance);
        CHECK(clipped.depth[pixel] == 1.0);
    }
}

TEST_CASE("instance and triangle ids, NO_CAST seen, HIDDEN ignored, normals face the camera", "[reference][camera]") {
    Scene scene;
    // Triangle 0 is the half below the diagonal from (-1,-1) to (1,1), triangle 1 above it.
    Mesh quad;
    quad.positions = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
    quad.indices = {0, 1, 2, 0, 2, 3};
    scene.meshes.push_back(quad);
    scene.instances.push_back({0, glm::translate(glm::dmat4(1.0), glm::dvec3(-1.5, 0.0, -5.0)), 0});
    // Mirrored, so its winding turns away from the camera and its x is reversed.
    scene.instances.push_back({0,
                               glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(1.5, 0.0, -5.0)),
                                          glm::dvec3(-1.0, 1.0, 1.0)),
                               ANTUMBRA_INSTANCE_NO_CAST});
    // In front of everything, but hidden.
    scene.instances.push_back({0, glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, 0.0, -1.0)), glm::dvec3(10.0)),
                               ANTUMBRA_INSTANCE_HIDDEN});
    Tracer tracer(scene);
    const int width = 60, height = 30;
    const Camera camera =
        perspective_camera(glm::ortho(-3.0, 3.0, -1.5, 1.5, 0.1, 100.0), width, height, ANTUMBRA_DEPTH_NEGATIVE_ONE_TO_ONE);
    const SurfaceImage image = tracer.surfaces(camera, test_settings());
    auto pixel_at = [&](double wx, double wy) {
        const int x = int(std::floor((wx + 3.0) / 6.0 * width));
        const int y = int(std::floor((wy + 1.5) / 3.0 * height));
        return size_t(y) * width + x;
    };
    CHECK(image.instance[pixel_at(-1.5 + 0.5, -0.3)] == 0);
    CHECK(image.triangle[pixel_at(-1.5 + 0.5, -0.3)] == 0);
    CHECK(image.instance[pixel_at(-1.5 - 0.5, 0.3)] == 0);
    CHECK(image.triangle[pixel_at(-1.5 - 0.5, 0.3)] == 1);
    // Mirrored: world x of +0.6 is local x of -0.6, above the diagonal for y = -0.3.
    CHECK(image.instance[pixel_at(1.5 + 0.6, -0.3)] == 1);
    CHECK(image.triangle[pixel_at(1.5 + 0.6, -0.3)] == 1);
    CHECK(image.triangle[pixel_at(1.5 - 0.6, 0.3)] == 0);
    CHECK(image.instance[pixel_at(0.0, 0.0)] == kNoInstance);
    CHECK(image.triangle[pixel_at(0.0, 0.0)] == kNoTriangle);
    for (size_t pixel = 0; pixel < image.instance.size(); ++pixel) {
        if (!image.covered(pixel)) continue;
        CHECK(image.normal[pixel].z == 1.0);
    }
}

TEST_CASE("invalid cameras are refused", "[reference][camera]") {
    Tracer tracer(wall_at_distance(5.0));
    Camera camera = perspective_camera(glm::perspective(1.0, 1.0, 0.1, 10.0), 4, 4, ANTUMBRA_DEPTH_NEGATIVE_ONE_TO_ONE);
    Camera nan_view = camera;
    nan_view.view[3][0] = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_AS(tracer.surfaces(nan_view, test_settings()), std::invalid_argument);
    Camera singular = camera;
    singular.projection = glm::dmat4(0.0);
    CHECK_THROWS_AS(tracer.surfaces(singular, test_settings()), std::invalid_argument);
    Camera empty = camera;
    empty.width = 0;
    CHECK_THROWS_AS(tracer.surfaces(empty, test_settings()), std::invalid_argument);
    Camera bad_range = camera;
    bad_range.depth_range = 7;
    CHECK_THROWS_AS(tracer.surfaces(bad_range, test_settings()), std::invalid_argument);
}
