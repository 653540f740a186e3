#include "shadow/screen_pass.hpp"

#include "plugin/frame_math.hpp"

namespace antumbra::shadow {

GLuint ScreenPass::begin(const GladGLContext& gl, const antumbra_plugin_frame& frame, const MapSettings& settings,
                         bool has_map, std::string& error, const char* variant) {
    const GLuint program = programs_.get(gl, settings, error, variant);
    if (!program) return 0;
    frame_.bind(gl, program, frame);
    plugin::set_uniform(gl, program, "u_has_map", has_map ? 1 : 0);
    return program;
}

GLuint ScreenPass::begin_sort(const GladGLContext& gl, const antumbra_plugin_frame& frame, const MapSettings& settings,
                              bool has_map, std::string& error, const char* variant) {
    const GLuint program = programs_.get_sort(gl, settings, error, variant);
    if (!program) return 0;
    frame_.bind(gl, program, frame);
    plugin::set_uniform(gl, program, "u_has_map", has_map ? 1 : 0);
    return program;
}

bool ScreenPass::finish_split(const GladGLContext& gl, const antumbra_plugin_frame& frame, GLuint sort, GLuint program,
                              const MapSettings& settings) {
    if (!split_.begin_sort(gl, frame)) return false;
    programs_.set_settings(gl, sort, settings);
    programs_.draw(gl, sort);
    split_.begin_full(gl);
    finish(gl, program, settings);
    split_.end(gl);
    return true;
}

void ScreenPass::finish(const GladGLContext& gl, GLuint program, const MapSettings& settings) {
    programs_.set_settings(gl, program, settings);
    programs_.draw(gl, program);
}

}  // namespace antumbra::shadow
