// The world and caster bounds of a set of instances, as antumbra_scene_data carries them:
// the scene's own (scene.cpp) and a light's view of the instances in its reach
// (light_culling.cpp) are gathered the same way.
#pragma once

#include <antumbra/plugin.h>

#include <algorithm>
#include <limits>

namespace antumbra::core {

class SceneBounds {
public:
    void add(const antumbra_instance_data& d) {
        for (int k = 0; k < 3; ++k) {
            world_lo_[k] = std::min(world_lo_[k], d.world_min[k]);
            world_hi_[k] = std::max(world_hi_[k], d.world_max[k]);
            if (!(d.flags & ANTUMBRA_INSTANCE_NO_CAST)) {
                caster_lo_[k] = std::min(caster_lo_[k], d.world_min[k]);
                caster_hi_[k] = std::max(caster_hi_[k], d.world_max[k]);
            }
        }
    }

    // An empty set has empty bounds: min > max (0 and -1), which plugins test for.
    void write_to(antumbra_scene_data& data) const {
        for (int k = 0; k < 3; ++k) {
            const bool world = world_lo_[k] <= world_hi_[k], casters = caster_lo_[k] <= caster_hi_[k];
            data.world_min[k] = world ? world_lo_[k] : 0.0;
            data.world_max[k] = world ? world_hi_[k] : -1.0;
            data.caster_min[k] = casters ? caster_lo_[k] : 0.0;
            data.caster_max[k] = casters ? caster_hi_[k] : -1.0;
        }
    }

private:
    static constexpr double kInf = std::numeric_limits<double>::infinity();
    double world_lo_[3] = {kInf, kInf, kInf}, world_hi_[3] = {-kInf, -kInf, -kInf};
    double caster_lo_[3] = {kInf, kInf, kInf}, caster_hi_[3] = {-kInf, -kInf, -kInf};
};

}  // namespace antumbra::core
