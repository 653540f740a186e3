// The second depth layer of a deep G-buffer (Mara, McGuire, Nowrouzezahrai, Luebke 2016,
// "Deep G-Buffers for Stable Global Illumination Approximation"), rendered by the plugin
// from the scene's meshes (the host gives one depth buffer). Per pixel, two window depths
// behind the host's surface on the same ray:
//   r  the nearest front face at least a minimum separation behind: the next visible
//      surface were the first one taken away (for a figure before a wall, the wall);
//   g  the nearest back face just behind (with back faces on): where the first surface's
//      solid ends, so [first, g] is that solid's thickness along the ray.
// Front and back follow GL's counter-clockwise rule, flipped for mirroring model matrices.
// Where no surface qualifies, a channel holds the background depth.
//
// The layer may be made at a lower resolution: grid pixel (i, j) at scale s stands for
// the host's pixel viewport.xy + s * (i, j), and is rasterized at exactly that pixel's
// centre (a fractional viewport origin), so its depth and the host's depth describe
// the same ray.
//
// Lifetime: the technique instance owns it; the texture render() returns stays valid until
// the next render() (which may re-make it at another size) or until the instance goes.
// Context rule: render() runs inside a plugin call, with the frame's host textures only
// read.
#pragma once

#include "plugin/scene_geometry.hpp"
#include "plugin/render_target.hpp"
#include "plugin/screen_frame.hpp"

#include "gl/objects.hpp"
#include "gl/profiler.hpp"

#include <antumbra/plugin.h>

#include <string>

namespace antumbra::plugin {

class SecondDepthLayer {
public:
    // Renders the layer for `frame` into an RG32F texture of ceil(viewport / scale)
    // texels and returns its name; 0 with `error` set when a program does not build or
    // the target is incomplete. `min_separation` (front faces) and `back_separation` (back
    // faces) are in view-space units (world units for a rigid view). With `back_faces`
    // false the g channel stays background (back faces are culled). Binds the host's depth
    // to unit kUnitSceneDepth; leaves its own framebuffer bound; blending is off after.
    GLuint render(const GladGLContext& gl, gl::PassProfiler& profiler, const antumbra_scene_data& scene,
                  const antumbra_plugin_frame& frame, int scale, double min_separation, double back_separation,
                  bool back_faces, std::string& error);

    uint64_t bytes() const { return target_.bytes(); }

private:
    RenderTarget target_;
    gl::Program program_;
    SceneGeometry geometry_;
    ScreenFrame screen_frame_;
};

}  // namespace antumbra::plugin
