// The second depth layer of a deep G-buffer (Mara, McGuire, Nowrouzezahrai, Luebke 2016,
// "Deep G-Buffers for Stable Global Illumination Approximation"): per pixel, the window
// depth of the nearest surface lying at least a minimum separation behind the host's
// depth, rendered by the plugin from the scene's meshes (the host gives one depth buffer).
//
// What "surface" means, by default: front faces only (GL's counter-clockwise rule,
// flipped for mirroring model matrices). A closed figure in front of a wall then has the wall, not
// its own back, as its second layer, which is what a screen-space sample that missed the
// figure needs to see. The minimum separation keeps the first layer's own surface (and
// whatever lies within that distance behind it) out.
//
// The layer may be made at a lower resolution: grid pixel (i, j) at scale s stands for
// the host's pixel viewport.xy + s * (i, j), and is rasterized at exactly that pixel's
// centre (a fractional viewport origin), so its depth and the host's depth describe
// the same ray.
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
    // Renders the layer for `frame` into an R32F texture of ceil(viewport / scale) texels
    // (the background depth where no surface qualifies) and returns its name; 0 with
    // `error` set when a program does not build or the target is incomplete.
    // `min_separation` is in view-space units (world units for a rigid view). Binds the
    // host's depth to unit kUnitSceneDepth; leaves its own framebuffer bound.
    // `front_faces_only` false keeps back faces too (Mara's form: then a closed figure's
    // second layer is its own far side, the surface a point under it is occluded by).
    GLuint render(const GladGLContext& gl, gl::PassProfiler& profiler, const antumbra_scene_data& scene,
                  const antumbra_plugin_frame& frame, int scale, double min_separation, bool front_faces_only,
                  std::string& error);

    uint64_t bytes() const { return target_.bytes(); }

private:
    RenderTarget target_;
    gl::Program program_;
    SceneGeometry geometry_;
    ScreenFrame screen_frame_;
};

}  // namespace antumbra::plugin
