// Shadow-map bias: how a technique keeps a surface from shadowing itself ("acne") without
// detaching shadows from their casters ("peter panning"). Amounts are in shadow-map
// texels (the world size of one texel at the receiver), so one setting suits every scene
// scale and resolution.
//
//   constant       the receiver is moved towards the light by constant_bias texels
//   slope_scaled   casters are pushed away from the light by slope_bias times their depth
//                  slope (glPolygonOffset), i.e. by what one texel spans on that surface
//   normal_offset  the receiver is moved along its normal by normal_offset texels, scaled
//                  by sin(angle to the light): none when it faces the light
//   back_faces     closed meshes cast from their back faces only; open meshes (which have
//                  no back to cast from) cast both sides with the slope-scaled offset
//
// Every mode also gets kDepthUnits steps of polygon offset (depth quantisation), a move of
// kReceiverFloorTexels towards the light (what meshes approximating curved surfaces vary
// by between a filter's taps, and distance maps' curvature), and the filters'
// receiver-plane depth: wide kernels compare against the receiver's plane where it comes
// nearer the light, so they need no more bias than a single tap.
#pragma once

#include <antumbra/plugin.h>

namespace antumbra::shadow {

enum class BiasMode : int { constant = 0, slope_scaled = 1, normal_offset = 2, back_faces = 3 };

struct BiasSettings {
    BiasMode mode = BiasMode::slope_scaled;
    double constant_texels = 1.0;
    double slope_factor = 1.5;
    double normal_offset_texels = 1.0;
};

// Polygon offset units every caster pass adds, whatever the mode.
constexpr double kDepthUnits = 2.0;
// Texels every receiver moves towards the light, whatever the mode.
constexpr double kReceiverFloorTexels = 0.25;

// How one mesh is rasterised into the map.
struct CasterRaster {
    double offset_factor = 0.0;  // glPolygonOffset(factor, units), in "away from the light"
    double offset_units = 0.0;   // terms: negate both for reversed depth
    bool cull_front_faces = false;
};
CasterRaster caster_raster(const BiasSettings& bias, uint32_t mesh_flags);

// What the screen pass moves each receiver by, in texels.
struct ReceiverOffset {
    double towards_light = 0.0;
    double along_normal = 0.0;
};
ReceiverOffset receiver_offset(const BiasSettings& bias);

}  // namespace antumbra::shadow
