#include "shadow/shadow_scene.hpp"

#include <cmath>

namespace antumbra::shadow {

void Box::add(const glm::dvec3& p) {
    if (empty()) {
        min = max = p;
    } else {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
}

void Box::add(const Box& b) {
    if (b.empty()) return;
    add(b.min);
    add(b.max);
}

std::array<glm::dvec3, 8> Box::corners() const {
    std::array<glm::dvec3, 8> c;
    for (int i = 0; i < 8; ++i)
        c[size_t(i)] = glm::dvec3((i & 1) ? max.x : min.x, (i & 2) ? max.y : min.y, (i & 4) ? max.z : min.z);
    return c;
}

double Box::distance(const glm::dvec3& p) const {
    const glm::dvec3 d = glm::max(glm::max(min - p, p - max), glm::dvec3(0.0));
    return glm::length(d);
}

double Box::max_distance(const glm::dvec3& p) const {
    const glm::dvec3 d = glm::max(glm::abs(p - min), glm::abs(max - p));
    return glm::length(d);
}

void ShadowScene::add(const Box& box, bool casts, bool receives) {
    instances.push_back({box, casts, receives});
    everything.add(box);
    if (casts) casters.add(box);
    if (receives) receivers.add(box);
}

Box world_box(const antumbra_instance_data& inst) {
    Box b;
    b.min = glm::dvec3(inst.world_min[0], inst.world_min[1], inst.world_min[2]);
    b.max = glm::dvec3(inst.world_max[0], inst.world_max[1], inst.world_max[2]);
    return b;
}

ShadowScene shadow_scene_from(const antumbra_scene_data& scene) {
    ShadowScene s;
    s.instances.reserve(scene.instance_count);
    for (uint32_t i = 0; i < scene.instance_count; ++i) {
        const antumbra_instance_data& inst = scene.instances[i];
        s.add(world_box(inst), !(inst.flags & ANTUMBRA_INSTANCE_NO_CAST), !(inst.flags & ANTUMBRA_INSTANCE_NO_RECEIVE));
    }
    // NO_RECEIVE is advisory: with no receiver at all, fit to everything rather than nothing.
    if (s.receivers.empty()) {
        s.receivers = s.everything;
        for (InstanceBounds& ib : s.instances) ib.receives = true;
    }
    return s;
}

}  // namespace antumbra::shadow
