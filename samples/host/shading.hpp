// Blinn-Phong shading of a G-buffer that consumes antumbra's visibility mask: the host's
// lighting, which does not change whichever technique produced the mask.
#pragma once

#include "host/gbuffer.hpp"

namespace antumbra::host {

class Shader {
public:
    explicit Shader(const GladGLContext& gl);
    // Shades `target` into target.color() for one light. `visibility` is a texture whose red
    // channel is the light's visibility (0 = no mask: fully lit). `ambient_occlusion` (0 =
    // none) scales the ambient term.
    void shade(const GBuffer& target, const Camera& camera, const antumbra_light_desc& light,
               GLuint visibility, GLuint ambient_occlusion = 0) const;

private:
    const GladGLContext& gl_;
    gl::Program program_;
    gl::VertexArray empty_vao_;
    gl::Framebuffer fbo_;
};

}  // namespace antumbra::host
