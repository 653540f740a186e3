/*
 * antumbra.light_cache/1: a plugin keeps its prepared state (shadow maps) per light, with
 * a memory budget the host sets (plugin side of antumbra_technique_set_cache_budget,
 * antumbra_technique_invalidate and antumbra_technique_get_cache_info).
 *
 * The library also makes invalidation work for plugins without this extension: it hands
 * an invalidated light to the plugin under a new antumbra_plugin_light.generation, which
 * every cache keyed on the generation treats as a changed light. This extension adds the
 * budget, frees what an invalidation made stale, and reports what the cache holds.
 *
 * Frozen: a change is "antumbra.light_cache/2".
 *
 * This header is C99 and compiles warning-free as C and C++ with -Wall -Wextra -pedantic.
 */
#ifndef ANTUMBRA_EXT_LIGHT_CACHE_H
#define ANTUMBRA_EXT_LIGHT_CACHE_H

#include "../plugin.h"

#ifdef __cplusplus
extern "C" {
#endif

#define ANTUMBRA_EXT_LIGHT_CACHE "antumbra.light_cache/1"

typedef struct antumbra_plugin_cache_info {
    uint32_t struct_size;            /* sizeof(antumbra_plugin_cache_info), set by the library */
    uint32_t entries;
    uint64_t bytes;
    uint64_t hits;
    uint64_t misses;
    uint64_t evictions;
} antumbra_plugin_cache_info;

typedef struct antumbra_ext_light_cache {
    /* Bytes the cache may hold (0 = unlimited); evicts least recently used entries beyond
     * it now. Called again after every re-creation of the instance. [gl] */
    antumbra_status (*set_budget)(void* instance, uint64_t budget_bytes);
    /* Forgets (and may free at the next [gl] call) the entry of light `light_id`, or every
     * entry for 0. [no-gl] */
    antumbra_status (*invalidate)(void* instance, uint32_t light_id);
    /* [no-gl] */
    antumbra_status (*get_info)(void* instance, antumbra_plugin_cache_info* out_info);
} antumbra_ext_light_cache;

#ifdef __cplusplus
}
#endif

#endif /* ANTUMBRA_EXT_LIGHT_CACHE_H */
