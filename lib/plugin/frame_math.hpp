// The frame's matrices as the shadow code uses them: double precision, and what they say
// about the depth convention.
#pragma once

#include <antumbra/antumbra.h>
#include <glad/gl.h>

#include <glm/glm.hpp>

namespace antumbra::plugin {

glm::dmat4 to_dmat4(const double m[16]);

// True when the projection maps the far plane to window depth 0 (reversed-Z): then the
// background (cleared) depth is 0, else 1.
bool is_reversed_depth(const glm::dmat4& projection);
bool is_orthographic(const glm::dmat4& projection);

// glProgramUniform wrappers converting double matrices to float at the last moment.
void set_uniform(const GladGLContext& gl, GLuint program, const char* name, const glm::dmat4& m);
void set_uniform(const GladGLContext& gl, GLuint program, const char* name, const glm::dmat3& m);
void set_uniform(const GladGLContext& gl, GLuint program, const char* name, const glm::dvec3& v);
void set_uniform(const GladGLContext& gl, GLuint program, const char* name, double v);
void set_uniform(const GladGLContext& gl, GLuint program, const char* name, int v);

}  // namespace antumbra::plugin
