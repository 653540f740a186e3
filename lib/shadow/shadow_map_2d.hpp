// A 2D shadow map: its depth texture, the caster pass that fills it from the scene, and
// the comparison sampler lookups use. Shared by every technique with a 2D map (shadowmap,
// and the hybrid and area-light techniques that build on it).
#pragma once

#include "shadow/bias.hpp"
#include "shadow/caster_geometry.hpp"
#include "shadow/depth_format.hpp"
#include "shadow/glsl.hpp"
#include "shadow/light_space.hpp"
#include "shadow/light_uniforms.hpp"
#include "shadow/shadow_map_array.hpp"

#include "gl/objects.hpp"
#include "gl/profiler.hpp"

#include <antumbra/plugin.h>

#include <memory>
#include <string>
#include <vector>

namespace antumbra::shadow {

class ShadowMap2D {
public:
    // The screen pass GLSL that reads this map (glsl.hpp).
    static constexpr const char* const& kGlslLookup = kGlslLookup2D;
    // Its per-light uniforms, for a batch of lights (batch_resolve.hpp).
    static inline const std::vector<LightUniform>& kLookupLightUniforms = kLookup2DLightUniforms;

    // (Re)allocates the texture for this size and format (nothing when unchanged, whether
    // the map has its own texture or is a layer of an array). Returns false with `error`
    // set when GL cannot make it.
    bool ensure(const GladGLContext& gl, int resolution, DepthFormat format, std::string& error);

    // Makes this map layer `layer` of `array` (allocated, of the map's resolution and
    // format), dropping its own texture: texture() becomes a 2D view of that layer, so
    // lookups and render() read and write the layer, and one layered caster pass over the
    // array (layered_maps.hpp) can fill it together with its other layers. The array lives
    // as long as a map uses one of its layers. False with `error` when GL cannot make it.
    bool use_layer(const GladGLContext& gl, std::shared_ptr<ShadowMapArray> array, int layer, std::string& error);
    // The array this map is a layer of (nullptr: its own texture), and which layer.
    ShadowMapArray* array() const { return array_.get(); }
    const std::shared_ptr<ShadowMapArray>& shared_array() const { return array_; }
    int layer() const { return layer_; }
    // Binds the array this map is a layer of with the map's comparison sampler to `unit`
    // (a batch's per-pixel light list reads every layer from one unit).
    void bind_array_for_lookup(const GladGLContext& gl, GLuint unit) const;

    // Clears the map and draws every casting instance whose bounds meet the light's
    // frustum and, with `may_cast` (one flag per scene instance, caster_cull.hpp), whose
    // flag is set. Leaves GL state for the caller's state guard to restore.
    struct Counts {
        uint32_t drawn = 0;
        uint32_t culled = 0;
    };
    Counts render(const GladGLContext& gl, const antumbra_scene_data& scene, const LightSpace& light,
                  const BiasSettings& bias, gl::PassProfiler& profiler,
                  const std::vector<bool>* may_cast = nullptr);

    // Binds the map and its comparison sampler (bilinear, LEQUAL or GEQUAL for reversed
    // depth, border = nothing there) to `unit`.
    void bind_for_lookup(const GladGLContext& gl, GLuint unit) const;

    bool allocated() const { return bool(texture_); }
    // The bytes of the storage the map holds: its texture, or the whole array it is a layer
    // of (shared with the array's other maps: count it once per storage()).
    uint64_t memory_bytes() const;
    uint64_t unshared_bytes() const { return 0; }  // nothing of its own beside that storage
    const void* storage() const { return array_ ? static_cast<const void*>(array_.get()) : this; }
    GLuint texture() const { return texture_.get(); }
    GLuint sampler() const { return compare_.get(); }
    int resolution() const { return resolution_; }
    DepthFormat format() const { return format_; }

private:
    bool build_program(const GladGLContext& gl, std::string& error);

    bool attach(const GladGLContext& gl, std::string& error);

    gl::Texture texture_;  // its own, or a view of layer_ of array_
    std::shared_ptr<ShadowMapArray> array_;
    int layer_ = -1;
    gl::Framebuffer fbo_;
    gl::Sampler compare_;
    gl::Program program_;
    CasterGeometry geometry_;
    int resolution_ = 0;
    DepthFormat format_ = DepthFormat::depth32f;
};

}  // namespace antumbra::shadow
