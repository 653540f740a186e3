// The scene as Embree sees it: every instance flattened into world space in double, then
// moved into a local frame around the scene's centre before it becomes float, so that
// float precision is spent on the scene and not on its distance from the world origin.
#ifndef ANTUMBRA_REFERENCE_EMBREE_SCENE_HPP
#define ANTUMBRA_REFERENCE_EMBREE_SCENE_HPP

#include <array>
#include <cstdint>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/vec3.hpp>

#include "reference/scene.hpp"

namespace antumbra::reference {

class EmbreeScene {
public:
    // Ray masks: primary and ambient rays see every instance that is not HIDDEN; shadow
    // rays only those that cast.
    static constexpr unsigned kMaskSeen = 1u;
    static constexpr unsigned kMaskCasts = 2u;

    // Throws std::invalid_argument for a malformed scene (index out of range, NaN
    // position or matrix, unknown mesh) and std::runtime_error when Embree fails.
    explicit EmbreeScene(const Scene& scene);
    ~EmbreeScene();
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    RTCScene handle() const { return scene_; }

    // World position of the local frame's origin (the centre of the world bounds), and
    // the largest side of those bounds.
    const glm::dvec3& origin() const { return origin_; }
    double extent() const { return extent_; }

    glm::dvec3 to_local(const glm::dvec3& world) const { return world - origin_; }

    // Whether an instance of the scene (not HIDDEN) has that triangle.
    bool has_triangle(uint32_t instance, uint32_t triangle) const;
    // The world-space vertices of a triangle, in double.
    std::array<glm::dvec3, 3> world_triangle(uint32_t instance, uint32_t triangle) const;
    // The largest absolute local coordinate of a triangle's vertices.
    double local_magnitude(uint32_t instance, uint32_t triangle) const;

private:
    struct FlatInstance {
        std::vector<glm::dvec3> world_vertices;
        const std::vector<uint32_t>* indices = nullptr;
    };

    RTCDevice device_ = nullptr;
    RTCScene scene_ = nullptr;
    glm::dvec3 origin_{0.0};
    double extent_ = 1.0;
    std::vector<std::vector<uint32_t>> mesh_indices_;  // explicit indices of every mesh
    std::vector<FlatInstance> instances_;
};

}  // namespace antumbra::reference

#endif
