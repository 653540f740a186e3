// GLSL shared by the screen passes of every shadow-map technique, as source strings a
// plugin concatenates into its own fragment shader (after build_program's #version):
//
//   kGlslScreenFrame     the host's frame: view-space position from its depth texture
//                        (either depth convention, finite or infinite far), background
//                        test, receiver normal (host normals or reconstructed from depth)
//   kGlslReceiverOffset  the screen-pass bias (towards the light, along the normal)
//   kGlslFilterKernels   none / PCF K x K / Poisson, written against `float
//                        shadow_tap(vec2 texel_position)`, which a lookup below defines
//   kGlslLookup2D        a 2D map: light clip from view space, receiver-plane depth
//   kGlslLookupCube      a cube map of light distance: direction-space taps on the face
//                        grid, exact receiver-plane distance per tap, seamless borders
//
// The C++ side that sets their uniforms is screen_frame.hpp (frame) and the plugins.
#pragma once

namespace antumbra::shadow {

extern const char* const kGlslScreenFrame;
extern const char* const kGlslReceiverOffset;
extern const char* const kGlslFilterKernels;
extern const char* const kGlslLookup2D;
extern const char* const kGlslLookupCube;

// Texture units the screen passes use (within the default state scope of 8 units).
constexpr int kUnitSceneDepth = 0;
constexpr int kUnitSceneNormals = 1;
constexpr int kUnitShadowMap = 2;

}  // namespace antumbra::shadow
