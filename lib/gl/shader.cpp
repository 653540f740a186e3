#include "gl/shader.hpp"

namespace antumbra::gl {

const char* const kFullscreenVertexShader = R"(
out vec2 v_uv;
void main() {
    vec2 p = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);
    v_uv = p * 0.5 + 0.5;
    gl_Position = vec4(p, 0.0, 1.0);
}
)";

namespace {
const char* stage_name(GLenum stage) {
    switch (stage) {
    case GL_VERTEX_SHADER: return "vertex";
    case GL_FRAGMENT_SHADER: return "fragment";
    case GL_GEOMETRY_SHADER: return "geometry";
    case GL_COMPUTE_SHADER: return "compute";
    case GL_TESS_CONTROL_SHADER: return "tessellation control";
    case GL_TESS_EVALUATION_SHADER: return "tessellation evaluation";
    default: return "unknown";
    }
}
}  // namespace

Program build_program(const GladGLContext& gl, const std::vector<ShaderStage>& stages,
                      const std::string& prelude, std::string& error) {
    Program program(gl, gl.CreateProgram());
    std::vector<GLuint> shaders;
    bool ok = true;
    for (const ShaderStage& s : stages) {
        const std::string text = "#version 450 core\n" + prelude + "\n#line 1\n" + s.source;
        const GLuint shader = gl.CreateShader(s.stage);
        const char* src = text.c_str();
        gl.ShaderSource(shader, 1, &src, nullptr);
        gl.CompileShader(shader);
        GLint status = 0;
        gl.GetShaderiv(shader, GL_COMPILE_STATUS, &status);
        if (!status) {
            GLint len = 0;
            gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &len);
            std::string log(static_cast<size_t>(len > 0 ? len : 1), '\0');
            gl.GetShaderInfoLog(shader, len, nullptr, log.data());
            error = std::string(stage_name(s.stage)) + " shader failed to compile: " + log.c_str();
            ok = false;
        }
        shaders.push_back(shader);
        gl.AttachShader(program.get(), shader);
        if (!ok) break;
    }
    if (ok) {
        gl.LinkProgram(program.get());
        GLint status = 0;
        gl.GetProgramiv(program.get(), GL_LINK_STATUS, &status);
        if (!status) {
            GLint len = 0;
            gl.GetProgramiv(program.get(), GL_INFO_LOG_LENGTH, &len);
            std::string log(static_cast<size_t>(len > 0 ? len : 1), '\0');
            gl.GetProgramInfoLog(program.get(), len, nullptr, log.data());
            error = std::string("program failed to link: ") + log.c_str();
            ok = false;
        }
    }
    for (GLuint s : shaders) {
        gl.DetachShader(program.get(), s);
        gl.DeleteShader(s);
    }
    if (!ok) program.reset();
    return program;
}

bool build_programs(const GladGLContext& gl, std::vector<ProgramJob>& jobs, std::string& error) {
    for (ProgramJob& job : jobs) {
        std::string why;
        *job.program = build_program(gl, job.stages, job.prelude, why);
        if (!*job.program) {
            error = std::string("the ") + job.name + " program: " + why;
            for (ProgramJob& j : jobs) j.program->reset();
            return false;
        }
    }
    return true;
}

}  // namespace antumbra::gl
