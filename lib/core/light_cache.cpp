// The per-light cache as the host sees it: a budget, invalidation and what the cache
// holds. Invalidation works for every plugin (a new generation in the light view the
// plugin gets, see plugin_light_for); budget and figures need "antumbra.light_cache/1".
#include "core/internal.hpp"

#include <antumbra/ext/light_cache.h>

namespace antumbra::core {

namespace {

const antumbra_ext_light_cache* cache_extension(const antumbra_technique& t) {
    const antumbra_plugin_api& api = t.plugin->api;
    if (!api.get_extension || !t.instance) return nullptr;
    return static_cast<const antumbra_ext_light_cache*>(api.get_extension(t.instance, ANTUMBRA_EXT_LIGHT_CACHE));
}

antumbra_status plugin_failed(antumbra_technique& t, antumbra_status st, const char* function) {
    const std::string why = t.plugin_error.empty() ? antumbra_status_name(st) : t.plugin_error;
    return t.context->fail(st, std::string(function) + ": technique '" + t.plugin->api.name + "': " + why);
}

}  // namespace

antumbra_status replay_cache_budget(antumbra_technique& t, const char* function) {
    const antumbra_ext_light_cache* ext = cache_extension(t);
    if (!ext || t.cache_budget_bytes == 0) return ANTUMBRA_OK;
    t.plugin_error.clear();
    if (antumbra_status st = ext->set_budget(t.instance, t.cache_budget_bytes)) return plugin_failed(t, st, function);
    return ANTUMBRA_OK;
}

}  // namespace antumbra::core

extern "C" {

ANTUMBRA_API antumbra_status antumbra_technique_set_cache_budget(antumbra_technique* technique,
                                                                 uint64_t budget_bytes) {
    constexpr const char* fn = "antumbra_technique_set_cache_budget";
    if (!technique) return antumbra::core::null_object(fn, "technique");
    if (antumbra_status st = antumbra::core::require_own_gl(*technique->context, fn)) return st;
    const antumbra_ext_light_cache* ext = antumbra::core::cache_extension(*technique);
    technique->plugin_error.clear();
    if (ext)
        if (antumbra_status st = ext->set_budget(technique->instance, budget_bytes))
            return antumbra::core::plugin_failed(*technique, st, fn);
    technique->cache_budget_bytes = budget_bytes;
    return ANTUMBRA_OK;
}

ANTUMBRA_API antumbra_status antumbra_technique_invalidate(antumbra_technique* technique, antumbra_scene* scene,
                                                           antumbra_light light) {
    constexpr const char* fn = "antumbra_technique_invalidate";
    if (!technique) return antumbra::core::null_object(fn, "technique");
    antumbra_context& ctx = *technique->context;
    if (!scene) return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, std::string(fn) + ": scene is NULL");
    if (scene->context != &ctx)
        return ctx.fail(ANTUMBRA_ERROR_INVALID_STATE,
                        std::string(fn) + ": the scene belongs to another antumbra context than the technique");
    if (light.id != 0 && scene->lights.find(light.id) == scene->lights.end())
        return ctx.fail(ANTUMBRA_ERROR_INVALID_HANDLE,
                        std::string(fn) + ": light " + std::to_string(light.id) + " is not in this scene");
    if (light.id == 0)
        ++technique->invalidated_all;
    else
        ++technique->invalidated_lights[light.id];
    if (const antumbra_ext_light_cache* ext = antumbra::core::cache_extension(*technique)) {
        technique->plugin_error.clear();
        if (antumbra_status st = ext->invalidate(technique->instance, light.id))
            return antumbra::core::plugin_failed(*technique, st, fn);
    }
    return ANTUMBRA_OK;
}

ANTUMBRA_API antumbra_status antumbra_technique_get_cache_info(const antumbra_technique* technique,
                                                               antumbra_cache_info* out_info) {
    constexpr const char* fn = "antumbra_technique_get_cache_info";
    if (!technique) return antumbra::core::null_object(fn, "technique");
    antumbra_context& ctx = *technique->context;
    if (!out_info) return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, std::string(fn) + ": out_info is NULL");
    if (antumbra_status st = antumbra::core::check_struct_size(ctx, std::string(fn) + ": out_info",
                                                               out_info->struct_size, sizeof(antumbra_cache_info)))
        return st;
    antumbra_cache_info info{};
    info.struct_size = sizeof info;
    info.budget_bytes = technique->cache_budget_bytes;
    if (const antumbra_ext_light_cache* ext = antumbra::core::cache_extension(*technique)) {
        antumbra_plugin_cache_info from{};
        from.struct_size = sizeof from;
        auto& t = const_cast<antumbra_technique&>(*technique);  // plugin_error is the only thing written
        t.plugin_error.clear();
        if (antumbra_status st = ext->get_info(t.instance, &from)) return antumbra::core::plugin_failed(t, st, fn);
        info.per_light = 1;
        info.entries = from.entries;
        info.bytes = from.bytes;
        info.hits = from.hits;
        info.misses = from.misses;
        info.evictions = from.evictions;
    }
    *out_info = info;
    return ANTUMBRA_OK;
}

}  // extern "C"
