// A screen pass split in two by what each pixel needs, so the costly shader runs only
// where its result is not already known (docs/screen_pass.md).
//
// Why: on llvmpipe (Mesa 22, and every SIMD rasteriser that runs a shader's branches
// under an execution mask) a fragment shader costs the sum of every path it holds, for
// every pixel it covers: a branch no pixel takes, a discard before the work, a loop no
// pixel enters all cost the work itself. A resolve whose background and out-of-reach
// pixels return at once still pays its whole lookup loop there. What does skip work is a
// test before the fragment shader: the scissor, the stencil, an early depth test. On a
// GPU the same split removes the divergent warps at a reach's edge.
//
//   sort pass  (the technique's cheap GLSL) writes the final value of every pixel it can
//              decide alone, and marks the others with mark_full_shading(true): depth 1 in
//              a depth buffer the ScreenSplit owns (0 for the decided ones)
//   full pass  the technique's own program, unchanged, with an early depth test that
//              passes only where the sort pass marked: each marked pixel is written once,
//              by the same program as before, so the output is bit for bit the unsplit one
//
// kGlslScreenSplit declares mark_full_shading(bool) for the sort pass's GLSL.
//
// Context rule: every member runs inside a plugin call, with the plugin's start state
// (depth range [0, 1], no depth test) and the caller's viewport and scissor set; the
// state scope restores what begin_sort/begin_full change (draw framebuffer, depth test,
// function and mask). Memory: one GL_DEPTH_COMPONENT16 renderbuffer of the viewport's
// extent, 2 bytes a pixel (4.1 MB at 1920x1080), grown on demand, freed with the object.
// The bound target (the host's output texture, or a plugin's own) is attached to a
// framebuffer of the ScreenSplit's own during the two passes and written only where the
// unsplit pass writes it; the colour mask and scissor the caller set apply unchanged.
#pragma once

#include "gl/objects.hpp"

#include <antumbra/plugin.h>

#include <cstdint>

namespace antumbra::plugin {

extern const char* const kGlslScreenSplit;

class ScreenSplit {
public:
    // Binds the ScreenSplit's framebuffer (the texture level that is colour 0 of the bound
    // draw framebuffer, and its own depth buffer covering frame.viewport) with the depth
    // test set for the sort pass: the caller then draws it. False, with nothing changed,
    // when the bound target cannot take the depth buffer (the default framebuffer, a
    // renderbuffer, a layered attachment, a draw buffer other than colour 0): the caller
    // draws its full pass unsplit.
    bool begin_sort(const GladGLContext& gl, const antumbra_plugin_frame& frame);
    // The depth test set for the full pass (the caller then draws its program as before,
    // with the same full-screen triangle at z = 0).
    void begin_full(const GladGLContext& gl) const;
    // Depth test off and the framebuffer bound before begin_sort bound again.
    void end(const GladGLContext& gl) const;
    // GPU memory held (the depth buffer), for antumbra_stats.
    uint64_t bytes() const { return uint64_t(width_) * uint64_t(height_) * 2u; }

private:
    gl::Framebuffer fbo_;
    gl::Renderbuffer depth_;
    int width_ = 0, height_ = 0;
    GLint previous_fbo_ = 0;
};

}  // namespace antumbra::plugin
