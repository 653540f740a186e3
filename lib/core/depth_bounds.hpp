// Depth-buffer bounds of the visible receivers: a conservative min/max of the host's depth
// per screen tile, reduced on the GPU once per plan, so the planner can skip a light whose
// reach lies inside the camera frustum but behind (or in front of) every surface the camera
// sees. The frustum alone cannot: a receiver box in view may be hidden behind a wall.
#pragma once

#include "core/cull_geometry.hpp"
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

// Where the camera may see a surface: per tile, the view-space box around the tile's pixel
// frustum between its depth bounds (widened for the depth's rounding). Made once per plan
// from the tiles; every test is conservative and answers "may" without bounds, or when a
// tile reaches infinity (an infinite far plane's background).
class VisibleDepth {
public:
    VisibleDepth() = default;
    VisibleDepth(const DepthTiles& tiles, const antumbra_frame_desc& frame);
    bool bounded() const { return bounded_; }

    // Whether a sphere (world space) may hold a visible surface point: false only when it
    // misses every tile's box.
    bool meets_sphere(const double centre[3], double radius) const;

    // The part of a world box that may hold a visible surface point, as a world box: around
    // the box's intersections with the tiles' boxes (each taken back to world space); empty
    // when it meets none. Without bounds, the box itself.
    cull::Box visible_part(const cull::Box& world) const;

private:
    bool bounded_ = false;
    double view_[16] = {};
    double inverse_view_[16] = {};
    std::vector<cull::Box> tiles_;  // view space
    cull::Box all_;                 // around every tile's box
};

}  // namespace antumbra::core
