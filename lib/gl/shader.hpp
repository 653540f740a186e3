// Compiling and linking GLSL programs, with the compiler's log in the error message.
#pragma once

#include "gl/objects.hpp"

#include <string>
#include <vector>

namespace antumbra::gl {

struct ShaderStage {
    GLenum stage;       // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, ...
    std::string source; // without #version: build_program() prepends "#version 450 core"
};

// Builds a program from stages; `prelude` (defines, shared GLSL) goes after #version in
// every stage. Returns an empty Program and sets `error` (stage name and log) on failure.
Program build_program(const GladGLContext& gl, const std::vector<ShaderStage>& stages,
                      const std::string& prelude, std::string& error);

// One program of a set a technique builds together.
struct ProgramJob {
    Program* program;
    const char* name;  // for the error message: "the <name> program: <log>"
    std::vector<ShaderStage> stages;
    std::string prelude;
};

// Builds every job's program; on the first failure resets them all, sets `error` and
// returns false, so a technique holds either all of its programs or none.
bool build_programs(const GladGLContext& gl, std::vector<ProgramJob>& jobs, std::string& error);

// A vertex shader drawing one triangle that covers the viewport (glDrawArrays(GL_TRIANGLES,
// 0, 3) with an empty VAO); it writes `out vec2 v_uv` in [0, 1] over the viewport.
extern const char* const kFullscreenVertexShader;

}  // namespace antumbra::gl
