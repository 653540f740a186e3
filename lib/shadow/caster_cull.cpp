#include "shadow/caster_cull.hpp"

#include <algorithm>
#include <cmath>

namespace antumbra::shadow {

namespace {

// Whether face (axis, side) of `caster` separates the light (strictly) and every receiver
// (closed, within `tolerance`) from the caster's interior.
bool face_separates(const ShadowScene& scene, size_t caster, int axis, bool upper, const Box& light, double tolerance) {
    const Box& c = scene.instances[caster].box;
    const double plane = upper ? c.max[axis] : c.min[axis];
    // Signed distance to the outer side of the plane: > 0 outside.
    auto outside = [&](double v) { return upper ? v - plane : plane - v; };
    if (!(outside(upper ? light.min[axis] : light.max[axis]) > tolerance)) return false;
    const bool flat = c.max[axis] - c.min[axis] <= tolerance;
    for (size_t i = 0; i < scene.instances.size(); ++i) {
        const InstanceBounds& r = scene.instances[i];
        if (!r.receives || r.box.empty()) continue;
        if (i == caster && flat) continue;  // a plane does not shadow itself
        if (outside(upper ? r.box.min[axis] : r.box.max[axis]) < -tolerance) return false;
    }
    return true;
}

}  // namespace

std::vector<bool> casters_that_may_shadow(const ShadowScene& scene, const Box& light) {
    std::vector<bool> may(scene.instances.size(), false);
    const glm::dvec3 size = scene.everything.empty() ? glm::dvec3(0.0) : scene.everything.max - scene.everything.min;
    const double tolerance = 1e-7 * std::max({size.x, size.y, size.z, 1e-30});
    for (size_t i = 0; i < scene.instances.size(); ++i) {
        const InstanceBounds& ib = scene.instances[i];
        if (!ib.casts || ib.box.empty()) continue;
        bool separated = !light.empty();
        if (separated) {
            separated = false;
            for (int axis = 0; axis < 3 && !separated; ++axis)
                for (bool upper : {false, true})
                    if (face_separates(scene, i, axis, upper, light, tolerance)) {
                        separated = true;
                        break;
                    }
        }
        may[i] = !separated;
    }
    return may;
}

uint64_t flags_signature(const std::vector<bool>& flags) {
    uint64_t h = 1469598103934665603ull;  // FNV-1a over the flags and their count
    for (bool f : flags) h = (h ^ (f ? 0x9Eu : 0x61u)) * 1099511628211ull;
    return (h ^ flags.size()) * 1099511628211ull;
}

}  // namespace antumbra::shadow
