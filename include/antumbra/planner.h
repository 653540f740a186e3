/*
 * planner.h: decides, per light and frame, what shadow work a scene calls for, and runs it.
 *
 * The planner knows techniques only through what their plugins declare (light types,
 * ANTUMBRA_TECHNIQUE_EXACT and _FRACTIONAL, parameters by name) and through a cost and
 * accuracy model: a calibration file that antumbra-bench writes on the user's own machine
 * (scripts/calibrate.py turns results.json into one; the format is in docs/planner.md), or,
 * without one, documented defaults derived from the declared flags, moved along each
 * parameter a plugin flags ANTUMBRA_PARAM_SAMPLE_COUNT (its declared values, with the
 * default scaling docs/planner.md derives from the bench).
 *
 * Per light it decides one of:
 *  - skip: the light casts no shadow (NO_SHADOWS), its reach meets no visible receiver, or
 *    no caster stands between it and one (the reasons of antumbra_skip_reason; the same
 *    light culling the render path applies);
 *  - run: which loaded technique, with which parameter values, chosen by the policy:
 *    EXACT (an exact technique wherever one handles the light type; the most accurate
 *    model entry otherwise), MAX_ERROR (the cheapest model entry whose error is within the
 *    target: misclassified fraction for hard techniques, mean absolute error for
 *    fractional ones), BUDGET_MS (the most accurate choice whose summed predicted cost fits
 *    the budget, upgrading the light that gains most per millisecond first);
 *  - an area light whose penumbra is below a pixel everywhere on screen (an upper bound
 *    from the light's size and the distances of casters and visible receivers) is planned
 *    as a hard shadow: the cheapest entry for its type, whatever the policy;
 *  - reuse: the light, the instances in its reach and the chosen configuration are what
 *    they were at the last plan, so the technique's cached result is expected to hold.
 * Ambient occlusion is planned only when the policy asks for it (ANTUMBRA_PLAN_AMBIENT_OCCLUSION).
 * Every decision, with its reason, is in antumbra_plan_entry and in the JSON plan report.
 *
 * Conventions are antumbra.h's: [gl] / [no-gl] tags, status codes, struct_size first,
 * zero means default, pointers read during the call unless stated.
 *
 * This header is C99 and compiles warning-free as C and C++ with -Wall -Wextra -pedantic.
 */
#ifndef ANTUMBRA_PLANNER_H
#define ANTUMBRA_PLANNER_H

#include "antumbra.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct antumbra_planner antumbra_planner;

typedef struct antumbra_planner_desc {
    uint32_t struct_size;
    uint32_t reserved;               /* must be 0 */
    const char* calibration_path;    /* a calibration file; NULL = $ANTUMBRA_CALIBRATION when set,
                                        else the documented defaults */
} antumbra_planner_desc;

/* Creates a planner over the plugins loaded in `context` (those loaded later are seen at
 * the next plan). [no-gl]
 * Errors: INVALID_ARGUMENT (NULL, reserved not 0), STRUCT_SIZE, NOT_FOUND (the calibration
 *         file does not exist), OUT_OF_RANGE (the file is not a calibration file of format
 *         "antumbra-calibration/1"; the message names the first wrong key).
 * Pointer lifetime: desc is read during the call; the planner lives until
 * antumbra_planner_destroy or antumbra_context_destroy. */
ANTUMBRA_API antumbra_status antumbra_planner_create(antumbra_context* context, const antumbra_planner_desc* desc,
                                                     antumbra_planner** out_planner);

/* Destroys the planner and the technique instances it made for execute. NULL is ignored.
 * [gl] (it deletes GL objects of those techniques) */
ANTUMBRA_API void antumbra_planner_destroy(antumbra_planner* planner);

typedef uint32_t antumbra_plan_policy_kind;
enum {
    ANTUMBRA_POLICY_EXACT = 0,     /* default */
    ANTUMBRA_POLICY_MAX_ERROR = 1,
    ANTUMBRA_POLICY_BUDGET_MS = 2,
    ANTUMBRA_POLICY_FORCE_U32 = 0x7FFFFFFF
};

