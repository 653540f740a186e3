// Technique instances: parameters checked against their declared ranges, and prepare/render
// calls validated before the plugin runs (so every plugin answers bad input the same way).
#include "core/internal.hpp"
#include "core/light_culling.hpp"
#include "core/plugin_views.hpp"
#include "core/skipped_output.hpp"

#include "gl/debug_capture.hpp"

#include <algorithm>
#include <cstdio>

namespace {

void host_log(const antumbra_host* host, antumbra_log_level level, const char* message) {
    if (!host || !message) return;
    const auto* t = static_cast<const antumbra_technique*>(host->host_data);
    t->context->log(level, std::string(t->plugin->api.name) + ": " + message);
}

void host_set_error(const antumbra_host* host, const char* message) {
    if (!host || !message) return;
    auto* t = static_cast<antumbra_technique*>(host->host_data);
    t->plugin_error = message;
}

// The library offers no extension to plugins yet; the slot exists so that one can be added
// (a light batch, cost hints) without a new interface version.
const void* host_get_extension(const antumbra_host* host, const char* id) {
    (void)host;
    (void)id;
    return nullptr;
}

antumbra_status create_instance(antumbra_technique& t) {
    t.plugin_error.clear();
    void* instance = nullptr;
    const antumbra_status st = t.plugin->api.create(&t.host, &instance);
    if (st != ANTUMBRA_OK || !instance) {
        const std::string why = t.plugin_error.empty() ? antumbra_status_name(st) : t.plugin_error;
        return t.context->fail(st != ANTUMBRA_OK ? st : antumbra_status(ANTUMBRA_ERROR_PLUGIN),
                               std::string("technique '") + t.plugin->api.name + "' could not be created: " + why);
    }
    t.instance = instance;
    // A fresh instance starts at the defaults; tell it about every value that differs. A
    // value it accepted before and refuses now leaves no half-configured instance behind.
    const antumbra_plugin_api& api = t.plugin->api;
    for (uint32_t i = 0; i < api.param_count; ++i) {
        if (t.params[i] == api.params[i].default_value) continue;
        t.plugin_error.clear();
        if (const antumbra_status refused = api.set_param(t.instance, api.params[i].id, t.params[i])) {
            const std::string why = t.plugin_error.empty() ? antumbra_status_name(refused) : t.plugin_error;
            api.destroy(t.instance);
            t.instance = nullptr;
            return t.context->fail(refused, std::string("technique '") + api.name + "' could not be re-created: " +
                                           api.params[i].name + " = " + std::to_string(t.params[i]) +
                                           " refused: " + why);
        }
    }
    return ANTUMBRA_OK;
}

int find_param_index(const antumbra_plugin_api& api, uint32_t id) {
    for (uint32_t i = 0; i < api.param_count; ++i)
        if (api.params[i].id == id) return static_cast<int>(i);
    return -1;
}

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

std::string handled_light_types(const antumbra_plugin_api& api) {
    std::string list;
    for (uint32_t t = 0; t < ANTUMBRA_LIGHT_TYPE_COUNT; ++t)
        if (api.light_types & ANTUMBRA_LIGHT_BIT(t))
            list += (list.empty() ? "" : ", ") + std::string(antumbra::core::light_type_name(t));
    return list;
}

}  // namespace

