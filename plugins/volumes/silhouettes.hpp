// Silhouette extraction on the GPU, once per light and scene state: for each casting
// instance, one compute pass classifies every triangle as facing the light or not (and lists
// the casting ones as caps), and one pass over the mesh's unique edges sums each edge's
// multiplicity from its face references and appends |multiplicity| side-quad records. The
// records and their indirect draw commands stay in per-instance buffers until the light or
// the geometry changes, so rendering more views of the same light costs only the draws.
#pragma once

#include "cast_triangles.hpp"
#include "programs.hpp"

#include "gl/objects.hpp"
#include "gl/profiler.hpp"

#include <antumbra/plugin.h>

#include <cstdint>
#include <map>

namespace antumbra::volumes {

// Byte offsets of the indirect commands in a volume's command buffer: the side-quad records
// drawn as two triangles each (quads to two points at infinity, or a finite extrusion) or as
// one (a directional light extruded to infinity, where both far corners are one point), and
// the cap records (whose instance count, 1 or 2, the draw sets: far caps or none).
constexpr GLintptr kSixVerticesCommand = 0;
constexpr GLintptr kThreeVerticesCommand = 16;
constexpr GLintptr kCapsCommand = 32;
constexpr GLintptr kCapsInstanceCount = 36;

class Silhouettes {
public:
    struct Volume {
        gl::Buffer facing;    // uint per triangle: 1 = faces the light
        gl::Buffer records;   // uint per side quad: edge << 1 | (1 when it runs b -> a)
        gl::Buffer caps;      // uint per casting triangle: triangle << 1 | (1 when it faces away)
        gl::Buffer commands;  // three DrawArraysIndirectCommand (see the offsets above)
        uint32_t triangle_capacity = 0;
        uint32_t record_capacity = 0;
        bool all_faces = false;  // every triangle casts (open or non-manifold mesh, light inside its box)
        uint64_t bytes = 0;
    };

    // Extracts the volumes of every casting instance of the call's scene for its light.
    void extract(const GladGLContext& gl, gl::PassProfiler& profiler, const Programs& programs,
                 CastTriangles& lists, const antumbra_call& call);
    const Volume* find(uint32_t instance_id) const;
    uint64_t gpu_bytes() const;

private:
    Volume& volume_for(const GladGLContext& gl, uint32_t instance_id, const antumbra_mesh_data& mesh);
    // llvmpipe records a GL_TIME_ELAPSED query only around rasterization: a range of compute
    // dispatches alone reads 0 ms and leaves the next query's start unset (it then read about
    // 4e6 ms). A clear of a private 1x1 target at both ends of the timed pass anchors it.
    void clock_anchor(const GladGLContext& gl);

    std::map<uint32_t, Volume> volumes_;
    gl::Texture anchor_texture_;
    gl::Framebuffer anchor_fbo_;
};

// Whether every triangle of an instance casts (each oriented toward the light) rather than
// only its light-facing ones: needed unless the mesh is closed and the light outside it.
bool casts_with_all_faces(const antumbra_mesh_data& mesh, const antumbra_instance_data& instance,
                          const antumbra_plugin_light_desc& light);

// Work groups for `items` invocations of 64, spread over y past the 65535 limit of x.
void dispatch_for(const GladGLContext& gl, uint32_t items);

}  // namespace antumbra::volumes
