// The GL state a caster is drawn into a depth map with, from its CasterRaster (bias.hpp):
// every map storage (2D, 2D array, cube) sets it the same way per caster.
#pragma once

#include "shadow/bias.hpp"

#include <glad/gl.h>

namespace antumbra::shadow {

// Culls front faces where the bias says casters cast from their back faces, else nothing.
void apply_caster_culling(const GladGLContext& gl, const CasterRaster& raster);

// The culling above plus glPolygonOffset. The offset's terms are "away from the light",
// which is smaller depth with reversed depth, so both are negated then.
void apply_caster_raster(const GladGLContext& gl, const CasterRaster& raster, bool reversed_depth);

}  // namespace antumbra::shadow
