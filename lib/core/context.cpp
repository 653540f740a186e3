#include "core/internal.hpp"

#include <antumbra/planner.h>

#include "gl/loader.hpp"

namespace {
// Failures of antumbra_context_create, and calls whose first argument is NULL, have no
// context to hold their message.
thread_local std::string g_create_error;
}  // namespace

namespace antumbra::core {

antumbra_status null_object(const char* function, const char* argument) {
    g_create_error = std::string(function) + ": " + argument + " is NULL";
    return ANTUMBRA_ERROR_INVALID_ARGUMENT;
}

}  // namespace antumbra::core

antumbra_status antumbra_context::fail(antumbra_status status, const std::string& message) {
    error = message;
    if (!quiet_failures) log(ANTUMBRA_LOG_ERROR, message);
    return status;
}

void antumbra_context::log(antumbra_log_level level, const std::string& message) const {
    if (log_fn) log_fn(log_user, level, message.c_str());
}

extern "C" {

ANTUMBRA_API antumbra_status antumbra_context_create(const antumbra_context_desc* desc,
                                                     antumbra_context** out_context) {
    if (!desc || !out_context) {
        g_create_error = "antumbra_context_create: desc and out_context must not be NULL";
        return ANTUMBRA_ERROR_INVALID_ARGUMENT;
    }
    if (!antumbra::core::struct_size_ok(desc->struct_size, sizeof(antumbra_context_desc),
                                        sizeof(antumbra_context_desc))) {
        g_create_error = "antumbra_context_create: desc->struct_size is " +
                         std::to_string(desc->struct_size) + ", expected " +
                         std::to_string(sizeof(antumbra_context_desc));
        return ANTUMBRA_ERROR_STRUCT_SIZE;
    }
    if (!desc->get_proc_address) {
        g_create_error = "antumbra_context_create: desc->get_proc_address is NULL";
        return ANTUMBRA_ERROR_INVALID_ARGUMENT;
    }
    if (desc->flags & ~uint32_t(ANTUMBRA_CONTEXT_CAPTURE_GL_DEBUG)) {
        g_create_error = "antumbra_context_create: unknown bits in desc->flags";
        return ANTUMBRA_ERROR_INVALID_ARGUMENT;
    }
    auto ctx = std::make_unique<antumbra_context>();
    std::string error;
    if (!antumbra::gl::load(ctx->gl, desc->get_proc_address, desc->get_proc_address_user, error)) {
        g_create_error = "antumbra_context_create: " + error;
        return ANTUMBRA_ERROR_UNSUPPORTED;
    }
    ctx->flags = desc->flags;
    ctx->get_proc_address = desc->get_proc_address;
    ctx->get_proc_address_user = desc->get_proc_address_user;
    ctx->log_fn = desc->log;
    ctx->log_user = desc->log_user;
    antumbra::core::create_gl_sentinel(*ctx);
    // Optional extensions are probed at run time (glad sets a flag per extension); say which
    // this context has, since techniques pick faster paths with them.
    const GladGLContext& gl = ctx->gl;
    const auto* renderer = reinterpret_cast<const char*>(gl.GetString(GL_RENDERER));
    std::string line = std::string("OpenGL ") + reinterpret_cast<const char*>(gl.GetString(GL_VERSION)) + " on " +
                       (renderer ? renderer : "?") + "; optional extensions:";
    const std::pair<const char*, int> optional[] = {
        {"GL_ARB_shader_viewport_layer_array", gl.ARB_shader_viewport_layer_array},
        {"GL_ARB_polygon_offset_clamp", gl.ARB_polygon_offset_clamp},
        {"GL_EXT_depth_bounds_test", gl.EXT_depth_bounds_test},
        {"GL_ARB_bindless_texture", gl.ARB_bindless_texture},
        {"GL_EXT_texture_filter_anisotropic", gl.EXT_texture_filter_anisotropic}};
    for (const auto& [name, present] : optional) line += std::string(" ") + name + (present ? "=yes" : "=no");
    ctx->log(ANTUMBRA_LOG_INFO, line);
    *out_context = ctx.release();
    return ANTUMBRA_OK;
}

ANTUMBRA_API void antumbra_context_destroy(antumbra_context* context) {
    if (!context) return;
    // Techniques first (they may hold GL objects referring to scene buffers), then scenes,
    // then the plugins whose code the techniques ran.
    // Planners first: they own techniques of their own.
    while (!context->planners.empty()) antumbra_planner_destroy(context->planners.back());
    while (!context->techniques.empty()) antumbra_technique_destroy(context->techniques.back());
    while (!context->scenes.empty()) antumbra_scene_destroy(context->scenes.back());
    for (auto& p : context->plugins) antumbra::core::unload_plugin(p.get());
    context->plugins.clear();
    antumbra::core::delete_gl_sentinel(*context);
    delete context;
}

ANTUMBRA_API const char* antumbra_get_error_message(const antumbra_context* context) {
    return context ? context->error.c_str() : g_create_error.c_str();
}

}  // extern "C"