/* antumbra_plan_policy.flags */
enum {
    ANTUMBRA_PLAN_AMBIENT_OCCLUSION = 1u << 0, /* plan an AO pass too (light {0}) */
    ANTUMBRA_PLAN_NO_CULLING = 1u << 1,        /* never skip a light (the naive plan) */
    ANTUMBRA_PLAN_NO_REUSE = 1u << 2,          /* plan no reuse of cached results */
    /* The host keeps each output texture's contents between frames and passes the same
     * ones: an entry whose light, technique, camera, viewport and output are what they
     * were at its last execute, with no instance or mesh of the scene changed since (any
     * change moves the host's depth image), writes nothing (pass_count 0, cached 1): its
     * output already holds the mask. The host's depth must then be what the same camera
     * and scene gave before (geometry the host draws without registering it must not
     * change either). */
    ANTUMBRA_PLAN_KEEP_OUTPUTS = 1u << 3,
    /* MAX_ERROR: each light's target is its most accurate configuration's predicted error
     * plus max_misclassified (hard lights) or max_mae (soft lights, AO): "no worse than the
     * best the loaded techniques do, by this much". Where the best is exact the targets are
     * the absolute ones; where no technique is (area lights) the planner may trade the
     * difference between the best and the target for time. */
    ANTUMBRA_PLAN_RELATIVE_TARGETS = 1u << 4,
    /* Visible receivers also by the depth buffer's bounds: antumbra_plan reduces
     * frame->depth_texture (over frame->viewport) to a min/max depth per 16x16 tile on the
     * GPU and skips (out_of_view) a ranged light whose reach meets no tile's depth span: a
     * light inside the camera frustum but behind (or in front of) every surface the camera
     * sees. A visible receiver is then only the part of its box the tiles may show, so a
     * light whose shafts to those parts hold no caster is skipped (no_caster), and at
     * execute a receiver the depth hides is marked NO_RECEIVE for the light's passes (a
     * plugin culling by visible receivers, such as cubemap's faces, leaves it out; the
     * marking changes no cached map). With this flag antumbra_plan is [gl]: the context current, and the depth texture
     * must already hold this frame's depth (draw the depth pre-pass first); the host's GL
     * state is unchanged and the texture only read. The plan reads the depth once per plan
     * made: a memoised plan (same camera, scene and lights) keeps its decisions, so depth
     * the host draws from geometry it did not register is not followed. A texture that
     * samples its stencil (GL_DEPTH_STENCIL_TEXTURE_MODE) gives no bounds (the frustum
     * alone is used). Ignored with ANTUMBRA_PLAN_NO_CULLING. */
    ANTUMBRA_PLAN_DEPTH_BOUNDS = 1u << 5
};

typedef struct antumbra_plan_policy {
    uint32_t struct_size;
    antumbra_plan_policy_kind kind;
    uint32_t flags;                  /* ANTUMBRA_PLAN_* */
    uint32_t reserved;               /* must be 0 */
    double max_misclassified;        /* MAX_ERROR: per hard light, fraction of compared pixels
                                        (0.001 = 0.1 %); 0 = 0.001 */
    double max_mae;                  /* MAX_ERROR: per soft light and AO, mean absolute error;
                                        0 = 0.01 */
    double budget_ms;                /* BUDGET_MS: the frame's shadow budget in ms, > 0 */
} antumbra_plan_policy;

typedef uint32_t antumbra_plan_action;
enum {
    ANTUMBRA_PLAN_SKIP = 0,          /* no pass (skip_reason says why) */
    ANTUMBRA_PLAN_RUN = 1,           /* the technique renders */
    ANTUMBRA_PLAN_REUSE = 2,         /* the technique renders, its cached result expected valid */
    ANTUMBRA_PLAN_ACTION_FORCE_U32 = 0x7FFFFFFF
};

#define ANTUMBRA_PLAN_MAX_PARAMS 8

