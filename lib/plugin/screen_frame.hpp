// The screen frame: the host's frame as a screen pass reads it. Any technique that works
// per host pixel starts from it (shadow-map resolves, volumes' light pass, SSAO, the
// hybrid's classifier).
//
//   kGlslScreenFrame  GLSL (after build_program's #version): view-space position from the
//                     host's depth texture (either depth convention, finite or infinite
//                     far, perspective or orthographic), background test, receiver normal
//                     (the host's normals when it gave them, else reconstructed from depth
//                     on the side of the same surface), interleaved gradient noise
//   ScreenFrame       binds the host's depth (and normals) to kUnitSceneDepth and
//                     kUnitSceneNormals through sampler objects of its own (the host's
//                     texture parameters stay as they are) and sets the GLSL's uniforms
//
// Context rule: bind() runs inside a plugin call (the state scope restores the units and
// samplers); the sampler lives as long as the ScreenFrame. The host's textures are only
// read, and only during the call.
#pragma once

#include "gl/objects.hpp"

#include <antumbra/plugin.h>

namespace antumbra::plugin {

extern const char* const kGlslScreenFrame;

// Texture units kGlslScreenFrame reads (within the default state scope of 8 units).
constexpr int kUnitSceneDepth = 0;
constexpr int kUnitSceneNormals = 1;

class ScreenFrame {
public:
    // Binds textures and sets the kGlslScreenFrame uniforms of `program` for `frame`.
    void bind(const GladGLContext& gl, GLuint program, const antumbra_plugin_frame& frame);

private:
    gl::Sampler nearest_;
};

}  // namespace antumbra::plugin
