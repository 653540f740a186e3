// The scenes the volumes tests render: small procedural ones whose shadows are easy to
// reason about, the project's models standing on a ground plane, and the hard cases.
#pragma once

#include "host/camera.hpp"
#include "host/scene.hpp"

#include "light_desc.hpp"

#include <string>
#include <vector>

namespace volumes_test {

using antumbra::test_support::directional_light;
using antumbra::test_support::point_light;
using antumbra::test_support::spot_light;

// A ground plane, a box standing on it and a sphere floating above it; one point light.
antumbra::host::Scene blocks_scene();

// A model (assets/models/<relative>) scaled to a radius of 1, standing on a ground plane
// centred under it, lit from the side by a light of the given type.
antumbra::host::Scene model_on_ground(const std::string& relative, antumbra_light_type light);

// Meshes with the topology the multiplicities must get right: a box with zero-area
// triangles added (a repeated vertex, three collinear points), a box with one face wound
// the other way (inconsistent), and three fins sharing one edge (non-manifold).
antumbra::host::Mesh box_with_degenerate_triangles(const glm::dvec3& half_extent);
antumbra::host::Mesh box_with_one_face_flipped(const glm::dvec3& half_extent);
antumbra::host::Mesh three_fins(double size);

// The models every exact technique is held to (issue 6, issue 12): the default scene,
// spot, bunny, cube_no_bottom, teapot, plane_holes and suzanne, each on a ground plane and
// lit from the side by the light type it was chosen for.
struct NamedScene {
    const char* name;
    antumbra::host::Scene scene;
};
std::vector<NamedScene> exactness_models();
// A camera framing the scene's instances after the first (the model, not the whole ground),
// so self-shadowing fills the frame.
antumbra::host::Camera framing_camera(const antumbra::host::Scene& scene, int width, int height);

// The scene's first standard view (the benchmark's "front"), at width x height.
antumbra::host::Camera front_view(const antumbra::host::Scene& scene, int width, int height);

}  // namespace volumes_test