typedef struct antumbra_plan_entry {
    uint32_t struct_size;
    antumbra_plan_action action;
    antumbra_light light;            /* {0} for the AO entry */
    antumbra_skip_reason skip_reason;/* SKIP: why */
    antumbra_plugin* plugin;         /* the technique chosen; for SKIP the cheapest one for the
                                        light type, whose reach-only call writes its output */
    uint32_t hard_by_penumbra;       /* 1: an area light planned as a hard shadow */
    uint32_t param_count;            /* planned values that differ from the defaults (the
                                        others stay at their defaults); at most
                                        ANTUMBRA_PLAN_MAX_PARAMS are listed here, execute sets
                                        all of them and the report names all */
    uint32_t param_ids[ANTUMBRA_PLAN_MAX_PARAMS];
    double param_values[ANTUMBRA_PLAN_MAX_PARAMS];
    double predicted_ms;             /* the model's added frame time for this light */
    double predicted_error;          /* misclassified fraction (hard) or MAE (fractional); -1 unknown */
    double penumbra_pixels;          /* area lights: the bound on the penumbra's width on screen */
    /* Filled by antumbra_plan_execute: */
    uint32_t executed;               /* 1 once rendered (or, for SKIP, its output written) */
    uint32_t cached;                 /* the technique's stats.cached */
    uint32_t pass_count;
    uint32_t reserved;
    double gpu_ms;                   /* with ANTUMBRA_STATS_GPU_TIME requested in execute */
} antumbra_plan_entry;

/* Plans one frame: `lights` (count of them; NULL/0 = every light of the scene in handle
 * order) seen by the camera of `frame` (view, projection and depth_range are read here;
 * the targets at execute). Replaces the planner's previous plan. [no-gl]; with
 * ANTUMBRA_PLAN_DEPTH_BOUNDS [gl] (frame->depth_texture and viewport are read then too, and
 * a context whose GL is not current fails as a render does: UNSUPPORTED).
 * Errors: INVALID_ARGUMENT (NULL, NaN/Inf matrix, a bad policy kind or flag, reserved not
 *         0, budget_ms <= 0 for BUDGET_MS, negative targets), STRUCT_SIZE, INVALID_HANDLE
 *         (a light), INVALID_STATE (scene of another context), UNSUPPORTED (no loaded
 *         technique handles a light's type; the message names it). */
ANTUMBRA_API antumbra_status antumbra_plan(antumbra_planner* planner, antumbra_scene* scene,
                                           const antumbra_light* lights, uint32_t count,
                                           const antumbra_frame_desc* frame, const antumbra_plan_policy* policy);

/* The number of entries of the current plan (one per planned light, then the AO entry
 * when asked), and entry `index`. [no-gl]
 * Errors: INVALID_ARGUMENT, STRUCT_SIZE, OUT_OF_RANGE (index). */
ANTUMBRA_API uint32_t antumbra_plan_entry_count(const antumbra_planner* planner);
ANTUMBRA_API antumbra_status antumbra_plan_get_entry(const antumbra_planner* planner, uint32_t index,
                                                     antumbra_plan_entry* out_entry);

/* Runs the current plan: entry i writes its visibility into output_textures[i] (red channel,
 * inside frame->viewport; a SKIP entry writes its reach mask like ANTUMBRA_CULLING_REACH, so
 * every output holds what its light's technique would write). The planner keeps one
 * technique instance per light and technique, so each light keeps its own cache; parameters
 * are set on it as planned. stats_flags: ANTUMBRA_STATS_* for per-entry gpu_ms.
 * frame is the same frame as at antumbra_plan (its targets are read now). [gl]
 * Errors: as antumbra_technique_render, plus INVALID_STATE (no plan, or the scene is not the
 *         one planned), INVALID_ARGUMENT (output_textures NULL). On an error the entries
 *         before the failing one have run. */
ANTUMBRA_API antumbra_status antumbra_plan_execute(antumbra_planner* planner, antumbra_scene* scene,
                                                   const antumbra_frame_desc* frame,
                                                   const uint32_t* output_textures, uint32_t stats_flags);

/* The current plan as JSON text: the policy, the model used ("calibration" path or
 * "defaults"), and per entry the light, action, reason, technique, parameters by name,
 * predictions and (after execute) what happened. [no-gl]
 * Pointer lifetime: valid until the next call on this planner; "" before the first plan. */
ANTUMBRA_API const char* antumbra_plan_report(antumbra_planner* planner);

#ifdef __cplusplus
}
#endif

#endif /* ANTUMBRA_PLANNER_H */
