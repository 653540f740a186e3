/*
 * plugin.h: the plugin-side C ABI of antumbra.
 *
 * A technique plugin is a shared library exporting exactly one symbol,
 * antumbra_plugin_entry. The library (the "loader") calls it once after dlopen with the
 * range of interface versions it speaks; the plugin answers with the version it will use
 * and a table describing its technique and the functions that implement it. The rules a
 * plugin must follow are numbered in docs/design.md, each with what the loader does when
 * a plugin breaks it.
 *
 * Interface versions: the loader speaks ANTUMBRA_PLUGIN_INTERFACE_MIN ..
 * ANTUMBRA_PLUGIN_INTERFACE_CURRENT. Every struct in this file is frozen for a given
 * interface version: a change means a new version, never a silently grown struct.
 * No struct of antumbra.h (which may grow with struct_size) travels through this
 * interface: the library copies what a plugin needs into the frozen views below
 * (antumbra_plugin_light, antumbra_plugin_frame, antumbra_plugin_stats), so a host struct
 * can grow without any compiled plugin reading a different layout.
 *
 * Version 1 (library 0.1) passed antumbra_light_data (embedding antumbra_light_desc),
 * antumbra_frame_desc and antumbra_stats themselves; their layouts are exactly those of
 * the version-2 views, and the library still loads and drives version-1 plugins.
 * Version 2 adds the frozen views, parameter ids in the call, and extensions.
 *
 * Extensions (CLAP's model): optional capabilities are looked up by a versioned string id
 * "antumbra.<name>/<n>" and answered with a pointer to a frozen struct, or NULL when
 * unsupported. A plugin answers through antumbra_plugin_api.get_extension, the library
 * through antumbra_host.get_extension. An extension struct is never grown: a change is a
 * new id ("antumbra.<name>/<n+1>"), and an implementer may answer several revisions.
 *
 * This header is C99 and compiles warning-free as C and C++ with -Wall -Wextra -pedantic.
 */
#ifndef ANTUMBRA_PLUGIN_H
#define ANTUMBRA_PLUGIN_H

#include "antumbra.h"

