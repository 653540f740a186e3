// Meshes, cameras and lights the reference tests are built from. Each mesh is made with
// its geometry known exactly, so the tests can compute their answers in closed form.
#ifndef ANTUMBRA_TESTS_REFERENCE_TEST_SCENES_HPP
#define ANTUMBRA_TESTS_REFERENCE_TEST_SCENES_HPP

#include <filesystem>
#include <limits>
#include <string>

#include <glm/vec3.hpp>

#include "reference/reference.hpp"

#include "light_desc.hpp"

namespace antumbra::reference::testing {

// The rectangle [x0, x1] x [z0, z1] of the plane y = height, two triangles.
Mesh horizontal_rect(double x0, double x1, double z0, double z1, double height = 0.0);
// The rectangle [y0, y1] x [z0, z1] of the plane x = at.
Mesh wall_x(double at, double y0, double y1, double z0, double z1);
// The rectangle [x0, x1] x [y0, y1] of the plane z = at.
Mesh wall_z(double at, double x0, double x1, double y0, double y1);
// A regular polygon of `segments` sides inscribed in the circle of `radius` about
// centre, in the plane y = centre.y.
Mesh horizontal_disc(const glm::dvec3& centre, double radius, int segments);
// A latitude/longitude sphere with its vertices on the sphere: a convex polytope
// inscribed in it.
Mesh uv_sphere(const glm::dvec3& centre, double radius, int rings, int segments);
// The largest ball about `centre` inside a convex mesh: the least distance from the
// centre to the plane of any non-degenerate triangle.
double inner_radius(const Mesh& convex_mesh, const glm::dvec3& centre);
// An axis-aligned box.
Mesh box(const glm::dvec3& low, const glm::dvec3& high);

// An orthographic camera looking straight down (-y) at the square of half size `half`
// about (cx, cz), from height `eye_height`; image x grows with world x, image y (rows
// upwards) with world -z.
Camera top_down_camera(double cx, double cz, double half, int size, double eye_height = 50.0);
// The world point a top-down camera's pixel centre sees on the plane y = 0.
glm::dvec3 top_down_pixel_point(double cx, double cz, double half, int size, int x, int y);

// Unlike test_support's, these two take the direction as given (not normalized): the
// reference's own handling of it is under test.
antumbra_light_desc directional_light(const glm::dvec3& travel_direction);
antumbra_light_desc spot_light(const glm::dvec3& position, const glm::dvec3& axis, double half_angle);
using test_support::point_light;
antumbra_light_desc rect_light(const glm::dvec3& centre, const glm::dvec3& facing, const glm::dvec3& up,
                               double width, double height);
antumbra_light_desc disc_light(const glm::dvec3& centre, const glm::dvec3& facing, double radius);
antumbra_light_desc sphere_light(const glm::dvec3& centre, double radius);

// A reference image small enough to count by hand, 4 x 2 (row 0 at the bottom), shared
// by the metric and error-image tests:
//   0 background        1 lit   2 shadowed   3 shadowed
//   4 back-facing (0)   5 lit   6 lit        7 shadowed
// Row 0 is instance 0 (triangles 0..2 after the background pixel), row 1 instance 1
// (triangles 0..3).
VisibilityImage eight_pixel_reference();

inline const float kNaN = std::numeric_limits<float>::quiet_NaN();

// Quiet, two-threaded settings: the tests share a small machine.
Settings test_settings();

// A fresh directory under the system's temporary directory, removed with the object.
class TemporaryDirectory {
public:
    TemporaryDirectory();
    ~TemporaryDirectory();
    TemporaryDirectory(const TemporaryDirectory&) = delete;
    TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

}  // namespace antumbra::reference::testing

#endif
