// The three questions the reference asks Embree: which surface a primary ray meets first,
// and whether a secondary ray (to a light point, or along a direction) is blocked. Answers
// come back in double, in world space, computed from the hit triangle itself.
#ifndef ANTUMBRA_REFERENCE_RAY_QUERIES_HPP
#define ANTUMBRA_REFERENCE_RAY_QUERIES_HPP

#include <cstdint>

#include <glm/vec3.hpp>

#include "reference/camera_rays.hpp"
#include "reference/embree_scene.hpp"

namespace antumbra::reference {

struct SurfaceHit {
    bool covered = false;
    uint32_t instance = 0;
    uint32_t triangle = 0;
    glm::dvec3 position{0.0};      // world, on the triangle (from the hit's barycentrics)
    glm::dvec3 normal{0.0};        // world, unit, geometric, facing the camera
    glm::dvec3 ray_start{0.0};     // local frame: position offset along normal, where
                                   // shadow and ambient rays start
};

class RayQueries {
public:
    explicit RayQueries(const EmbreeScene& scene) : scene_(scene) {}

    // The nearest surface along a primary ray between its near and far ends.
    SurfaceHit nearest_surface(const PrimaryRay& ray) const;

    // A hit rebuilt from a SurfaceImage pixel. Throws std::invalid_argument when the ids
    // are not this scene's.
    SurfaceHit surface_at(int32_t instance, uint32_t triangle, const glm::dvec3& position,
                          const glm::dvec3& normal) const;

    // Whether an instance with a mask bit in `mask` lies between a ray start and a world
    // point; the segment ends one offset (at the point's magnitude) short of the point so
    // a light on a surface is not shadowed by that surface.
    bool blocked_towards(const glm::dvec3& ray_start, const glm::dvec3& world_target, unsigned mask) const;

    // Whether such an instance lies along a unit direction within distance t_far
    // (+infinity allowed).
    bool blocked_along(const glm::dvec3& ray_start, const glm::dvec3& direction, double t_far, unsigned mask) const;

    const EmbreeScene& scene() const { return scene_; }

private:
    SurfaceHit finish_hit(uint32_t instance, uint32_t triangle, const glm::dvec3& position,
                          const glm::dvec3& normal_towards_camera) const;
    const EmbreeScene& scene_;
};

}  // namespace antumbra::reference

#endif
