// The host's frame as the screen passes read it: its depth (and normals, when given) bound
// to the kGlslScreenFrame units through sampler objects of our own (the host's texture
// parameters stay as they are), and the uniforms that reconstruct view-space positions.
#pragma once

#include "gl/objects.hpp"

#include <antumbra/plugin.h>

namespace antumbra::shadow {

class ScreenFrame {
public:
    // Binds textures and sets the kGlslScreenFrame uniforms of `program` for `frame`.
    void bind(const GladGLContext& gl, GLuint program, const antumbra_plugin_frame& frame);

private:
    gl::Sampler nearest_;
};

}  // namespace antumbra::shadow
