// Adaptive sampling's record of where a coarse prefix of the samples disagreed: one flag
// per pixel of the viewport (the refinement pass reads all samples only there) and the
// view-space bounds of the flagged pixels that read maps (the refinement maps are fitted
// to them). Written by the classify stage of the resolve (resolve.cpp, SSBO binding 2),
// read back once per frame after a fence.
//
// The refinement pass draws only the screen tiles that hold a flagged pixel: the classify
// pass appends each such tile once (the first of its pixels to flag it) to a list whose
// length is the instance count of an indirect draw, so the refinement's cost follows the
// flagged area. A full-screen pass whose other pixels discard at once cost as much as the
// classify pass itself on llvmpipe (30 ms of 30 at 640x360 on spot + disc, 2540 pixels
// flagged). Each pixel lies in one tile, so the list's order (that of the atomics) does
// not change the mask.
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

#include <array>
#include <cstdint>
#include <string>

namespace antumbra::arealight {

struct UnsureRegion {
    uint32_t pixels = 0;           // flagged pixels
    uint32_t pixels_with_maps = 0; // of those, the ones some caster may reach (they read maps)
    shadow::Box view_box;          // view-space bounds of the latter (empty when none)
    uint32_t tiles = 0;            // screen tiles listed for the refinement pass
    // Window x, y, width, height of the listed tiles' bounding rectangle (clipped to the
    // viewport; all 0 when none is listed): the scissor of passes that only the listed
    // tiles need.
    std::array<int, 4> tile_box{};
};

class UnsureRegionBuffer {
public:
    // Sizes the flags for `viewport` (window x, y, width, height) and clears the counts and
    // bounds. Call before the classify pass; every pixel of the viewport is then written by it.
    void reset(const GladGLContext& gl, const int* viewport);
    void bind(const GladGLContext& gl) const;
    // Draws one quad per listed tile (the classify pass must have finished writing the
    // list: read() waited for it) with the bound program, whose vertex shader is
    // kGlslUnsureTileVertex; binds its own vertex array and GL_DRAW_INDIRECT_BUFFER (the
    // technique base restores the host's).
    void draw_flagged_tiles(const GladGLContext& gl);
    // Waits for the classify pass (a fence) and reads the counts and bounds.
    UnsureRegion read(const GladGLContext& gl) const;
    uint64_t gpu_bytes() const { return bytes_; }

private:
    gl::Buffer buffer_;
    gl::VertexArray empty_vao_;
    uint64_t bytes_ = 0;
    int tile_columns_ = 0, tiles_ = 0;
    int viewport_[4] = {0, 0, 0, 0};
};

// The GLSL of the buffer (binding 2) and the helpers the resolve's stages use.
extern const char* const kGlslUnsureRegion;
// The vertex shader of the refinement pass (after kGlslUnsureRegion): the listed tiles' quads.
extern const char* const kGlslUnsureTileVertex;
// Square screen tiles of the list, in pixels.
constexpr int kUnsureTileSize = 16;
// The #define the GLSL above needs (prepend to both stages).
std::string unsure_region_defines();
// Sets the viewport and tile-grid uniforms of a program built with kGlslUnsureRegion.
void set_unsure_uniforms(const GladGLContext& gl, GLuint program, const int* viewport);

}  // namespace antumbra::arealight
