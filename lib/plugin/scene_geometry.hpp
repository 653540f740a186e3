// Drawing the scene's meshes from the library's own GL buffers (antumbra_mesh_data), with
// a vertex array of the technique's own: what a shadow pass draws casters with and a
// depth layer draws receivers with.
#pragma once

#include "gl/objects.hpp"
#include "gl/profiler.hpp"

#include <antumbra/plugin.h>

#include <cstdint>

namespace antumbra::plugin {

class SceneGeometry {
public:
    // Binds the vertex array with `mesh`'s positions (attribute 0, vec3) and indices.
    void bind(const GladGLContext& gl, const antumbra_mesh_data& mesh);
    // One indexed draw of the bound mesh's triangles (counted by `profiler`).
    void draw(const GladGLContext& gl, const antumbra_mesh_data& mesh, gl::PassProfiler& profiler) const;

private:
    gl::VertexArray vao_;
};

}  // namespace antumbra::plugin
