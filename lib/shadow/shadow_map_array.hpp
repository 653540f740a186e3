// N shadow maps of one technique instance in one GL_TEXTURE_2D_ARRAY (one layer per map),
// filled by a layered caster pass and read from one texture unit (array_lookup.hpp). What
// a technique with many lights or many samples of one light builds on: N is bounded by
// GL_MAX_ARRAY_TEXTURE_LAYERS (2048 or more in GL 4.5) and by memory, never by texture
// units.
//
// The caster pass draws each casting instance once per batch, instanced over the layers
// whose frustum its bounds meet (a per-instance list, so culling stays per layer); a
// geometry shader routes each instance to its layer through gl_Layer. Draw calls per
// pass = casting instances that some layer sees, whatever N.
#pragma once

#include "shadow/bias.hpp"
#include "shadow/caster_geometry.hpp"
#include "shadow/depth_format.hpp"
#include "shadow/light_space.hpp"

#include "gl/objects.hpp"
#include "gl/profiler.hpp"

#include <antumbra/plugin.h>

#include <string>
#include <vector>

namespace antumbra::shadow {

class ShadowMapArray {
public:
    // (Re)allocates `layers` maps of resolution^2 (nothing when unchanged). False with
    // `error` when GL cannot make them or `layers` exceeds GL_MAX_ARRAY_TEXTURE_LAYERS.
    bool ensure(const GladGLContext& gl, int resolution, int layers, DepthFormat format, std::string& error);

    struct Counts {
        uint32_t draws = 0;      // instanced draw calls
        uint32_t instances = 0;  // (instance, layer) pairs drawn
        uint32_t culled = 0;     // (instance, layer) pairs left out by the layer's frustum (or flags)
    };
    // Clears layers [first_layer, first_layer + frustums.size()), then draws every casting
    // instance into layer first_layer + i for each frustums[i] its bounds meet (that range
    // must lie within layers(); a frustum marked empty gets nothing). The other layers keep
    // what they hold: a technique may draw a first set of maps, read them, and then add
    // maps it chose from what it read (arealight's adaptive refinement). With `may_cast`
    // (one flag per scene instance, e.g. caster_cull.hpp's), only the instances flagged.
    // Every frustum must use this array's depth convention. Leaves GL state for the
    // caller's state guard to restore; uses SSBO binding 0.
    Counts render(const GladGLContext& gl, const antumbra_scene_data& scene, const std::vector<LightSpace>& frustums,
                  const BiasSettings& bias, gl::PassProfiler& profiler,
                  const std::vector<bool>* may_cast = nullptr, int first_layer = 0);

    // One layer of render_layers: its frustum and, optionally, its own caster flags (one
    // per scene instance; nullptr: every caster). Both must outlive the call.
    struct LayerDraw {
        int layer = 0;
        const LightSpace* frustum = nullptr;
        const std::vector<bool>* may_cast = nullptr;
    };
    // The general form of render: clears exactly the listed layers (any set, in any order,
    // each at most once and < layers()) and draws each caster once, instanced over the
    // listed layers whose frustum and flags admit it; the other layers keep what they
    // hold. With `cull_closed_back_faces` false every triangle is drawn as a 2D map's
    // caster pass draws it (ShadowMap2D::render), so a layer holds bit for bit the depth a
    // 2D map of the same frustum would.
    Counts render_layers(const GladGLContext& gl, const antumbra_scene_data& scene,
                         const std::vector<LayerDraw>& draws, const BiasSettings& bias, gl::PassProfiler& profiler,
                         bool cull_closed_back_faces = true);

    // Binds the array with its comparison sampler (bilinear; border = nothing there) to
    // `compare_unit`, and, when `depth_unit` >= 0, the same texture with a plain nearest
    // sampler to `depth_unit` (for reading stored depth, e.g. a blocker search).
    void bind_for_lookup(const GladGLContext& gl, GLuint compare_unit, int depth_unit = -1) const;

    bool allocated() const { return bool(texture_); }
    uint64_t memory_bytes() const;
    int resolution() const { return resolution_; }
    int layers() const { return layers_; }
    DepthFormat format() const { return format_; }
    GLuint texture() const { return texture_.get(); }

private:
    bool build_program(const GladGLContext& gl, std::string& error);

    gl::Texture texture_;
    gl::Framebuffer fbo_;
    gl::Sampler compare_;
    gl::Sampler depth_;
    gl::Program program_;
    gl::Buffer entries_;
    CasterGeometry geometry_;
    int resolution_ = 0;
    int layers_ = 0;
    DepthFormat format_ = DepthFormat::depth32f;
};

}  // namespace antumbra::shadow
