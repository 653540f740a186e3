// The screen pass of the shadowmap technique (the resolve of lib/shadow/map_technique.hpp):
// per host pixel, reconstruct the surface, test the spot cone and range, move the receiver
// by the bias, and filter the 2D map.
#pragma once

#include "shadow/batch_resolve.hpp"
#include "shadow/light_space.hpp"
#include "shadow/shadow_map_2d.hpp"

#include <antumbra/plugin.h>

#include <vector>

namespace antumbra::shadowmap {

// GLSL: surface_visibility() over kGlslLookup2D (static).
extern const char* const kResolveSurface;

// kResolveSurface's LIGHT_UNIFORMs (shadow/batch_resolve.hpp).
extern const std::vector<shadow::LightUniform> kResolveLightUniforms;

// The uniforms kResolveSurface and the lookup read, and `map` bound (null: nothing can
// shadow; then only the cone and range decide). `light_index` < 0: a single render's
// program, the map on kUnitShadowMap; else light `light_index` of a batch program, the map
// on kUnitShadowMap + light_index.
void set_resolve_uniforms(const GladGLContext& gl, GLuint program, const antumbra_call& call,
                          const shadow::LightSpace& light, const shadow::ShadowMap2D* map, int light_index = -1);

}  // namespace antumbra::shadowmap