namespace antumbra::core {

antumbra_status ensure_instance(antumbra_technique& technique, const char* function) {
    if (!technique.recreate_pending) return ANTUMBRA_OK;
    if (technique.instance) technique.plugin->api.destroy(technique.instance);
    technique.instance = nullptr;
    // Stays pending until a re-create succeeds: a failed one is tried again next call.
    if (antumbra_status st = create_instance(technique)) return st;
    technique.recreate_pending = false;
    return replay_cache_budget(technique, function);
}

antumbra_plugin_light plugin_light_for(const antumbra_technique& technique, const Light& light) {
    // An invalidated light reaches the plugin under a new generation: every cache keyed on
    // the generation re-makes it. Sums of counters that only grow change whenever one does.
    uint64_t generation = light.generation + technique.invalidated_all;
    if (auto it = technique.invalidated_lights.find(light.id); it != technique.invalidated_lights.end())
        generation += it->second;
    return plugin_light(light.desc, light.id, generation);
}

antumbra_status run_call(antumbra_technique* technique, antumbra_scene* scene, antumbra_light light,
                         const antumbra_frame_desc* frame, antumbra_stats* stats, bool render, const char* fn) {
    if (!technique) return antumbra::core::null_object(fn, "technique");
    antumbra_context& ctx = *technique->context;
    if (!scene) return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, std::string(fn) + ": scene is NULL");
    if (scene->context != &ctx) {
        // Both hosts' contexts hear of it: the technique's and the scene's.
        const std::string message = std::string(fn) + ": the scene belongs to another antumbra context than the technique";
        scene->context->fail(ANTUMBRA_ERROR_INVALID_STATE, message);
        return ctx.fail(ANTUMBRA_ERROR_INVALID_STATE, message);
    }
    const antumbra_plugin_api& api = technique->plugin->api;
    if (stats)
        if (antumbra_status st = antumbra::core::check_struct_size(ctx, std::string(fn) + ": stats", stats->struct_size,
                                                                   sizeof(antumbra_stats)))
            return st;
    if (stats && (stats->flags & ~uint32_t(ANTUMBRA_STATS_GPU_TIME | ANTUMBRA_STATS_SAMPLES)))
        return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, std::string(fn) + ": unknown bits in stats->flags");

    const antumbra::core::Light* light_data = nullptr;
    if (light.id == 0) {
        if (!(api.light_types & ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_NONE)))
            return ctx.fail(ANTUMBRA_ERROR_INVALID_HANDLE,
                            std::string(fn) + ": technique '" + api.name + "' needs a light (light.id is 0)");
    } else {
        auto it = scene->lights.find(light.id);
        if (it == scene->lights.end())
            return ctx.fail(ANTUMBRA_ERROR_INVALID_HANDLE,
                            std::string(fn) + ": light " + std::to_string(light.id) + " is not in this scene");
        light_data = &it->second;
        if (!(api.light_types & ANTUMBRA_LIGHT_BIT(light_data->desc.type)))
            return ctx.fail(ANTUMBRA_ERROR_UNSUPPORTED, std::string(fn) + ": technique '" + api.name +
                                                            "' does not handle light type '" +
                                                            antumbra::core::light_type_name(light_data->desc.type) +
                                                            "' (it handles: " + handled_light_types(api) + ")");
    }
    if (antumbra_status st = antumbra::core::require_own_gl(ctx, fn)) return st;
    if (antumbra_status st = antumbra::core::validate_frame(ctx, api, frame, fn)) return st;
    antumbra::core::check_stencil_budget(*technique, *scene, light_data, *frame, fn);

    if (antumbra_status st = ensure_instance(*technique, fn)) return st;

    // The plugin sees frozen copies (plugin.h), never the host's growable structs.
    const antumbra_plugin_frame frame_view = antumbra::core::plugin_frame(*frame);
    antumbra_plugin_light light_view{};
    if (light_data) light_view = antumbra::core::plugin_light_for(*technique, *light_data);
    antumbra_plugin_stats stats_view{};
    if (stats) stats_view = antumbra::core::plugin_stats(*stats);

    const antumbra_scene_data* scene_view = &scene->plugin_view();
    antumbra::core::LightSceneView light_scene;
    antumbra_skip_reason skipped = ANTUMBRA_SKIP_NONE;
    if (light_data && technique->culling != ANTUMBRA_CULLING_OFF) {
        const antumbra::core::LightCull cull = antumbra::core::cull_light(
            *scene_view, light_view.desc, frame->view, frame->projection, frame->depth_range, technique->visible_depth);
        skipped = cull.reason != ANTUMBRA_SKIP_NONE ? cull.reason : technique->forced_skip;
        if (skipped != ANTUMBRA_SKIP_NONE && technique->culling != ANTUMBRA_CULLING_REACH) {
            if (render && technique->culling == ANTUMBRA_CULLING_WRITE_ONE)
                if (antumbra_status st = antumbra::core::write_visibility_one(ctx, *frame, fn)) return st;
            if (stats) {
                antumbra::core::copy_stats(antumbra::core::plugin_stats(*stats), *stats);
                stats->gpu_memory_bytes = technique->gpu_memory_bytes;
                stats->skipped = skipped;
            }
            return ANTUMBRA_OK;
        }
        if (skipped != ANTUMBRA_SKIP_NONE) antumbra::core::as_reach_only(light_view);
        // With the planner's depth bounds always the light's own view, so its generation does
        // not flip between the scene's and the view's as receivers hide and show.
        if (!cull.all_in_reach || technique->visible_depth) {
            antumbra::core::build_light_view(*scene_view, scene->mesh_generation, cull, light_scene);
            scene_view = &light_scene.data;
        }
    }

    antumbra_call call{};
    call.scene = scene_view;
    call.light = light_data ? &light_view : nullptr;
    call.frame = &frame_view;
    call.stats = stats ? &stats_view : nullptr;
    call.params = technique->params.data();
    call.param_ids = technique->param_ids.data();
    call.param_count = static_cast<uint32_t>(technique->params.size());
    antumbra::core::v1::Call call_v1{call.scene, call.light, call.frame, call.stats, call.params};
    // Version-1 plugins were compiled against the shorter call: same views, no ids.
    const antumbra_call* plugin_call =
        api.interface_version >= 2 ? &call : reinterpret_cast<const antumbra_call*>(&call_v1);

    technique->plugin_error.clear();
    antumbra_status st;
    {
        antumbra::gl::DebugCapture capture(
            ctx.gl, (ctx.flags & ANTUMBRA_CONTEXT_CAPTURE_GL_DEBUG) != 0,
            [&ctx, &api](GLenum, GLenum type, GLenum, const char* message) {
                ctx.log(type == GL_DEBUG_TYPE_ERROR ? ANTUMBRA_LOG_ERROR : ANTUMBRA_LOG_DEBUG,
                        std::string("GL debug (") + api.name + "): " + message);
            });
        st = render ? api.render(technique->instance, plugin_call) : api.prepare(technique->instance, plugin_call);
    }
    if (stats) {
        antumbra::core::copy_stats(stats_view, *stats);
        technique->gpu_memory_bytes = stats->gpu_memory_bytes;
        stats->skipped = skipped;
    }
    if (st != ANTUMBRA_OK) {
        const std::string why = technique->plugin_error.empty() ? antumbra_status_name(st) : technique->plugin_error;
        return ctx.fail(st, std::string(fn) + ": technique '" + api.name + "': " + why);
    }
    return ANTUMBRA_OK;
}

}  // namespace antumbra::core

