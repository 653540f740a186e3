// The screen pass of the cubemap technique (the resolve of lib/shadow/map_technique.hpp):
// per host pixel, reconstruct the surface, test the range, move the receiver by the bias,
// and filter the cube map in direction space.
#pragma once

#include "shadow/batch_resolve.hpp"
#include "shadow/params.hpp"
#include "shadow/shadow_map_cube.hpp"

#include <antumbra/plugin.h>

#include <vector>

namespace antumbra::cubemap {

// GLSL: surface_visibility() over kGlslLookupCube (static).
extern const char* const kCubeResolveSurface;

// kCubeResolveSurface's LIGHT_UNIFORMs (shadow/batch_resolve.hpp).
extern const std::vector<shadow::LightUniform> kCubeResolveLightUniforms;

// Its uniforms and the lookup's, with `map` bound (null when nothing can shadow: then only
// the range decides). `light_index` < 0: a single render's program, the map on
// kUnitShadowMap; else light `light_index` of a batch program, on kUnitShadowMap + index.
void set_cube_resolve_uniforms(const GladGLContext& gl, GLuint program, const antumbra_call& call,
                               const shadow::MapSettings& settings, const shadow::CubeLight& light,
                               const shadow::CubeShadowMap* map, int light_index = -1);

}  // namespace antumbra::cubemap
