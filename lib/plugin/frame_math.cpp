#include "plugin/frame_math.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <cstring>

namespace antumbra::plugin {

glm::dmat4 to_dmat4(const double m[16]) {
    glm::dmat4 r;
    std::memcpy(glm::value_ptr(r), m, sizeof(double) * 16);
    return r;
}

bool is_reversed_depth(const glm::dmat4& p) {
    // Window depth is monotonic in view distance; compare two points in front of the camera.
    auto depth = [&](double distance) {
        const glm::dvec4 c = p * glm::dvec4(0.0, 0.0, -distance, 1.0);
        return c.z / c.w;
    };
    return depth(2.0) < depth(1.0);
}

bool is_orthographic(const glm::dmat4& p) { return p[0][3] == 0.0 && p[1][3] == 0.0 && p[2][3] == 0.0; }

void set_uniform(const GladGLContext& gl, GLuint program, const char* name, const glm::dmat4& m) {
    const glm::mat4 f(m);
    gl.ProgramUniformMatrix4fv(program, gl.GetUniformLocation(program, name), 1, GL_FALSE, glm::value_ptr(f));
}
void set_uniform(const GladGLContext& gl, GLuint program, const char* name, const glm::dmat3& m) {
    const glm::mat3 f(m);
    gl.ProgramUniformMatrix3fv(program, gl.GetUniformLocation(program, name), 1, GL_FALSE, glm::value_ptr(f));
}
void set_uniform(const GladGLContext& gl, GLuint program, const char* name, const glm::dvec3& v) {
    gl.ProgramUniform3f(program, gl.GetUniformLocation(program, name), float(v.x), float(v.y), float(v.z));
}
void set_uniform(const GladGLContext& gl, GLuint program, const char* name, double v) {
    gl.ProgramUniform1f(program, gl.GetUniformLocation(program, name), float(v));
}
void set_uniform(const GladGLContext& gl, GLuint program, const char* name, int v) {
    gl.ProgramUniform1i(program, gl.GetUniformLocation(program, name), v);
}

}  // namespace antumbra::plugin
