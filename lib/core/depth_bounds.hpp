// Depth-buffer bounds of the visible receivers: a conservative min/max of the host's depth
// per screen tile, reduced on the GPU once per plan, so the planner can skip a light whose
// reach lies inside the camera frustum but behind (or in front of) every surface the camera
// sees. The frustum alone cannot: a receiver box in view may be hidden behind a wall.
#pragma once

#include "core/internal.hpp"
#include "gl/objects.hpp"

#include <string>
#include <vector>

namespace antumbra::core {

struct DepthTiles {
    static constexpr int kTile = 16;  // pixels per tile side (the reduction's work group)
    bool valid = false;               // false: no bounds (the culling falls back to the frustum)
    int columns = 0, rows = 0;
    std::vector<float> lo, hi;        // window depth per tile, row-major from the viewport's corner
    std::string why_invalid;          // for the plan report: why there are no bounds
};

// Reduces frame.depth_texture over frame.viewport into DepthTiles with a compute pass. Owns
// its program, buffer and sampler (created at first use, on the context current then). The
// host's GL state is captured before and restored after; its depth texture is only read.
// A texture that samples its stencil (GL_DEPTH_STENCIL_TEXTURE_MODE) gives no bounds.
class DepthBounds {
public:
    DepthTiles reduce(antumbra_context& ctx, const antumbra_frame_desc& frame);

private:
    gl::Program program_;
    gl::Buffer tiles_;
    gl::Sampler nearest_;
    size_t capacity_ = 0;  // tiles the buffer holds
    bool failed_ = false;  // the program did not build: no bounds, and no second try
    std::string error_;
};

// Whether a sphere (world space) may hold a surface point the camera sees: false only when,
// for every tile, the sphere misses the box around the tile's pixel frustum between its
// depth bounds (view space). Conservative: tiles with a bound at infinity (an infinite far
// plane's background) always may.
bool sphere_meets_visible_depth(const DepthTiles& tiles, const antumbra_frame_desc& frame, const double centre[3],
                                double radius);

}  // namespace antumbra::core
