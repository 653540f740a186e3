// GLSL shared by the screen passes of every shadow-map technique, as source strings a
// plugin concatenates into its own fragment shader (after build_program's #version and
// lib/plugin's kGlslScreenFrame, which they read):
//
//   kGlslVisibilityMain  main() of a map technique's screen pass: writes the visibility
//                        (1 on the background) and leaves the surface to the technique's
//                        `float surface_visibility(ivec2 px, float depth)`; declares
//                        u_has_map (0: no map, nothing can shadow)
//   kGlslVisibilitySortMain  main() of the sort pass of a split resolve (screen_split.hpp):
//                        writes what needs no map (1 on the background, 0 where the
//                        technique's surface_in_reach() is false) and marks the rest for
//                        the full pass; needs kGlslScreenSplit
//   kGlslReceiverOffset  the screen-pass bias (towards the light, along the normal)
//   kGlslFilterKernels   none / PCF K x K / Poisson, written against `float
//                        shadow_tap(vec2 texel_position)`, which a lookup below defines
//   kGlslLookup2D        a 2D map: light clip from view space, receiver-plane depth
//   kGlslLookupCube      a cube map of light distance: direction-space taps on the face
//                        grid, each tap's four texels compared one by one against the
//                        receiver plane's exact distance along that texel's centre ray
//                        (read with a nearest sampler, weighted bilinearly), continuing
//                        onto the neighbouring face past an edge
//
// The C++ side that sets their uniforms is screen_programs.hpp and the plugins.
#pragma once

#include "plugin/screen_frame.hpp"

namespace antumbra::shadow {

// The screen frame moved to lib/plugin; these names stay for the plugins still spelling
// them shadow:: (arealight, pcss, hybrid, ssao, lib/volumes). New code uses plugin::.
using plugin::kGlslScreenFrame;
using plugin::kUnitSceneDepth;
using plugin::kUnitSceneNormals;

extern const char* const kGlslVisibilityMain;
extern const char* const kGlslVisibilitySortMain;
extern const char* const kGlslReceiverOffset;
extern const char* const kGlslFilterKernels;
extern const char* const kGlslLookup2D;
extern const char* const kGlslLookupCube;

// The texture unit of the map (after the frame's 0 and 1; within the default state scope).
constexpr int kUnitShadowMap = 2;

}  // namespace antumbra::shadow
