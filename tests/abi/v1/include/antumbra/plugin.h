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
#define ANTUMBRA_PLUGIN_INTERFACE_CURRENT 1u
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
    uint32_t reserved;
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

typedef struct antumbra_light_data {
    antumbra_light_desc desc;        /* validated; direction and up normalized (up made
                                        perpendicular to direction, never zero for rects) */
    uint32_t id;                     /* the antumbra_light handle's id */
    uint32_t reserved;
    uint64_t generation;             /* changes whenever the light is updated */
} antumbra_light_data;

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

/* One prepare or render call, validated by the library before the plugin sees it:
 * matrices are finite and invertible, the viewport is non-empty, depth_texture and
 * output_texture name 2D textures at least as large as the viewport, the light is one of
 * the technique's declared types, and stencil was granted if the technique needs it. */
typedef struct antumbra_call {
    const antumbra_scene_data* scene;
    const antumbra_light_data* light;  /* NULL for ANTUMBRA_LIGHT_NONE (AO techniques) */
    const antumbra_frame_desc* frame;
    antumbra_stats* stats;             /* NULL when the host asked for none; output fields
                                          are zeroed by the library before the call */
    const double* params;              /* current value of every parameter, by index */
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
} antumbra_plugin_api;

/* The one symbol a plugin exports. Fill `api` (already zeroed, struct_size set) and
 * return ANTUMBRA_OK, or return ANTUMBRA_ERROR_INCOMPATIBLE when no interface version in
 * [loader->min_interface_version, loader->max_interface_version] is one the plugin
 * speaks. Must not touch GL, allocate GL objects or keep `loader`. [no-gl] */
typedef antumbra_status (*antumbra_plugin_entry_fn)(const antumbra_loader_info* loader,
                                                    antumbra_plugin_api* api);

#ifdef __cplusplus
}
#endif

#endif /* ANTUMBRA_PLUGIN_H */
