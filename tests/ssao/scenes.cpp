#include "scenes.hpp"

#include "host/default_scene.hpp"
#include "host/gltf_loader.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace ssaotest {

using namespace antumbra::host;

namespace {
constexpr double kHalf = 20.0;
const double kQuarterTurn = 1.5707963267948966;

// make_plane is y = 0 facing +y about the origin; these place it.
glm::dmat4 floor_at(const glm::dvec3& centre) { return glm::translate(glm::dmat4(1.0), centre); }
glm::dmat4 wall_facing_x(const glm::dvec3& centre) {
    return glm::rotate(glm::translate(glm::dmat4(1.0), centre), -kQuarterTurn, glm::dvec3(0, 0, 1));
}
glm::dmat4 wall_facing_z(const glm::dvec3& centre) {
    return glm::rotate(glm::translate(glm::dmat4(1.0), centre), kQuarterTurn, glm::dvec3(1, 0, 0));
}
}  // namespace

Scene open_plane() {
    Scene s;
    s.name = "open_plane";
    s.add_instance(s.add_mesh(make_plane(50.0, 4)), glm::dmat4(1.0), glm::vec3(0.8f), "plane");
    return s;
}

Scene floor_and_wall() {
    Scene s;
    s.name = "floor_and_wall";
    const uint32_t plane = s.add_mesh(make_plane(kHalf, 4));
    s.add_instance(plane, floor_at({kHalf, 0, 0}), glm::vec3(0.8f), "floor");
    s.add_instance(plane, wall_facing_x({0, kHalf, 0}), glm::vec3(0.8f), "wall");
    return s;
}

Scene three_plane_corner() {
    Scene s;
    s.name = "three_plane_corner";
    const uint32_t plane = s.add_mesh(make_plane(kHalf, 4));
    s.add_instance(plane, floor_at({kHalf, 0, kHalf}), glm::vec3(0.8f), "floor");
    s.add_instance(plane, wall_facing_x({0, kHalf, kHalf}), glm::vec3(0.8f), "wall x");
    s.add_instance(plane, wall_facing_z({kHalf, kHalf, 0}), glm::vec3(0.8f), "wall z");
    return s;
}

Scene halo_scene() {
    Scene s = three_plane_corner();
    s.name = "halo";
    Scene cow;
    load_gltf(asset_path("spot/spot.glb"), cow);
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), glm::dvec3(1.6, 0.737, 1.6));
    m = glm::rotate(m, 0.8, glm::dvec3(0, 1, 0));
    s.add_instance(s.add_mesh(cow.meshes.at(0)), m, glm::vec3(0.85f, 0.55f, 0.45f), "spot");
    return s;
}

}  // namespace ssaotest
