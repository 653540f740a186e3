// Reading N shadow maps of a ShadowMapArray from one texture unit in a screen pass: the
// GLSL (kGlslLookupArray) and the per-layer data it reads from a storage buffer. Any
// number of maps per pass, with no per-map uniform or texture unit.
//
// kGlslLookupArray declares, for layer i:
//   vec4  layer_clip(i, p)             light clip of view-space point p
//   vec3  layer_map_position(i, clip)  (texel x, texel y, window depth)
//   float layer_texel_world(i, clip)   world (= view) size of one texel at that point
//   float layer_compare(i, texel, ref) one bilinear depth comparison (1 = lit)
//   float layer_stored_depth(i, texel) the stored depth, nearest texel (unit 3 bound)
//   float layer_distance(i, depth)     view distance along the map's axis of a window depth
//   MapLayer u_map_layers[i]           origin (view-space light point), facing, near/far
// It depends on no other shared GLSL.
#pragma once

#include "shadow/light_space.hpp"

#include "gl/objects.hpp"
#include "gl/stream_buffer.hpp"

#include <glm/glm.hpp>

#include <vector>

namespace antumbra::shadow {

extern const char* const kGlslLookupArray;

// Units and bindings the lookup reads (within the default state scope).
constexpr int kUnitShadowArray = 2;        // sampler2DArrayShadow
constexpr int kUnitShadowArrayDepth = 3;   // sampler2DArray of the same texture
constexpr int kBindingMapLayers = 1;       // SSBO of MapLayer

// One layer as the screen pass sees it, in the camera's view space.
struct MapLayerInfo {
    LightSpace light;              // the layer's frustum (world -> light clip)
    glm::dvec3 origin{0.0};        // world position the map looks from
    glm::dvec3 facing{0.0};        // world unit direction (e.g. the emitting normal), or 0
};

// The layers' data in a storage buffer of its own. Each upload goes to a region no queued
// draw reads (gl::StreamBuffer), so a technique may upload per light or per frame while
// the previous light's resolve is still queued; bind() binds the latest upload, which
// stays valid for every draw issued before the next upload.
class MapLayerBuffer {
public:
    // Converts each layer to the camera's view space (matrices formed in double) and
    // uploads them.
    void upload(const GladGLContext& gl, const std::vector<MapLayerInfo>& layers, const glm::dmat4& camera_view);
    void bind(const GladGLContext& gl) const;
    uint64_t gpu_bytes() const { return stream_.capacity_bytes(); }

private:
    gl::StreamBuffer stream_;
    gl::StreamBuffer::Range latest_;
};

}  // namespace antumbra::shadow
