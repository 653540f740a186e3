/*
 * antumbra.light_batch/1: a plugin renders many lights in one call (plugin side of
 * antumbra_technique_render_lights).
 *
 * The library validates the whole batch (as for one render per light), then calls
 * render_lights once. A plugin that does not offer this id is driven by the library's
 * per-light loop instead, which must give the same masks: the batch is an optimisation,
 * never a different result. Shadow-map plugins use it to draw every map of the batch with
 * as few passes as the GL allows and resolve all lights in one screen pass.
 *
 * Frozen: a change is "antumbra.light_batch/2". Every struct here is a plugin-side view
 * in the sense of plugin.h: no host struct of antumbra.h travels through it.
 *
 * This header is C99 and compiles warning-free as C and C++ with -Wall -Wextra -pedantic.
 */
#ifndef ANTUMBRA_EXT_LIGHT_BATCH_H
#define ANTUMBRA_EXT_LIGHT_BATCH_H

#include "../plugin.h"

#ifdef __cplusplus
extern "C" {
#endif

#define ANTUMBRA_EXT_LIGHT_BATCH "antumbra.light_batch/1"

/* What the plugin reports per light (meanings as antumbra_light_stats in antumbra.h).
 * The library zeroes it and sets struct_size before the call. */
typedef struct antumbra_plugin_light_stats {
    uint32_t struct_size;            /* sizeof(antumbra_plugin_light_stats) */
    uint32_t result;                 /* ANTUMBRA_LIGHT_RESULT_* */
    uint32_t pass_count;
    uint32_t draw_calls;
    uint32_t evictions;
    uint32_t reserved;
    uint64_t cache_bytes;
    double gpu_ms;
} antumbra_plugin_light_stats;

/* One batch, validated by the library: every light is of a declared type and distinct,
 * every output a distinct colour-renderable GL_TEXTURE_2D at least as large as the
 * viewport needs (a layer of the host's 2D array arrives as a 2D texture view the library
 * made for this call). frame->output_texture is 0. Every pointer is valid during the call. */
typedef struct antumbra_light_batch_call {
    const antumbra_scene_data* scene;
    const antumbra_plugin_light* lights;   /* light_count lights */
    const uint32_t* output_textures;       /* light_count 2D textures: lights[i]'s mask goes
                                              into output_textures[i]'s red channel */
    const antumbra_plugin_frame* frame;
    antumbra_plugin_stats* stats;          /* sum over the batch, or NULL */
    antumbra_plugin_light_stats* light_stats; /* light_count entries, or NULL */
    const double* params;                  /* as antumbra_call */
    const uint32_t* param_ids;
    uint32_t param_count;
    uint32_t light_count;                  /* 1 .. ANTUMBRA_MAX_BATCH_LIGHTS */
} antumbra_light_batch_call;

typedef struct antumbra_ext_light_batch {
    /* Writes every light's mask as antumbra_technique_render would. Leaves the host's GL
     * state as it found it. Errors as a plugin's render. [gl] */
    antumbra_status (*render_lights)(void* instance, const antumbra_light_batch_call* call);
} antumbra_ext_light_batch;

#ifdef __cplusplus
}
#endif

#endif /* ANTUMBRA_EXT_LIGHT_BATCH_H */
