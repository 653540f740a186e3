#include "shadow/screen_programs.hpp"

#include "plugin/frame_math.hpp"
#include "plugin/screen_split.hpp"
#include "shadow/glsl.hpp"

#include "gl/shader.hpp"

#include <glm/gtc/type_ptr.hpp>

namespace antumbra::shadow {

GLuint ScreenPrograms::get(const GladGLContext& gl, const MapSettings& settings, std::string& error,
                           const char* variant) {
    return get_with(programs_, kGlslVisibilityMain, gl, settings, error, variant);
}

GLuint ScreenPrograms::get_sort(const GladGLContext& gl, const MapSettings& settings, std::string& error,
                                const char* variant) {
    // Only the sort pass writes depth: the full program must keep its early depth test.
    return get_with(sort_programs_, std::string(plugin::kGlslScreenSplit) + kGlslVisibilitySortMain, gl, settings,
                    error, variant);
}

GLuint ScreenPrograms::get_with(std::map<Key, gl::Program>& programs, const std::string& main, const GladGLContext& gl,
                                const MapSettings& settings, std::string& error, const char* variant) {
    const int samples = settings.filter == Filter::poisson ? settings.poisson_samples : 0;
    const Key key = std::make_tuple(int(settings.filter), samples, std::string(variant));
    auto it = programs.find(key);
    if (it != programs.end()) return it->second.get();
    const std::string fragment = std::string(plugin::kGlslScreenFrame) + kGlslReceiverOffset + lookup_ + kGlslFilterKernels + main + surface_;
    gl::Program program = build(gl, fragment, filter_defines(settings.filter, samples) + variant, samples, error);
    if (!program) return 0;
    const GLuint name = program.get();
    programs.emplace(key, std::move(program));
    return name;
}

gl::Program ScreenPrograms::build(const GladGLContext& gl, const std::string& fragment, const std::string& defines,
                                  int poisson_samples, std::string& error, const char* vertex) {
    gl::Program program = gl::build_program(
        gl, {{GL_VERTEX_SHADER, vertex ? vertex : gl::kFullscreenVertexShader}, {GL_FRAGMENT_SHADER, fragment}},
        defines, error);
    if (program && poisson_samples > 0) {
        const std::vector<glm::vec2> disc = poisson_disc(poisson_samples);
        gl.ProgramUniform2fv(program.get(), gl.GetUniformLocation(program.get(), "u_poisson"), GLsizei(disc.size()),
                             glm::value_ptr(disc[0]));
    }
    return program;
}

void ScreenPrograms::set_settings(const GladGLContext& gl, GLuint program, const MapSettings& settings) {
    const ReceiverOffset offset = receiver_offset(settings.bias);
    plugin::set_uniform(gl, program, "u_offset_towards_light", offset.towards_light);
    plugin::set_uniform(gl, program, "u_offset_along_normal", offset.along_normal);
    if (settings.filter == Filter::poisson) plugin::set_uniform(gl, program, "u_filter_radius", settings.filter_radius);
}

void ScreenPrograms::draw(const GladGLContext& gl, GLuint program) {
    if (!empty_vao_) empty_vao_ = gl::make_vertex_array(gl);
    gl.UseProgram(program);
    gl.BindVertexArray(empty_vao_.get());
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace antumbra::shadow
