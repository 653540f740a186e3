#include "plugin/scene_geometry.hpp"

namespace antumbra::plugin {

void SceneGeometry::bind(const GladGLContext& gl, const antumbra_mesh_data& mesh) {
    if (!vao_) {
        vao_ = gl::make_vertex_array(gl);
        gl.VertexArrayAttribFormat(vao_.get(), 0, 3, GL_FLOAT, GL_FALSE, 0);
        gl.VertexArrayAttribBinding(vao_.get(), 0, 0);
        gl.EnableVertexArrayAttrib(vao_.get(), 0);
    }
    gl.VertexArrayVertexBuffer(vao_.get(), 0, mesh.position_buffer, 0, 12);
    gl.VertexArrayElementBuffer(vao_.get(), mesh.index_buffer);
    gl.BindVertexArray(vao_.get());
}

void SceneGeometry::draw(const GladGLContext& gl, const antumbra_mesh_data& mesh, gl::PassProfiler& profiler) const {
    gl.DrawElements(GL_TRIANGLES, GLsizei(mesh.triangle_count * 3), GL_UNSIGNED_INT, nullptr);
    profiler.count_draw(mesh.triangle_count);
}

}  // namespace antumbra::plugin
