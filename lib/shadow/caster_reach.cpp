#include "shadow/caster_reach.hpp"

#include "shadow/convex.hpp"
#include "shadow/shadow_scene.hpp"

#include <algorithm>

namespace antumbra::shadow {

namespace {

// FNV-1a over raw bytes: the signature only has to change when its inputs do.
struct Signature {
    uint64_t h = 1469598103934665603ull;
    void add(const void* data, size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
    }
    template <class T>
    void add(const T& v) { add(&v, sizeof v); }
};

}  // namespace

uint64_t casters_in_reach(const antumbra_scene_data& scene, const antumbra_plugin_light& light,
                          const LightSpace& fitted) {
    // Side planes only: near and far are fitted to the instances themselves, so a caster
    // beyond them must still count (it moves them). A spot's range bounds it instead.
    const std::vector<Plane> sides = clip_volume_planes(fitted.view_proj, false, false, false);
    const bool spot = light.desc.type == ANTUMBRA_LIGHT_SPOT;
    const glm::dvec3 position(light.desc.position[0], light.desc.position[1], light.desc.position[2]);
    Signature sig;
    for (uint32_t i = 0; i < scene.instance_count; ++i) {
        const antumbra_instance_data& inst = scene.instances[i];
        if (inst.flags & ANTUMBRA_INSTANCE_NO_CAST) continue;
        const Box box = world_box(inst);
        const glm::dvec3 extent = box.max - box.min;
        const double tolerance = 1e-6 * (1.0 + std::max({extent.x, extent.y, extent.z}));
        if (outside(sides, box, tolerance)) continue;
        if (spot && light.desc.range > 0.0 && box.distance(position) > light.desc.range * (1.0 + 1e-6)) continue;
        const antumbra_mesh_data& mesh = scene.meshes[inst.mesh_index];
        sig.add(inst.id);
        sig.add(mesh.id);
        sig.add(mesh.positions_generation);
        sig.add(inst.model);
    }
    sig.add(scene.uid);
    return sig.h;
}

}  // namespace antumbra::shadow
