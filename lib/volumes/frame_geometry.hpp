// The CPU side of a shadow-volume frame, in double precision: the host's depth convention,
// camera-relative matrices, the light in an instance's object space, and the conservative
// test that decides, per instance, whether z-pass can be trusted (the automatic mode).
// Everything here is plain math on the frame and the scene arrays: no GL, so tests can
// check it directly.
#pragma once

#include "plugin/frame_math.hpp"

#include <antumbra/plugin.h>

#include <glm/glm.hpp>

namespace antumbra::volumes {

// The matrix conversion and projection tests every shadow technique shares.
using plugin::is_orthographic;
using plugin::to_dmat4;

// How the host's depth buffer is laid out. Derived from the projection matrix itself (depth
// decreasing with distance = reversed-Z) and frame.depth_range (the clip control), so a
// ZERO_TO_ONE host with a conventional projection is handled as well as reversed-Z.
struct DepthConvention {
    bool zero_to_one = false;  // glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE)
    bool reversed = false;     // nearer surfaces have larger depth: depth test GREATER
    float background = 1.0f;   // window depth of pixels where nothing was drawn
    float far_ndc = 1.0f;      // NDC z that lands on `background`
    float near_ndc = -1.0f;    // NDC z of the near plane
};
DepthConvention depth_convention(const antumbra_plugin_frame& frame);

// Where a z-pass count starts: with depth clamping on (always, in this plugin) nothing is
// clipped at the near plane, so the counting ray starts at the eye; the region also covers
// the near-plane rectangle in case a driver clips there anyway. Kept as a bounding sphere.
struct EyeRegion {
    glm::dvec3 center{0.0};
    double radius = 0.0;
};
EyeRegion eye_region(const glm::dmat4& view, const glm::dmat4& projection, const DepthConvention& depth);

// Whether some point of the eye region may lie inside the shadow volume cast by anything
// inside the world box [box_min, box_max] from `light`. Conservative: false means no ray from
// the light through the box reaches the region, so z-pass counts that box's volumes exactly.
bool eye_may_be_in_shadow_of(const EyeRegion& eye, const antumbra_plugin_light_desc& light, const glm::dvec3& box_min,
                             const glm::dvec3& box_max);

// Whether a point or spot light may lie inside the world box (where a closed mesh's
// light-facing triangles alone would not bound its shadow).
bool light_may_be_inside(const antumbra_plugin_light_desc& light, const glm::dvec3& box_min, const glm::dvec3& box_max);

// The light as the volume shaders take it, in an instance's object space: xyz = position
// (w = 1) or the direction light travels (w = 0).
glm::vec4 light_in_object_space(const antumbra_plugin_light_desc& light, const glm::dmat4& model);

// Object-space length that carries any point of the scene box out of it, for hosts whose
// projection is not perspective (where vertices at infinity do not rasterize as volumes).
double finite_extrusion_length(const glm::dmat4& model, const double scene_min[3], const double scene_max[3]);

// The stencil bits a count may use: the lowest contiguous run of granted bits from bit 0
// (counts are kept modulo 2^k of this run), 0 when bit 0 is not granted.
uint32_t counting_bits(uint32_t stencil_mask);

}  // namespace antumbra::volumes
