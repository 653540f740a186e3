// The screen pass of pcss (Fernando 2005) for one map seen from the light's centre:
// a blocker search over the region of the map through which the receiver could see the
// light, the penumbra width from the mean blocker distance by similar triangles, and
// percentage-closer filtering over that width (a rotated Poisson disc, with
// receiver-plane depth so wide kernels do not shadow sloped receivers).
#pragma once

#include "shadow/area_light.hpp"
#include "shadow/caster_spheres.hpp"
#include "shadow/params.hpp"
#include "plugin/screen_frame.hpp"
#include "plugin/screen_split.hpp"

#include "gl/objects.hpp"

#include <antumbra/plugin.h>

#include <string>
#include <vector>

namespace antumbra::pcss {

struct PcssSettings {
    int blocker_samples = 16;
    int filter_samples = 32;
    double max_filter_texels = 48.0;
};

class Resolve {
public:
    // Draws into the bound output; the map (layer 0 of the array, compare and depth units)
    // and its layer data must be bound. has_map false: nothing casts. The map is searched
    // only where a caster drawn into it (`may_cast`, per scene instance) may reach p
    // (caster_spheres.hpp).
    bool draw(const GladGLContext& gl, const antumbra_call& call, const shadow::MapSettings& map,
              const PcssSettings& pcss, bool has_map, const shadow::CasterReach& reach,
              const std::vector<bool>& may_cast, std::string& error);
    // Draws the last draw() issued: 2 when split (plugin/screen_split.hpp: a sort pass
    // writes the pixels decided before the blocker search), else 1.
    int draws() const { return draws_; }
    // GPU memory of the split's depth buffer.
    uint64_t gpu_bytes() const { return split_.bytes(); }

private:
    gl::Program program_;
    gl::Program sort_;
    plugin::ScreenSplit split_;
    int draws_ = 0;
    int program_samples_[2] = {0, 0};
    gl::VertexArray empty_vao_;
    plugin::ScreenFrame frame_;
};

}  // namespace antumbra::pcss