extern "C" {

ANTUMBRA_API antumbra_status antumbra_technique_create(antumbra_context* context, antumbra_plugin* plugin,
                                                       antumbra_technique** out_technique) {
    if (!context) return antumbra::core::null_object("antumbra_technique_create", "context");
    if (!plugin || !out_technique)
        return context->fail(ANTUMBRA_ERROR_INVALID_ARGUMENT,
                             "antumbra_technique_create: plugin and out_technique must not be NULL");
    if (plugin->context != context)
        return context->fail(ANTUMBRA_ERROR_INVALID_STATE, "antumbra_technique_create: plugin belongs to another context");
    if (antumbra_status st = antumbra::core::require_own_gl(*context, "antumbra_technique_create")) return st;
    auto t = std::make_unique<antumbra_technique>();
    t->context = context;
    t->plugin = plugin;
    t->host.struct_size = sizeof t->host;
    t->host.host_data = t.get();
    t->host.get_proc_address = context->get_proc_address;
    t->host.get_proc_address_user = context->get_proc_address_user;
    t->host.log = host_log;
    t->host.set_error = host_set_error;
    t->host.get_extension = host_get_extension;
    const antumbra_plugin_api& api = plugin->api;
    t->params.resize(api.param_count);
    t->param_ids.resize(api.param_count);
    for (uint32_t i = 0; i < api.param_count; ++i) {
        t->params[i] = api.params[i].default_value;
        t->param_ids[i] = api.params[i].id;
    }
    if (antumbra_status st = create_instance(*t)) return st;
    context->techniques.push_back(t.get());
    *out_technique = t.release();
    return ANTUMBRA_OK;
}

ANTUMBRA_API void antumbra_technique_destroy(antumbra_technique* technique) {
    if (!technique) return;
    if (technique->instance) technique->plugin->api.destroy(technique->instance);
    auto& list = technique->context->techniques;
    list.erase(std::remove(list.begin(), list.end(), technique), list.end());
    delete technique;
}

ANTUMBRA_API antumbra_plugin* antumbra_technique_plugin(const antumbra_technique* technique) {
    return technique ? technique->plugin : nullptr;
}

ANTUMBRA_API const void* antumbra_technique_get_extension(antumbra_technique* technique, const char* id,
                                                          void** out_instance) {
    if (out_instance) *out_instance = nullptr;
    if (!technique || !id || !out_instance) return nullptr;
    const antumbra_plugin_api& api = technique->plugin->api;
    if (!api.get_extension || !technique->instance) return nullptr;
    const void* ext = api.get_extension(technique->instance, id);
    if (ext) *out_instance = technique->instance;
    return ext;
}

ANTUMBRA_API antumbra_status antumbra_technique_get_param(const antumbra_technique* technique, uint32_t id,
                                                          double* out_value) {
    if (!technique) return antumbra::core::null_object("antumbra_technique_get_param", "technique");
    antumbra_context& ctx = *technique->context;
    if (!out_value) return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, "antumbra_technique_get_param: out_value is NULL");
    const int i = find_param_index(technique->plugin->api, id);
    if (i < 0)
        return ctx.fail(ANTUMBRA_ERROR_NOT_FOUND, std::string("technique '") + technique->plugin->api.name +
                                                      "' has no parameter id " + std::to_string(id));
    *out_value = technique->params[i];
    return ANTUMBRA_OK;
}

