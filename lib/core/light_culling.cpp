// Per-light culling (light_culling.hpp): reach, visible receivers, shafts to casters.
#include "core/light_culling.hpp"

#include "core/cull_geometry.hpp"
#include "core/depth_bounds.hpp"
#include "core/scene_bounds.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

namespace antumbra::core {

namespace {

using cull::Box;

Box world_box(const antumbra_instance_data& d) { return Box::of(d.world_min, d.world_max); }

// A box with no thickness along some axis holds only a plane's worth of surface, which
// cannot stand between a light and another point of itself.
bool flat(const Box& b) {
    const double scale = b.diagonal();
    for (int k = 0; k < 3; ++k)
        if (b.hi[k] - b.lo[k] <= 1e-9 * scale) return true;
    return false;
}

uint64_t mix(uint64_t h, uint64_t v) {
    h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    return h * 0xff51afd7ed558ccdull;
}

}  // namespace

LightCull cull_light(const antumbra_scene_data& scene, const antumbra_plugin_light_desc& light, const double view[16],
                     const double projection[16], uint32_t depth_range, const VisibleDepth* depth) {
    LightCull out;
    const Box world = Box::of(scene.world_min, scene.world_max);
    const cull::Reach reach = cull::Reach::of(light, world);
    for (uint32_t i = 0; i < scene.instance_count; ++i) {
        if (reach.meets(world_box(scene.instances[i])))
            out.in_reach.push_back(i);
        else
            out.all_in_reach = false;
    }
    if (light.flags & ANTUMBRA_LIGHT_NO_SHADOWS) {
        out.reason = ANTUMBRA_SKIP_NO_SHADOWS;
        return out;
    }
    const cull::Frustum frustum = cull::Frustum::of(view, projection, depth_range == ANTUMBRA_DEPTH_ZERO_TO_ONE);
    struct Receiver {
        uint32_t index;
        Box visible;  // its box clipped to the frustum's and the reach's
    };
    std::vector<Receiver> receivers;
    for (uint32_t i : out.in_reach) {
        const antumbra_instance_data& d = scene.instances[i];
        if (d.flags & ANTUMBRA_INSTANCE_NO_RECEIVE) continue;
        Box b = world_box(d);
        if (!frustum.meets(b)) continue;
        if (reach.bounded) b = b.clipped(reach.bounds);
        if (frustum.bounded) b = b.clipped(frustum.bounds);
        if (b.empty() || !frustum.meets(b) || !reach.meets(b)) continue;
        if (depth) {
            b = depth->visible_part(b);
            if (b.empty()) {
                out.hidden_receivers.push_back(i);
                continue;
            }
        }
        receivers.push_back({i, b});
    }
    out.visible_receivers = static_cast<uint32_t>(receivers.size());
    for (const Receiver& r : receivers) out.receiver_boxes.push_back(r.visible);
    if (receivers.empty()) {
        out.reason = ANTUMBRA_SKIP_OUT_OF_VIEW;
        return out;
    }
    const Box source = reach.source(world);
    std::vector<cull::Shaft> shafts;
    shafts.reserve(receivers.size());
    for (const Receiver& r : receivers) shafts.push_back(cull::Shaft::between(source, r.visible));
    for (uint32_t i : out.in_reach) {
        const antumbra_instance_data& d = scene.instances[i];
        if (d.flags & ANTUMBRA_INSTANCE_NO_CAST) continue;
        ++out.casters_in_reach;
        const Box b = world_box(d);
        const bool is_flat = flat(b);
        for (size_t r = 0; r < receivers.size(); ++r) {
            if (receivers[r].index == i && is_flat) continue;
            if (shafts[r].meets(b)) {
                ++out.casters_shadowing;
                out.shadowing.push_back(i);
                break;
            }
        }
    }
    if (out.casters_shadowing == 0) out.reason = ANTUMBRA_SKIP_NO_CASTER;
    return out;
}

void build_light_view(const antumbra_scene_data& scene, uint64_t mesh_generation, const LightCull& cull,
                      LightSceneView& out) {
    out.instances.clear();
    out.data = scene;
    SceneBounds bounds;
    // Not scene.geometry_generation: that changes when anything anywhere moves.
    uint64_t h = mix(0x616e74756d627261ull, mesh_generation);
    for (uint32_t i : cull.in_reach) {
        const antumbra_instance_data& d = scene.instances[i];
        out.instances.push_back(d);
        if (std::find(cull.hidden_receivers.begin(), cull.hidden_receivers.end(), i) != cull.hidden_receivers.end())
            out.instances.back().flags |= ANTUMBRA_INSTANCE_NO_RECEIVE;
        h = mix(h, d.id);
        h = mix(h, d.flags);
        h = mix(h, d.mesh_index);
        for (double m : d.model) {
            uint64_t bits;
            std::memcpy(&bits, &m, sizeof bits);
            h = mix(h, bits);
        }
        bounds.add(d);
    }
    out.data.instance_count = static_cast<uint32_t>(out.instances.size());
    out.data.instances = out.instances.data();
    // The top bit keeps it apart from the scene's own counter, which starts at 1.
    out.data.geometry_generation = h | (1ull << 63);
    bounds.write_to(out.data);
}

}  // namespace antumbra::core
