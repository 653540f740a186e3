// Adaptive sampling's record of where a coarse prefix of the samples disagreed: one flag
// per pixel of the viewport (the refinement pass reads all samples only there) and the
// view-space bounds of the flagged pixels that read maps (the refinement maps are fitted
// to them). Written by the classify stage of the resolve (resolve.cpp, SSBO binding 2),
// read back once per frame after a fence.
//
// Why read back: the refinement maps' frusta are fitted on the CPU, like every other map
// of the library; the alternative (fitting in a compute pass) would also need the caster
// culling on the GPU. The wait costs one drain of the queue per frame. The bounds are
// atomic min / max of order-preserving bit patterns, so they do not depend on the order
// fragments ran in: the refinement stays deterministic.
#pragma once

#include "shadow/shadow_scene.hpp"

#include "gl/objects.hpp"

#include <glm/glm.hpp>

#include <cstdint>

namespace antumbra::arealight {

struct UnsureRegion {
    uint32_t pixels = 0;           // flagged pixels
    uint32_t pixels_with_maps = 0; // of those, the ones some caster may reach (they read maps)
    shadow::Box view_box;          // view-space bounds of the latter (empty when none)
};

class UnsureRegionBuffer {
public:
    // Sizes the flags for a viewport of width x height and clears the counts and bounds.
    // Call before the classify pass; every pixel of the viewport is then written by it.
    void reset(const GladGLContext& gl, int width, int height);
    void bind(const GladGLContext& gl) const;
    // Waits for the classify pass (a fence) and reads the counts and bounds.
    UnsureRegion read(const GladGLContext& gl) const;
    uint64_t gpu_bytes() const { return bytes_; }

private:
    gl::Buffer buffer_;
    uint64_t bytes_ = 0;
};

// The GLSL of the buffer (binding 2) and the helpers the resolve's stages use.
extern const char* const kGlslUnsureRegion;

}  // namespace antumbra::arealight