ANTUMBRA_API antumbra_status antumbra_technique_set_param(antumbra_technique* technique, uint32_t id, double value) {
    if (!technique) return antumbra::core::null_object("antumbra_technique_set_param", "technique");
    antumbra_context& ctx = *technique->context;
    const antumbra_plugin_api& api = technique->plugin->api;
    const int i = find_param_index(api, id);
    if (i < 0)
        return ctx.fail(ANTUMBRA_ERROR_NOT_FOUND,
                        std::string("technique '") + api.name + "' has no parameter id " + std::to_string(id));
    const antumbra_param_info& p = api.params[i];
    const std::string who = std::string(api.name) + "." + p.name + ": ";
    if (!std::isfinite(value)) return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, who + "value is NaN or Inf");
    if (p.type != ANTUMBRA_PARAM_FLOAT && std::floor(value) != value)
        return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, who + number(value) + " is not a whole number");
    if (value < p.min_value || value > p.max_value) {
        std::string range = "[" + number(p.min_value) + ", " + number(p.max_value) + "]";
        if (p.type == ANTUMBRA_PARAM_ENUM) {
            range += " (";
            for (uint32_t k = 0; k < p.enum_count; ++k) range += (k ? ", " : "") + std::to_string(k) + " = " + p.enum_labels[k];
            range += ")";
        }
        return ctx.fail(ANTUMBRA_ERROR_OUT_OF_RANGE, who + number(value) + " is outside " + range);
    }
    technique->plugin_error.clear();
    // Without an instance (a re-create failed) the value is stored and replayed at the next.
    if (antumbra_status st = technique->instance ? api.set_param(technique->instance, id, value) : antumbra_status(ANTUMBRA_OK)) {
        const std::string why = technique->plugin_error.empty() ? antumbra_status_name(st) : technique->plugin_error;
        return ctx.fail(st, who + "refused by the plugin: " + why);
    }
    technique->params[i] = value;
    if (p.flags & ANTUMBRA_PARAM_NEEDS_RECREATE) technique->recreate_pending = true;
    return ANTUMBRA_OK;
}

ANTUMBRA_API antumbra_status antumbra_technique_set_culling(antumbra_technique* technique, antumbra_culling culling) {
    if (!technique) return antumbra::core::null_object("antumbra_technique_set_culling", "technique");
    if (culling > ANTUMBRA_CULLING_OFF)
        return technique->context->fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, "antumbra_technique_set_culling: culling " +
                                                                             std::to_string(culling) +
                                                                             " is not an ANTUMBRA_CULLING_* value (0-3)");
    technique->culling = culling;
    return ANTUMBRA_OK;
}

ANTUMBRA_API antumbra_status antumbra_technique_prepare(antumbra_technique* technique, antumbra_scene* scene,
                                                        antumbra_light light, const antumbra_frame_desc* frame,
                                                        antumbra_stats* stats) {
    return antumbra::core::run_call(technique, scene, light, frame, stats, false, "antumbra_technique_prepare");
}

ANTUMBRA_API antumbra_status antumbra_technique_render(antumbra_technique* technique, antumbra_scene* scene,
                                                       antumbra_light light, const antumbra_frame_desc* frame,
                                                       antumbra_stats* stats) {
    return antumbra::core::run_call(technique, scene, light, frame, stats, true, "antumbra_technique_render");
}

}  // extern "C"
