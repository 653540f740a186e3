// The host-facing side of light culling: asking what a render would skip, and the names of
// the reasons.
#include "core/internal.hpp"
#include "core/light_culling.hpp"
#include "core/plugin_views.hpp"

extern "C" {

ANTUMBRA_API const char* antumbra_skip_reason_name(antumbra_skip_reason reason) {
    switch (reason) {
    case ANTUMBRA_SKIP_NONE: return "none";
    case ANTUMBRA_SKIP_NO_SHADOWS: return "no_shadows";
    case ANTUMBRA_SKIP_OUT_OF_VIEW: return "out_of_view";
    case ANTUMBRA_SKIP_NO_CASTER: return "no_caster";
    default: return "unknown";
    }
}

ANTUMBRA_API antumbra_status antumbra_light_cull(antumbra_scene* scene, antumbra_light light,
                                                 const antumbra_frame_desc* frame, antumbra_skip_reason* out_reason) {
    const char* fn = "antumbra_light_cull";
    if (!scene) return antumbra::core::null_object(fn, "scene");
    antumbra_context& ctx = *scene->context;
    return antumbra::core::guarded(ctx, fn, [&]() -> antumbra_status {
        if (!frame || !out_reason) return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, std::string(fn) + ": frame and out_reason must not be NULL");
        if (antumbra_status st = antumbra::core::check_struct_size(ctx, std::string(fn) + ": frame", frame->struct_size,
                                                                   sizeof(antumbra_frame_desc)))
            return st;
        if (!antumbra::core::all_finite(frame->view, 16) || !antumbra::core::all_finite(frame->projection, 16))
            return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, std::string(fn) + ": frame->view or projection holds NaN or Inf");
        auto it = scene->lights.find(light.id);
        if (it == scene->lights.end())
            return ctx.fail(ANTUMBRA_ERROR_INVALID_HANDLE,
                            std::string(fn) + ": light " + std::to_string(light.id) + " is not in this scene");
        const antumbra_plugin_light view = antumbra::core::plugin_light(it->second.desc, it->second.id, it->second.generation);
        *out_reason = antumbra::core::cull_light(scene->plugin_view(), view.desc, frame->view, frame->projection,
                                                 frame->depth_range)
                          .reason;
        return ANTUMBRA_OK;
    });
}

}  // extern "C"
