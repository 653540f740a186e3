// The screen pass of the cubemap technique (the resolve of lib/shadow/map_technique.hpp):
// per host pixel, reconstruct the surface, test the range, move the receiver by the bias,
// and filter the cube map in direction space.
#pragma once

#include "shadow/params.hpp"
#include "shadow/shadow_map_cube.hpp"

#include <antumbra/plugin.h>

namespace antumbra::cubemap {

// GLSL: surface_visibility() over kGlslLookupCube (static).
extern const char* const kCubeResolveSurface;

// Its uniforms and the lookup's, with `map` bound (null when nothing can shadow: then only
// the range decides).
void set_cube_resolve_uniforms(const GladGLContext& gl, GLuint program, const antumbra_call& call,
                               const shadow::MapSettings& settings, const shadow::CubeLight& light,
                               const shadow::CubeShadowMap* map);

}  // namespace antumbra::cubemap
