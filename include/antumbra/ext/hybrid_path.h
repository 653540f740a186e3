/*
 * antumbra.hybrid_path/1: which path the `hybrid` technique took for a light, and what it
 * measured each path to cost. With its parameter `classify` at `automatic` (the default)
 * the hybrid times its own work per light (GPU timestamps, read back a call or more
 * later, never waiting) and runs plain shadow volumes where the map pass and the
 * classification cost more than the stencil fill they remove; both paths are exact.
 *
 *     void* instance = NULL;
 *     const antumbra_ext_hybrid_path* ext = (const antumbra_ext_hybrid_path*)
 *         antumbra_technique_get_extension(technique, ANTUMBRA_EXT_HYBRID_PATH, &instance);
 *     antumbra_hybrid_path_info info;
 *     if (ext && ext->last_call(instance, &info) == ANTUMBRA_OK) { ... info.path ... }
 *
 * A host with its own GPU profiler (or a test) may supply the costs instead of the
 * plugin's timer: set_cost_source. The decision rule is in docs/hybrid.md ("Choosing the
 * path").
 *
 * Frozen: a change is "antumbra.hybrid_path/2".
 *
 * This header is C99 and compiles warning-free as C and C++ with -Wall -Wextra -pedantic.
 */
#ifndef ANTUMBRA_EXT_HYBRID_PATH_H
#define ANTUMBRA_EXT_HYBRID_PATH_H

#include "../antumbra.h"

#ifdef __cplusplus
extern "C" {
#endif

#define ANTUMBRA_EXT_HYBRID_PATH "antumbra.hybrid_path/1"

typedef uint32_t antumbra_hybrid_path;
enum {
    ANTUMBRA_HYBRID_PATH_NONE = 0,     /* no shadow work (the light casts none, nothing casts) */
    ANTUMBRA_HYBRID_PATH_CLASSIFY = 1, /* map, classification, volumes in the unsure tiles */
    ANTUMBRA_HYBRID_PATH_VOLUMES = 2   /* plain volumes over the viewport, no map */
};

typedef uint32_t antumbra_hybrid_reason;
enum {
    ANTUMBRA_HYBRID_REASON_NONE = 0,       /* PATH_NONE */
    ANTUMBRA_HYBRID_REASON_FORCED = 1,     /* the `classify` parameter names the path */
    ANTUMBRA_HYBRID_REASON_NO_MAP = 2,     /* no map to classify with (no caster in the
                                              light's view): volumes */
    ANTUMBRA_HYBRID_REASON_WARMING_UP = 3, /* automatic: measuring the first path */
    ANTUMBRA_HYBRID_REASON_PROBING = 4,    /* automatic: re-measuring the other path */
    ANTUMBRA_HYBRID_REASON_MEASURED = 5    /* automatic: the cheaper path by the last comparison */
};

typedef struct antumbra_hybrid_path_info {
    uint32_t light_id;              /* the light of the call */
    antumbra_hybrid_path path;      /* what the call ran */
    antumbra_hybrid_reason reason;  /* why */
    uint32_t reserved;
    double classify_ms;             /* the least of this light's last 8 measured costs of each */
    double volumes_ms;              /* path, per call; 0 while none is measured */
    uint64_t calls_until_probe;     /* automatic: calls before the other path is measured again
                                       (0 while a comparison is under way) */
} antumbra_hybrid_path_info;

/* The cost of the call that just ran `path` for `light_id`, in milliseconds, as the host
 * measured it; a negative value means "not measured" (the call is not counted). Called at
 * the end of each render call that ran a path in automatic mode, on the thread of that
 * call, with its context current; it must not call back into antumbra. */
typedef double (*antumbra_hybrid_cost_fn)(void* user, uint32_t light_id, antumbra_hybrid_path path);

typedef struct antumbra_ext_hybrid_path {
    /* What the technique's last successful render call did. [no-gl]
     * Errors: INVALID_ARGUMENT (NULL), INVALID_STATE (no render yet). */
    antumbra_status (*last_call)(void* instance, antumbra_hybrid_path_info* out_info);
    /* Replaces the plugin's own timing with `cost` (NULL: back to the plugin's timer), and
     * forgets every light's measurements and decisions. `user` is passed back as is and must
     * stay valid while set. Lasts until the next call of this, or a re-creation of the
     * instance. [no-gl] Errors: INVALID_ARGUMENT (NULL instance). */
    antumbra_status (*set_cost_source)(void* instance, antumbra_hybrid_cost_fn cost, void* user);
} antumbra_ext_hybrid_path;

#ifdef __cplusplus
}
#endif

#endif /* ANTUMBRA_EXT_HYBRID_PATH_H */
