/*
 * antumbra.shadow_map_export/1: a technique's shadow map, for the host's own shaders
 * (forward and transparent passes, volumetrics) to sample the same shadow the technique's
 * mask shows.
 *
 *     void* instance = NULL;
 *     const antumbra_ext_shadow_map_export* ext = (const antumbra_ext_shadow_map_export*)
 *         antumbra_technique_get_extension(technique, ANTUMBRA_EXT_SHADOW_MAP_EXPORT, &instance);
 *     antumbra_shadow_map_export_info info;
 *     if (ext && ext->get(instance, &info) == ANTUMBRA_OK && info.has_map) { ... }
 *
 * Offered today by `shadowmap` (2D maps of directional and spot lights). The struct and
 * this id are frozen: a change is "antumbra.shadow_map_export/2".
 *
 * Reproducing the technique's lookup (filter "none", the single hardware 2x2 comparison;
 * the PCF kernels average such taps around the same point) in a host shader, with
 * world-space position p, unit normal n and unit direction to the light l (directional:
 * -direction; spot: normalize(light_position - p)):
 *
 *     uniform sampler2DShadow u_map;      // info.texture, with info.sampler bound to its unit
 *     uniform mat4  u_world_to_light_clip; // info.world_to_light_clip
 *     uniform float u_texel_scale;        // info.texel_scale
 *     uniform vec2  u_offset;             // info.offset_towards_light, info.offset_along_normal
 *     float shadow_visibility(vec3 p, vec3 n, vec3 l) {
 *         float texel = u_texel_scale * (u_world_to_light_clip * vec4(p, 1.0)).w;
 *         float cos_l = clamp(dot(n, l), -1.0, 1.0);
 *         float sin_l = sqrt(max(1.0 - cos_l * cos_l, 0.0));
 *         vec3 q = p + l * (u_offset.x * texel) + n * (u_offset.y * sin_l * texel);
 *         vec4 c = u_world_to_light_clip * vec4(q, 1.0);
 *         if (!(c.w > 0.0)) return 1.0;
 *         vec3 s = c.xyz / c.w;
 *         return texture(u_map, vec3(s.xy * 0.5 + 0.5, s.z));   // s.z is already map depth
 *     }
 *
 * (A spot light's cone and range, and N.L, stay the host's: the map says only what is
 * occluded.) For hosts with large world coordinates, form world_to_light_clip * inverse(view)
 * in double on the CPU and transform view-space positions instead, as the plugin does.
 *
 * This header is C99 and compiles warning-free as C and C++ with -Wall -Wextra -pedantic.
 */
#ifndef ANTUMBRA_EXT_SHADOW_MAP_EXPORT_H
#define ANTUMBRA_EXT_SHADOW_MAP_EXPORT_H

#include "../antumbra.h"

#ifdef __cplusplus
extern "C" {
#endif

#define ANTUMBRA_EXT_SHADOW_MAP_EXPORT "antumbra.shadow_map_export/1"

typedef struct antumbra_shadow_map_export_info {
    uint32_t has_map;            /* 0: no map was needed (the light casts no shadow, nothing
                                    casts, no receiver is lit): everything is lit, and the
                                    fields below are zero */
    uint32_t texture;            /* GL_TEXTURE_2D depth texture, owned by the technique: read it,
                                    never write, change or delete it */
    uint32_t sampler;            /* the technique's comparison sampler object for it (linear,
                                    compare func LEQUAL, or GEQUAL when reversed_depth; borders
                                    lit); owned by the technique */
    uint32_t resolution;         /* width = height in texels */
    uint32_t reversed_depth;     /* 1: stored reversed (nearer the light = larger) */
    uint32_t reserved;
    double world_to_light_clip[16]; /* column-major; clip.z / clip.w is the map depth itself */
    double texel_scale;          /* world size of one map texel at a receiver = texel_scale * clip.w */
    double offset_towards_light; /* receiver bias: texels towards the light */
    double offset_along_normal;  /* receiver bias: texels along the normal, times sin(angle) */
    uint64_t light_generation;   /* the light's generation and the scene's geometry_generation */
    uint64_t geometry_generation;/* the map was drawn for */
} antumbra_shadow_map_export_info;

typedef struct antumbra_ext_shadow_map_export {
    /* Describes the map of the technique's last successful prepare or render (for a
     * directional light it is fitted to that call's camera). [no-gl]
     * Pointer lifetime: the GL names stay valid until the technique's next prepare,
     * render, set_param or destroy (the map may be reallocated then).
     * Errors: INVALID_ARGUMENT (NULL), INVALID_STATE (no prepare or render yet). */
    antumbra_status (*get)(void* instance, antumbra_shadow_map_export_info* out_info);
} antumbra_ext_shadow_map_export;

#ifdef __cplusplus
}
#endif

#endif /* ANTUMBRA_EXT_SHADOW_MAP_EXPORT_H */
