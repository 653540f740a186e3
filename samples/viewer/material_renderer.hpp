// The viewer's G-buffer pass: the host's targets (depth-stencil, normals, ids, albedo:
// what antumbra is handed) filled with glTF materials: base colour factor times the base
// colour texture (sRGB, mipmapped, TEXCOORD_0) into albedo, metallic and roughness into a
// material target of the viewer's own.
#pragma once

#include "host/camera.hpp"
#include "host/gbuffer.hpp"
#include "host/scene.hpp"

#include "gl/objects.hpp"

#include <vector>

namespace viewer {

class MaterialRenderer {
public:
    MaterialRenderer(const GladGLContext& gl, const antumbra::host::Scene& scene);

    // (Re)binds the targets of `gbuffer` (call after it is re-made) and makes the material
    // target its size.
    void attach(const antumbra::host::GBuffer& gbuffer);
    // Clears and fills every target for `camera`, as SceneRenderer::draw_gbuffer does.
    void draw(const antumbra::host::Camera& camera) const;
    // RG8: metallic, roughness.
    GLuint material() const { return material_.get(); }

private:
    struct GpuMesh {
        antumbra::host::MeshBuffers buffers;  // positions (0), normals (1), indices
        antumbra::gl::Buffer uvs;             // attribute 2 when the mesh has TEXCOORD_0
        bool has_uvs = false;
    };
    const GladGLContext& gl_;
    const antumbra::host::Scene& scene_;
    std::vector<GpuMesh> meshes_;
    std::vector<antumbra::gl::Texture> textures_;
    antumbra::gl::Program program_;
    antumbra::gl::Framebuffer fbo_;
    antumbra::gl::Texture material_;
    int width_ = 0, height_ = 0;
};

}  // namespace viewer
