// What shadow-map fitting needs to know about a scene: the world bounds of each instance
// and whether it casts and receives. Built from the library's antumbra_scene_data by the
// plugins, and from a host scene by tests, so the fitting code is testable without GL.
#pragma once

#include <antumbra/plugin.h>

#include <glm/glm.hpp>

#include <array>
#include <vector>

namespace antumbra::shadow {

struct Box {
    glm::dvec3 min{0.0}, max{-1.0};  // empty when min > max on any axis

    bool empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
    void add(const glm::dvec3& p);
    void add(const Box& b);
    std::array<glm::dvec3, 8> corners() const;
    glm::dvec3 center() const { return (min + max) * 0.5; }
    // Distance from p to the box (0 when p is inside).
    double distance(const glm::dvec3& p) const;
    // Largest distance from p to a point of the box.
    double max_distance(const glm::dvec3& p) const;
};

struct InstanceBounds {
    Box box;
    bool casts = true;
    bool receives = true;
};

struct ShadowScene {
    std::vector<InstanceBounds> instances;
    Box casters;    // union of casting instances
    Box receivers;  // union of receiving instances (every instance when none receives)
    Box everything;

    void add(const Box& box, bool casts, bool receives);
};

ShadowScene shadow_scene_from(const antumbra_scene_data& scene);

// The world bounds the library computed for an instance.
Box world_box(const antumbra_instance_data& instance);

}  // namespace antumbra::shadow
