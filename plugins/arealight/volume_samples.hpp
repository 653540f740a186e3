// sample_technique = volumes: each light sample's visibility made exact by counting its
// stencil shadow volumes (lib/volumes) in the host's granted stencil bits. A sample is a
// point light at its position on the light; the count says whether it is occluded, the
// resolve's per-sample conditions (emits towards p, above p's horizon, in range) say the
// rest, and the caller adds the result in float where the count is zero. So the only error
// left is how the N samples stand for the light's area.
#pragma once

#include "volumes/volume_renderer.hpp"

#include "gl/objects.hpp"
#include "gl/profiler.hpp"

#include <antumbra/plugin.h>

#include <glm/glm.hpp>

#include <string>

namespace antumbra::arealight {

class VolumeSamples {
public:
    // Builds the volume programs on first use; false with `error` when GL refuses one.
    bool ensure(const GladGLContext& gl, std::string& error);

    // Counts the volumes of a point light at `position` (world) into `bits` of the stencil
    // of the bound framebuffer (whose depth is the host's), after clearing those bits in the
    // scissor box. The silhouettes are extracted for this point (one compute pass per
    // casting instance), the counting is z-pass or z-fail per instance (the automatic mode).
    // Leaves depth clamp on, depth writes and colour writes off, the stencil test on.
    void count(const GladGLContext& gl, gl::PassProfiler& profiler, const antumbra_call& call,
               const glm::dvec3& position, uint32_t bits);

    uint64_t gpu_bytes() const { return volumes_.gpu_bytes(); }

private:
    volumes::VolumeRenderer volumes_;
    uint64_t generation_ = 0;  // a new "light" per sample, so each is extracted afresh
};

// The stencil bits a frame grants for counting (the lowest run of stencil_mask), 0 when it
// grants none or has no depth-stencil image.
uint32_t granted_counting_bits(const antumbra_plugin_frame& frame);

}  // namespace antumbra::arealight
