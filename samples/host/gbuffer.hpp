// The host side of a frame: the targets a host owns (depth-stencil, normals, surface ids,
// albedo), and a renderer that fills them from a host Scene. This is the part of an engine
// antumbra plugs into: everything here is the host's, handed to plugins by GL name.
#pragma once

#include "host/camera.hpp"
#include "host/scene.hpp"

#include "gl/objects.hpp"

#include <antumbra/antumbra.h>

#include <vector>

namespace antumbra::host {

struct GBufferOptions {
    GLenum depth_format = GL_DEPTH24_STENCIL8;  // or GL_DEPTH32F_STENCIL8, or a depth-only format
    GLenum output_format = GL_R32F;             // the visibility texture's format
};

class GBuffer {
public:
    GBuffer(const GladGLContext& gl, int width, int height, GBufferOptions options = {});

    int width() const { return width_; }
    int height() const { return height_; }
    GLuint framebuffer() const { return fbo_.get(); }
    GLuint depth_stencil() const { return depth_stencil_.get(); }  // 2D texture: depth (+ 8 stencil bits)
    GLuint normals() const { return normals_.get(); }              // RGBA16F world normals (signed)
    GLuint ids() const { return ids_.get(); }                      // RG32UI: instance + 1 (0 = none), primitive
    GLuint albedo() const { return albedo_.get(); }                // RGBA8
    GLuint visibility() const { return visibility_.get(); }        // output texture handed to plugins
    GLuint color() const { return color_.get(); }                  // RGBA8 shaded image

    // A frame description for antumbra with these targets and `camera`, covering
    // `viewport` (x, y, w, h; nullptr = the whole target).
    antumbra_frame_desc frame(const Camera& camera, uint32_t stencil_mask = 0xFF,
                              const int viewport[4] = nullptr) const;

private:
    const GladGLContext& gl_;
    int width_, height_;
    gl::Texture depth_stencil_, normals_, ids_, albedo_, visibility_, color_;
    gl::Framebuffer fbo_;
};

// A host mesh in GL buffers: positions at attribute 0, normals at 1, its indices bound.
struct MeshBuffers {
    gl::Buffer positions, normals, indices;
    gl::VertexArray vao;
    GLsizei index_count = 0;
};
MeshBuffers upload_mesh(const GladGLContext& gl, const Mesh& mesh);

// What every G-buffer pass into `framebuffer` starts with: no blend, scissor, culling
// (open meshes are seen from both sides) or stencil test; depth test and writes; the
// camera's clip control and depth function; colour attachment 1 (ids) cleared as unsigned
// integers, the others of the first `colour_attachments` as floats, depth to the camera's
// far value, stencil 0. end_gbuffer_pass puts back the defaults the host keeps between
// passes (clip control, depth function, no program, VAO or framebuffer).
void begin_gbuffer_pass(const GladGLContext& gl, GLuint framebuffer, const Camera& camera, int colour_attachments);
void end_gbuffer_pass(const GladGLContext& gl);

// Draws a host Scene: its own GL buffers and VAOs, a G-buffer pass, nothing of antumbra.
class SceneRenderer {
public:
    SceneRenderer(const GladGLContext& gl, const Scene& scene);

    // Clears and fills depth, stencil (0), normals, ids and albedo for `camera`, with the
    // camera's depth convention (clip control ZERO_TO_ONE for reversed-Z cameras), into
    // `viewport` (x, y, w, h; all zero = the whole target).
    void draw_gbuffer(const GBuffer& target, const Camera& camera, const int viewport[4] = nullptr) const;

    size_t triangle_count() const { return triangles_; }

private:
    const GladGLContext& gl_;
    const Scene& scene_;
    std::vector<MeshBuffers> meshes_;
    gl::Program program_;
    size_t triangles_ = 0;
};

}  // namespace antumbra::host