#ifdef __cplusplus
extern "C" {
#endif

#define ANTUMBRA_PLUGIN_INTERFACE_MIN 1u
#define ANTUMBRA_PLUGIN_INTERFACE_CURRENT 2u
#define ANTUMBRA_PLUGIN_ENTRY_NAME "antumbra_plugin_entry"

#if defined(_WIN32)
#  define ANTUMBRA_PLUGIN_EXPORT __declspec(dllexport)
#elif defined(__GNUC__)
#  define ANTUMBRA_PLUGIN_EXPORT __attribute__((visibility("default")))
#else
#  define ANTUMBRA_PLUGIN_EXPORT
#endif

/* What the loader tells the plugin at negotiation. */
typedef struct antumbra_loader_info {
    uint32_t struct_size;
    uint32_t min_interface_version;  /* oldest interface version the loader speaks */
    uint32_t max_interface_version;  /* newest interface version the loader speaks */
    uint32_t library_version;        /* antumbra_library_version() of the loader */
} antumbra_loader_info;

/* ------------------------------------------------------------------------------------ */
/* Scene data the library hands to plugins (read-only for them)                          */
/* ------------------------------------------------------------------------------------ */

/* A registered mesh. GL buffers belong to the library; plugins read them (bind them as
 * vertex/index/storage buffers) and never write or delete them.
 * Edge adjacency with multiplicities: every unique undirected edge {a, b} (a < b) lists
 * the non-degenerate triangles that contain it. Vertices at the same position are welded
 * first (a and b are the lowest vertex index at their position), so meshes split along
 * normal or UV seams are still seen as closed. A triangle's reference is
 * (triangle_index << 1) | reversed, where reversed is 1 when the triangle runs b -> a.
 * This serves closed, open (boundary), non-manifold and inconsistently wound meshes alike:
 * a silhouette technique sums, per edge, +1 for each light-facing reference that runs
 * a -> b and -1 for each that runs b -> a (the opposite for back-facing ones). */
typedef struct antumbra_mesh_data {
    uint32_t id;                     /* the antumbra_mesh handle's id */
    uint32_t flags;                  /* ANTUMBRA_MESH_* (antumbra.h) */
    uint32_t vertex_count;
    uint32_t triangle_count;
    uint32_t edge_count;
    uint32_t edge_face_count;
    uint32_t boundary_edge_count;
    uint32_t nonmanifold_edge_count;
    uint32_t degenerate_triangle_count;
    uint32_t position_buffer;        /* GL buffer: vertex_count x float[3], tightly packed */
    uint32_t index_buffer;           /* GL buffer: triangle_count x uint32[3] */
    uint32_t edge_buffer;            /* GL buffer: edge_count x uint32[4] =
                                        (a, b, first face reference, face reference count) */
    uint32_t edge_face_buffer;       /* GL buffer: edge_face_count x uint32 face references */
    uint32_t positions_generation;   /* changes whenever antumbra_mesh_update_positions replaced
                                        the positions (0 before; was `reserved`, always 0) */
    float bounds_min[3];             /* object-space bounds */
    float bounds_max[3];
    const float* positions;          /* CPU copies of the buffers above */
    const uint32_t* indices;
    const uint32_t* edges;
    const uint32_t* edge_faces;
} antumbra_mesh_data;

typedef struct antumbra_instance_data {
    uint32_t id;                     /* the antumbra_instance handle's id */
    uint32_t mesh_index;             /* index into antumbra_scene_data.meshes */
    uint32_t flags;                  /* ANTUMBRA_INSTANCE_* (never HIDDEN: those are left out) */
    uint32_t reserved;
    double model[16];                /* object to world, column-major */
    double world_min[3];             /* world-space bounds of the transformed mesh bounds */
    double world_max[3];
} antumbra_instance_data;

/* The light of a call: the host's antumbra_light_desc as the library validated it,
 * copied field by field into this frozen view. direction and up are normalized (up made
 * perpendicular to direction, never zero for rects). Field meanings as in antumbra.h. */
typedef struct antumbra_plugin_light_desc {
    uint32_t struct_size;            /* sizeof(antumbra_plugin_light_desc) */
    antumbra_light_type type;
    uint32_t flags;                  /* ANTUMBRA_LIGHT_* */
    uint32_t reserved;
    double position[3];
    double direction[3];
    double up[3];
    double range;                    /* 0 = unlimited */
    double spot_angle;
    double size[2];
} antumbra_plugin_light_desc;

typedef struct antumbra_plugin_light {
    antumbra_plugin_light_desc desc;
    uint32_t id;                     /* the antumbra_light handle's id */
    uint32_t reserved;
    uint64_t generation;             /* changes whenever the light is updated */
} antumbra_plugin_light;

typedef struct antumbra_scene_data {
    uint64_t uid;                    /* unique per scene object in this process */
    uint64_t geometry_generation;    /* changes whenever a mesh or instance changes */
    uint32_t mesh_count;
    uint32_t instance_count;         /* instances not HIDDEN */
    const antumbra_mesh_data* meshes;
    const antumbra_instance_data* instances;
    double world_min[3];             /* bounds of every instance */
    double world_max[3];
    double caster_min[3];            /* bounds of the instances that cast */
    double caster_max[3];
} antumbra_scene_data;

/* The frame of a call: the host's antumbra_frame_desc copied field by field into this
 * frozen view (field meanings as in antumbra.h). */
typedef struct antumbra_plugin_frame {
    uint32_t struct_size;            /* sizeof(antumbra_plugin_frame) */
    uint32_t depth_range;            /* ANTUMBRA_DEPTH_* */
    double view[16];
    double projection[16];
    int32_t viewport[4];
    uint32_t depth_texture;
    uint32_t normal_texture;
    uint32_t normal_encoding;        /* ANTUMBRA_NORMALS_* */
    uint32_t stencil_mask;
    antumbra_gl_image depth_stencil;
    uint32_t output_texture;
} antumbra_plugin_frame;

#define ANTUMBRA_PLUGIN_MAX_PASSES 16

typedef struct antumbra_plugin_pass_stats {
    char name[32];
    double gpu_ms;
    uint64_t samples_passed;
    uint32_t draw_calls;
    uint32_t primitives;
} antumbra_plugin_pass_stats;

/* What a plugin reports about one call (meanings as antumbra_stats in antumbra.h). The
 * library zeroes it, sets flags, and copies the result into the host's antumbra_stats. */
typedef struct antumbra_plugin_stats {
    uint32_t struct_size;            /* sizeof(antumbra_plugin_stats) */
    uint32_t flags;                  /* in: ANTUMBRA_STATS_* */
    uint32_t pass_count;
    uint32_t draw_calls;
    uint64_t samples_passed;
    uint64_t gpu_memory_bytes;
    double gpu_ms;
    uint32_t cached;
    uint32_t reserved;
    antumbra_plugin_pass_stats passes[ANTUMBRA_PLUGIN_MAX_PASSES];
} antumbra_plugin_stats;

/* One prepare or render call, validated by the library before the plugin sees it:
 * matrices are finite and invertible, the viewport is non-empty, depth_texture and
 * output_texture name 2D textures at least as large as the viewport, the light is one of
 * the technique's declared types, and stencil was granted if the technique needs it.
 * Every pointer is valid during the call only. */
typedef struct antumbra_call {
    const antumbra_scene_data* scene;
    const antumbra_plugin_light* light; /* NULL for ANTUMBRA_LIGHT_NONE (AO techniques) */
    const antumbra_plugin_frame* frame;
    antumbra_plugin_stats* stats;      /* NULL when the host asked for none; output fields
                                          are zeroed by the library before the call */
    const double* params;              /* current value of every parameter, in the order of
                                          antumbra_plugin_api.params */
    const uint32_t* param_ids;         /* param_count ids, params[i] is parameter param_ids[i] */
    uint32_t param_count;
    uint32_t reserved;
} antumbra_call;

/* ------------------------------------------------------------------------------------ */
/* Services the library offers a plugin instance                                         */
/* ------------------------------------------------------------------------------------ */

typedef struct antumbra_host antumbra_host;
struct antumbra_host {
    uint32_t struct_size;
    uint32_t reserved;
    void* host_data;                 /* the library's; plugins leave it alone */
    antumbra_get_proc_address_fn get_proc_address; /* load GL entry points with this */
    void* get_proc_address_user;
    /* Sends a message to the host's log. Any thread that is inside a plugin call. */
    void (*log)(const antumbra_host* host, antumbra_log_level level, const char* message);
    /* Sets the message the host will read for the failing status the plugin returns next.
     * The string is copied. */
    void (*set_error)(const antumbra_host* host, const char* message);
    /* Interface version >= 2: the library's extension `id` ("antumbra.<name>/<n>"), or
     * NULL when it offers none of that id. The pointer stays valid until destroy. Any
     * thread that is inside a plugin call, or inside create. */
    const void* (*get_extension)(const antumbra_host* host, const char* id);
};

/* ------------------------------------------------------------------------------------ */
/* The table a plugin returns                                                            */
/* ------------------------------------------------------------------------------------ */

typedef struct antumbra_plugin_api {
    uint32_t struct_size;            /* set by the loader: sizeof(antumbra_plugin_api) it knows */
    uint32_t interface_version;      /* set by the plugin: the version it chose */
    /* What the technique is. Strings and arrays are static: valid while loaded. */
    const char* name;
    const char* description;
    const char* version;
    uint32_t light_types;            /* ANTUMBRA_LIGHT_BIT(...) */
    antumbra_output_kind output;
    uint32_t flags;                  /* ANTUMBRA_TECHNIQUE_* */
    uint32_t param_count;
    const antumbra_param_info* params; /* param_count entries; ids unique */

    /* Makes an instance. May load GL entry points through host->get_proc_address (the
     * context is current) but should create GL objects lazily. `host` stays valid until
     * destroy. Must not call back into the host from here beyond log/set_error. [gl] */
    antumbra_status (*create)(const antumbra_host* host, void** out_instance);
    /* Deletes the instance and every GL object it made. [gl] */
    void (*destroy)(void* instance);
    /* A parameter changed (the library has already checked type and range). [no-gl] */
    antumbra_status (*set_param)(void* instance, uint32_t id, double value);
    /* See antumbra_technique_prepare and antumbra_technique_render. [gl]
     * Both must leave the host's GL state as they found it. */
    antumbra_status (*prepare)(void* instance, const antumbra_call* call);
    antumbra_status (*render)(void* instance, const antumbra_call* call);
    /* Interface version >= 2, optional (NULL = no extensions): the plugin's extension `id`
     * ("antumbra.<name>/<n>") for this instance, or NULL when unsupported. The pointer
     * stays valid until destroy; the extension's functions take `instance` first and say
     * their own thread and GL rules. Must not touch GL. [no-gl] */
    const void* (*get_extension)(void* instance, const char* id);
} antumbra_plugin_api;

/* The one symbol a plugin exports. Fill `api` (already zeroed, struct_size set to the
 * size the loader knows: write no byte beyond it) and return ANTUMBRA_OK, or return ANTUMBRA_ERROR_INCOMPATIBLE when no interface version in
 * [loader->min_interface_version, loader->max_interface_version] is one the plugin
 * speaks. Must not touch GL, allocate GL objects or keep `loader`. [no-gl] */
typedef antumbra_status (*antumbra_plugin_entry_fn)(const antumbra_loader_info* loader,
                                                    antumbra_plugin_api* api);

#ifdef __cplusplus
}
#endif

#endif /* ANTUMBRA_PLUGIN_H */
