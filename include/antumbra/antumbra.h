/*
 * antumbra.h: the host-side C ABI of antumbra, real-time shadow techniques as plugins.
 *
 * A host (an engine, a Python script, a sample program) creates an antumbra_context on
 * its own current OpenGL 4.5 core context, loads technique plugins, registers its scene
 * once (meshes, instances, lights), and per frame hands the plugin its own targets by GL
 * name: the camera depth texture, optionally normals and its depth-stencil attachment,
 * and an output texture into which the technique writes per-pixel visibility
 * (1 = lit, 0 = shadowed; fractional for filtered, soft and ambient-occlusion results).
 *
 * Conventions that hold for every function below unless its comment says otherwise:
 *
 * - Thread/context rule: a context and everything made from it (plugins, techniques,
 *   scenes) may be used from one thread at a time, the thread on which the GL context
 *   given to antumbra_context_create is current. Functions marked [gl] issue GL calls and
 *   require that GL context (or one sharing its objects) to be current; functions marked
 *   [no-gl] never touch GL and may be called with no context current. A [gl] function that
 *   returns a status checks this first: with no GL context current it fails with
 *   ANTUMBRA_ERROR_UNSUPPORTED, with an unrelated (unshared) one with
 *   ANTUMBRA_ERROR_INVALID_STATE, in both cases without a GL call that could change
 *   anything. The void [gl] destroy functions cannot report it: call them with the right
 *   context current.
 * - Errors: every fallible function returns an antumbra_status. On failure it changes
 *   nothing (no output written, no object created, the host's GL state as it was) and
 *   sets the message returned by antumbra_get_error_message. Handles of 0 are invalid.
 * - Structs that may grow start with uint32_t struct_size, which the caller sets to
 *   sizeof(the struct) as compiled. A struct_size smaller than the first published size
 *   or larger than this library knows is refused with ANTUMBRA_ERROR_STRUCT_SIZE. Every
 *   other field may be zero and then means its documented default, so
 *   `antumbra_light_desc d = {0}; d.struct_size = sizeof d;` is a valid start.
 * - Matrices are 4x4, column-major (OpenGL/GLM order), in double precision so that hosts
 *   with large world coordinates keep their precision: the library forms camera- and
 *   light-relative products in double before anything is converted to float.
 * - World coordinates (light positions and sizes, instance world bounds, i.e. mesh
 *   positions after the model matrix) must lie within +-ANTUMBRA_MAX_WORLD_COORDINATE;
 *   beyond it they are refused with ANTUMBRA_ERROR_OUT_OF_RANGE, since their squares and
 *   camera-relative products would overflow single precision or keep no precision at all.
 *   Directions may have any finite non-zero length. Matrices may have any scale: they are
 *   refused as singular only when their columns are (nearly) linearly dependent, not when
 *   their determinant under- or overflows.
 * - Pointers passed in are read during the call only, unless a comment says the library
 *   keeps them. Strings and arrays returned by the library stay valid for the lifetime
 *   of the object they came from (a plugin's strings until its context is destroyed).
 *
 * This header is C99 and compiles warning-free as C and C++ with -Wall -Wextra -pedantic.
 */
#ifndef ANTUMBRA_ANTUMBRA_H
#define ANTUMBRA_ANTUMBRA_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(_WIN32)
#  if defined(ANTUMBRA_BUILDING_LIBRARY)
#    define ANTUMBRA_API __declspec(dllexport)
#  else
#    define ANTUMBRA_API __declspec(dllimport)
#  endif
#elif defined(__GNUC__)
#  define ANTUMBRA_API __attribute__((visibility("default")))
#else
#  define ANTUMBRA_API
#endif

/* Library version (semantic versioning; the ABI is stable within a major version). */
#define ANTUMBRA_VERSION_MAJOR 0
#define ANTUMBRA_VERSION_MINOR 1
#define ANTUMBRA_VERSION_PATCH 0

/* The largest magnitude of a world coordinate the library accepts (see the conventions). */
#define ANTUMBRA_MAX_WORLD_COORDINATE 1e15

/* ------------------------------------------------------------------------------------ */
/* Status codes                                                                          */
/* ------------------------------------------------------------------------------------ */

typedef uint32_t antumbra_status;
enum {
    ANTUMBRA_OK = 0,
    ANTUMBRA_ERROR_INVALID_ARGUMENT = 1,  /* NULL pointer, NaN/Inf number, bad enum value */
    ANTUMBRA_ERROR_STRUCT_SIZE = 2,       /* struct_size not one this library knows */
    ANTUMBRA_ERROR_OUT_OF_RANGE = 3,      /* a value outside its documented range */
    ANTUMBRA_ERROR_INVALID_HANDLE = 4,    /* a mesh/instance/light handle not (or no longer) valid */
    ANTUMBRA_ERROR_NOT_FOUND = 5,         /* no plugin, parameter or file of that name */
    ANTUMBRA_ERROR_LOAD_FAILED = 6,       /* a plugin could not be opened or has no entry point */
    ANTUMBRA_ERROR_INCOMPATIBLE = 7,      /* plugin and library share no interface version */
    ANTUMBRA_ERROR_UNSUPPORTED = 8,       /* e.g. a light type the technique does not handle,
                                             a GL feature the context lacks */
    ANTUMBRA_ERROR_MISSING_TARGET = 9,    /* a required GL target is 0, not a texture of a usable
                                             format, smaller than the viewport, or stencil bits
                                             were needed and not granted */
    ANTUMBRA_ERROR_GL = 10,               /* a GL call failed (shader compile, incomplete FBO) */
    ANTUMBRA_ERROR_OUT_OF_MEMORY = 11,
    ANTUMBRA_ERROR_PLUGIN = 12,           /* a plugin broke the contract (see docs/design.md) */
    ANTUMBRA_ERROR_INVALID_STATE = 13,    /* call out of order, e.g. objects from another context */
    ANTUMBRA_STATUS_FORCE_U32 = 0x7FFFFFFF
};

/* ------------------------------------------------------------------------------------ */
/* Enumerations                                                                          */
/* ------------------------------------------------------------------------------------ */

typedef uint32_t antumbra_light_type;
enum {
    ANTUMBRA_LIGHT_NONE = 0,        /* only valid as "no light" for ambient-occlusion techniques */
    ANTUMBRA_LIGHT_DIRECTIONAL = 1, /* parallel rays along `direction`, from infinitely far */
    ANTUMBRA_LIGHT_SPOT = 2,        /* point at `position`, lighting a cone around `direction` */
    ANTUMBRA_LIGHT_POINT = 3,       /* point at `position`, lighting every direction */
    ANTUMBRA_LIGHT_AREA_RECT = 4,   /* one-sided rectangle centred at `position`, facing `direction` */
    ANTUMBRA_LIGHT_AREA_DISC = 5,   /* one-sided disc centred at `position`, facing `direction` */
    ANTUMBRA_LIGHT_AREA_SPHERE = 6, /* sphere centred at `position` */
    ANTUMBRA_LIGHT_TYPE_COUNT = 7,
    ANTUMBRA_LIGHT_TYPE_FORCE_U32 = 0x7FFFFFFF
};
/* Bit for a light type in antumbra_technique_info.light_types. */
#define ANTUMBRA_LIGHT_BIT(type) (1u << (uint32_t)(type))

typedef uint32_t antumbra_output_kind;
enum {
    ANTUMBRA_OUTPUT_VISIBILITY = 1,        /* fraction of the light seen: 1 lit, 0 shadowed */
    ANTUMBRA_OUTPUT_AMBIENT_OCCLUSION = 2, /* ambient accessibility: 1 open, 0 fully occluded */
    ANTUMBRA_OUTPUT_KIND_FORCE_U32 = 0x7FFFFFFF
};

/* antumbra_technique_info.flags */
enum {
    ANTUMBRA_TECHNIQUE_EXACT = 1u << 0,         /* matches the ray-traced reference up to ties */
    ANTUMBRA_TECHNIQUE_NEEDS_STENCIL = 1u << 1, /* needs frame.depth_stencil and granted bits */
    ANTUMBRA_TECHNIQUE_NEEDS_NORMALS = 1u << 2, /* needs frame.normal_texture */
    ANTUMBRA_TECHNIQUE_USES_NORMALS = 1u << 3,  /* uses frame.normal_texture when given */
    ANTUMBRA_TECHNIQUE_FRACTIONAL = 1u << 4     /* may write values strictly between 0 and 1 */
};

typedef uint32_t antumbra_param_type;
enum {
    ANTUMBRA_PARAM_BOOL = 1,  /* 0 or 1 */
    ANTUMBRA_PARAM_INT = 2,   /* an integer in [min, max] */
    ANTUMBRA_PARAM_FLOAT = 3, /* a finite number in [min, max] */
    ANTUMBRA_PARAM_ENUM = 4,  /* an integer in [0, enum_count - 1], labelled by enum_labels */
    ANTUMBRA_PARAM_TYPE_FORCE_U32 = 0x7FFFFFFF
};

/* antumbra_param_info.flags */
enum {
    ANTUMBRA_PARAM_NEEDS_RECREATE = 1u << 0, /* a change rebuilds GL resources (done by the
                                                library at the next prepare/render) */
    ANTUMBRA_PARAM_SWEEP = 1u << 1,          /* a benchmark should sweep sweep_values */
    ANTUMBRA_PARAM_LOG_SCALE = 1u << 2,      /* best presented on a logarithmic axis */
    ANTUMBRA_PARAM_SAMPLE_COUNT = 1u << 3,   /* INT or FLOAT: how many samples an estimate
                                                averages (e.g. points on an area light). A
                                                larger value never makes the error worse and
                                                costs about in proportion. Without a
                                                calibration the planner tries the values the
                                                parameter declares (sweep values, min, max)
                                                with docs/planner.md's default scaling; flag
                                                only a count whose error does fall with it */
    ANTUMBRA_PARAM_DEBUG_VIEW = 1u << 4      /* ENUM or BOOL: a value other than the default
                                                writes a debugging view (e.g. where a hybrid
                                                decides per pixel), not the declared output
                                                kind; what antumbra.h promises of the output
                                                (docs/reliability.md's host-convention
                                                matrix) holds for the default value only */
};

typedef uint32_t antumbra_log_level;
enum {
    ANTUMBRA_LOG_DEBUG = 0,
    ANTUMBRA_LOG_INFO = 1,
    ANTUMBRA_LOG_WARNING = 2,
    ANTUMBRA_LOG_ERROR = 3,
    ANTUMBRA_LOG_LEVEL_FORCE_U32 = 0x7FFFFFFF
};

/* ------------------------------------------------------------------------------------ */
/* Context                                                                               */
/* ------------------------------------------------------------------------------------ */

typedef struct antumbra_context antumbra_context;
typedef struct antumbra_plugin antumbra_plugin;
typedef struct antumbra_technique antumbra_technique;
typedef struct antumbra_scene antumbra_scene;

typedef void (*antumbra_proc)(void);
/* Returns the address of the GL function `name` for the host's context, or NULL.
 * Called during antumbra_context_create and antumbra_technique_create only. */
typedef antumbra_proc (*antumbra_get_proc_address_fn)(void* user, const char* name);
/* Receives warnings, information and (with ANTUMBRA_CONTEXT_CAPTURE_GL_DEBUG) the GL debug
 * messages raised during library calls. `message` is valid during the callback only.
 * Called on the thread of the library call that produced it. */
typedef void (*antumbra_log_fn)(void* user, antumbra_log_level level, const char* message);

/* antumbra_context_desc.flags */
enum {
    /* During each [gl] call, route KHR_debug messages of the library's own GL calls to the
     * log callback (the host's debug callback is swapped back before the call returns).
     * Needs a debug GL context to see anything. */
    ANTUMBRA_CONTEXT_CAPTURE_GL_DEBUG = 1u << 0
};

typedef struct antumbra_context_desc {
    uint32_t struct_size;
    uint32_t flags;
    antumbra_get_proc_address_fn get_proc_address; /* required */
    void* get_proc_address_user;
    antumbra_log_fn log;                           /* optional */
    void* log_user;                                /* kept and passed to `log` */
} antumbra_context_desc;

/* Creates a context on the GL context current on this thread. [gl]
 * Loads the library's own GL entry points through desc->get_proc_address and checks the
 * context is OpenGL 4.5 core or newer. No plugin is loaded yet.
 * Errors: INVALID_ARGUMENT (desc or out NULL, get_proc_address NULL), STRUCT_SIZE,
 *         UNSUPPORTED (no GL context current or GL older than 4.5).
 * Pointer lifetime: desc is read during the call; log/log_user are kept. */
ANTUMBRA_API antumbra_status antumbra_context_create(const antumbra_context_desc* desc,
                                                     antumbra_context** out_context);

/* Destroys the context with every technique, scene and plugin made from it, deleting the
 * GL objects they made and unloading the plugins. NULL is ignored. [gl] */
ANTUMBRA_API void antumbra_context_destroy(antumbra_context* context);

/* Returns the message of the most recent failed call on `context`, or, with NULL, of the
 * most recent failed call on this thread that had no context to hold it: a failed
 * antumbra_context_create, or a call whose first argument (context, scene, plugin or
 * technique) was NULL ("antumbra_mesh_create: scene is NULL"). "" when there is none.
 * [no-gl] The string is valid until the next call on the same context (or thread). */
ANTUMBRA_API const char* antumbra_get_error_message(const antumbra_context* context);

/* A short English name of a status code ("ANTUMBRA_ERROR_OUT_OF_RANGE"). [no-gl], static. */
ANTUMBRA_API const char* antumbra_status_name(antumbra_status status);

/* The library's version as (major << 22) | (minor << 12) | patch. [no-gl] */
ANTUMBRA_API uint32_t antumbra_library_version(void);

/* ------------------------------------------------------------------------------------ */
/* Plugins and what each technique declares                                              */
/* ------------------------------------------------------------------------------------ */

typedef struct antumbra_technique_info {
    uint32_t struct_size;
    uint32_t interface_version;    /* the plugin interface version negotiated at load */
    const char* name;              /* stable identifier, [a-z0-9_], e.g. "shadowmap" */
    const char* description;       /* one sentence for people */
    const char* version;           /* the plugin's own version string */
    const char* path;              /* the file it was loaded from */
    uint32_t light_types;          /* ANTUMBRA_LIGHT_BIT(type) of each supported light type;
                                      ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_NONE) for AO */
    antumbra_output_kind output;
    uint32_t flags;                /* ANTUMBRA_TECHNIQUE_* */
    uint32_t param_count;
} antumbra_technique_info;

/* Loads one plugin file. [no-gl] (the plugin's entry point must not touch GL)
 * The plugin's antumbra_plugin_entry is called once to negotiate the interface version;
 * a plugin that speaks no version in this library's range is refused and unloaded, with a
 * message naming both ranges. Loading a file already loaded returns the same plugin.
 * Errors: INVALID_ARGUMENT, NOT_FOUND (no such file), LOAD_FAILED (dlopen failed, no
 *         antumbra_plugin_entry, or the entry failed), INCOMPATIBLE, PLUGIN (the table it
 *         returned is malformed: NULL function, bad parameter description).
 * Pointer lifetime: the plugin stays loaded until antumbra_context_destroy. */
ANTUMBRA_API antumbra_status antumbra_plugin_load(antumbra_context* context, const char* path,
                                                  antumbra_plugin** out_plugin);

/* Loads every "*.so" (".dll", ".dylib") plugin in `folder`, skipping (and logging) files
 * that fail to load. folder == NULL means ANTUMBRA_PLUGIN_PATH (':'-separated folders) if
 * that environment variable is set, else the default plugin folder (see
 * antumbra_default_plugin_folder). out_loaded_count (optional) receives how many plugins
 * are loaded in the context afterwards. [no-gl]
 * Errors: INVALID_ARGUMENT, NOT_FOUND (the folder does not exist). */
ANTUMBRA_API antumbra_status antumbra_plugin_scan(antumbra_context* context, const char* folder,
                                                  uint32_t* out_loaded_count);

/* The folder plugins are searched in by default: "plugins" beside the library's own folder
 * in a build tree (build/lib -> build/plugins), else <libdir>/antumbra/plugins of the
 * install. [no-gl] The string is static. */
ANTUMBRA_API const char* antumbra_default_plugin_folder(void);

/* Number of loaded plugins and the plugin at an index (0 .. count-1, in load order);
 * antumbra_plugin_get returns NULL for an index out of range. [no-gl] */
ANTUMBRA_API uint32_t antumbra_plugin_count(const antumbra_context* context);
ANTUMBRA_API antumbra_plugin* antumbra_plugin_get(antumbra_context* context, uint32_t index);

/* Finds a loaded plugin by technique name. Errors: INVALID_ARGUMENT, NOT_FOUND. [no-gl] */
ANTUMBRA_API antumbra_status antumbra_plugin_find(antumbra_context* context, const char* name,
                                                  antumbra_plugin** out_plugin);

/* What the plugin's technique declares. Errors: INVALID_ARGUMENT, STRUCT_SIZE. [no-gl] */
ANTUMBRA_API antumbra_status antumbra_plugin_get_info(const antumbra_plugin* plugin,
                                                      antumbra_technique_info* out_info);

/* ------------------------------------------------------------------------------------ */
/* Parameters as data                                                                    */
/* ------------------------------------------------------------------------------------ */

/* Every value is carried as a double (exact for bool, int and enum values). */
typedef struct antumbra_param_info {
    uint32_t struct_size;
    uint32_t id;                     /* stable across plugin versions; the get/set key */
    const char* name;                /* stable identifier, e.g. "resolution" */
    const char* description;
    antumbra_param_type type;
    uint32_t flags;                  /* ANTUMBRA_PARAM_* */
    double min_value;
    double max_value;
    double default_value;
    uint32_t enum_count;             /* ENUM: number of labels; values are 0 .. enum_count-1 */
    const char* const* enum_labels;  /* ENUM: enum_count labels, else NULL */
    uint32_t sweep_count;            /* values a benchmark should try (may be 0) */
    const double* sweep_values;
} antumbra_param_info;

/* Describes parameter `index` (0 .. info.param_count-1). [no-gl]
 * Errors: INVALID_ARGUMENT, STRUCT_SIZE, OUT_OF_RANGE (index). */
ANTUMBRA_API antumbra_status antumbra_plugin_get_param_info(const antumbra_plugin* plugin,
                                                            uint32_t index,
                                                            antumbra_param_info* out_info);
/* Finds a parameter by name and gives its id. Errors: INVALID_ARGUMENT, NOT_FOUND. [no-gl] */
ANTUMBRA_API antumbra_status antumbra_plugin_find_param(const antumbra_plugin* plugin,
                                                        const char* name, uint32_t* out_id);

/* ------------------------------------------------------------------------------------ */
/* Scene input                                                                           */
/* ------------------------------------------------------------------------------------ */

typedef struct antumbra_mesh { uint32_t id; } antumbra_mesh;
typedef struct antumbra_instance { uint32_t id; } antumbra_instance;
typedef struct antumbra_light { uint32_t id; } antumbra_light;

/* Creates an empty scene. Scenes are independent of techniques: one scene may be rendered
 * by any number of techniques of the same context. [gl]
 * Errors: INVALID_ARGUMENT. */
ANTUMBRA_API antumbra_status antumbra_scene_create(antumbra_context* context,
                                                   antumbra_scene** out_scene);
/* Destroys a scene and its GL buffers. NULL is ignored. [gl] */
ANTUMBRA_API void antumbra_scene_destroy(antumbra_scene* scene);

/* A triangle mesh, from CPU arrays or from the host's own GL buffers. */
typedef struct antumbra_mesh_desc {
    uint32_t struct_size;
    uint32_t vertex_count;           /* required, > 0 */
    uint32_t index_count;            /* a multiple of 3; 0 = non-indexed (vertex_count / 3 triangles) */
    /* CPU source: used when positions != NULL */
    const float* positions;          /* xyz per vertex */
    uint32_t position_stride;        /* bytes between vertices; 0 = 12 */
    const uint32_t* indices;         /* index_count triangle-list indices, or NULL */
    /* GL source: used when positions == NULL; the buffers are read once, during the call */
    uint32_t gl_position_buffer;     /* GL buffer name holding float xyz positions */
    uint32_t gl_position_stride;     /* bytes; 0 = 12 */
    uint64_t gl_position_offset;     /* bytes to the first position */
    uint32_t gl_index_buffer;        /* GL buffer name, or 0 for non-indexed */
    uint32_t gl_index_type;          /* GL_UNSIGNED_INT (0 = that), GL_UNSIGNED_SHORT or GL_UNSIGNED_BYTE */
    uint64_t gl_index_offset;        /* bytes to the first index */
    const char* label;               /* optional, copied; shown in messages */
} antumbra_mesh_desc;

/* Registers a mesh once: copies it into the library's GL buffers and derives, once, what
 * techniques need (bounds, edge adjacency with multiplicities, closedness). Degenerate
 * triangles are kept (techniques skip them). [gl]
 * Errors: INVALID_ARGUMENT (NULL, NaN/Inf position, index >= vertex_count), STRUCT_SIZE,
 *         OUT_OF_RANGE (vertex_count 0, index_count not a multiple of 3), GL (a host buffer
 *         name that is not a buffer or is too small for vertex_count/index_count from its
 *         offset; checked before anything is allocated), OUT_OF_MEMORY (the copies of CPU
 *         arrays could not be allocated), UNSUPPORTED / INVALID_STATE (no or the wrong GL
 *         context current). */
ANTUMBRA_API antumbra_status antumbra_mesh_create(antumbra_scene* scene,
                                                  const antumbra_mesh_desc* desc,
                                                  antumbra_mesh* out_mesh);
/* antumbra_mesh_info.flags: the topology found once when the mesh was registered. */
enum {
    ANTUMBRA_MESH_CLOSED = 1u << 0,               /* every edge has exactly two triangles
                                                     traversing it in opposite directions */
    ANTUMBRA_MESH_HAS_BOUNDARY = 1u << 1,         /* some edge has one triangle */
    ANTUMBRA_MESH_NON_MANIFOLD = 1u << 2,         /* some edge has three or more triangles */
    ANTUMBRA_MESH_INCONSISTENT_WINDING = 1u << 3, /* two triangles traverse an edge the same way */
    ANTUMBRA_MESH_HAS_DEGENERATE = 1u << 4        /* some triangle has zero area */
};

typedef struct antumbra_mesh_info {
    uint32_t struct_size;
    uint32_t flags;                  /* ANTUMBRA_MESH_* */
    uint32_t vertex_count;
    uint32_t triangle_count;
    uint32_t edge_count;             /* unique edges after welding vertices by position */
    uint32_t boundary_edge_count;
    uint32_t nonmanifold_edge_count;
    uint32_t degenerate_triangle_count;
    float bounds_min[3];             /* object space */
    float bounds_max[3];
    uint64_t gpu_memory_bytes;
} antumbra_mesh_info;

/* What the library derived from a registered mesh (a host can tell, e.g., whether an
 * exact shadow-volume technique sees it as closed). [no-gl]
 * Errors: INVALID_ARGUMENT, STRUCT_SIZE, INVALID_HANDLE. */
ANTUMBRA_API antumbra_status antumbra_mesh_get_info(const antumbra_scene* scene, antumbra_mesh mesh,
                                                    antumbra_mesh_info* out_info);

/* New positions for a registered mesh (skinned or deforming geometry): the same vertex
 * count and the same triangles, from CPU memory or from the host's GL buffer. */
typedef struct antumbra_mesh_positions_desc {
    uint32_t struct_size;
    uint32_t vertex_count;           /* required: the mesh's vertex_count */
    /* CPU source: used when positions != NULL */
    const float* positions;          /* xyz per vertex */
    uint32_t position_stride;        /* bytes between vertices; 0 = 12 */
    /* GL source: used when positions == NULL; read during the call */
    uint32_t gl_position_buffer;     /* GL buffer name holding float xyz positions */
    uint32_t gl_position_stride;     /* bytes; 0 = 12 */
    uint32_t reserved;               /* must be 0 */
    uint64_t gl_position_offset;     /* bytes to the first position */
} antumbra_mesh_positions_desc;

/* Replaces a mesh's vertex positions, keeping its triangles and the topology derived at
 * registration (edge adjacency, welding, the ANTUMBRA_MESH_* flags and counts): a
 * deformation that moves vertices but keeps the surface's connectivity. Bounds are
 * recomputed (the mesh's, and the world bounds of every instance of it), and the scene's
 * geometry generation changes, so every cached result that depended on the old positions
 * (shadow maps, silhouettes) is re-made at the next prepare/render. On failure nothing
 * changes. [gl]
 * Errors: INVALID_ARGUMENT (NULL, NaN/Inf position, no source, reserved not 0),
 *         STRUCT_SIZE, INVALID_HANDLE (mesh), OUT_OF_RANGE (vertex_count differs from the
 *         mesh's, stride below 12), GL (a host buffer that is not a buffer, too small or
 *         mapped). */
ANTUMBRA_API antumbra_status antumbra_mesh_update_positions(antumbra_scene* scene, antumbra_mesh mesh,
                                                            const antumbra_mesh_positions_desc* desc);

/* Destroys a mesh; fails with INVALID_STATE while an instance still uses it (or while the
 * wrong GL context is current, UNSUPPORTED with none). [gl] */
ANTUMBRA_API antumbra_status antumbra_mesh_destroy(antumbra_scene* scene, antumbra_mesh mesh);

/* antumbra_instance_desc.flags */
enum {
    ANTUMBRA_INSTANCE_NO_CAST = 1u << 0,    /* casts no shadow (left out of shadow passes) */
    ANTUMBRA_INSTANCE_NO_RECEIVE = 1u << 1, /* receives none: advisory; the mask is computed
                                               for every depth pixel, the library uses it to
                                               skip work (light frusta fitted to receivers) */
    ANTUMBRA_INSTANCE_HIDDEN = 1u << 2      /* ignored entirely */
};

typedef struct antumbra_instance_desc {
    uint32_t struct_size;
    uint32_t flags;                  /* ANTUMBRA_INSTANCE_*; 0 = casts and receives */
    antumbra_mesh mesh;              /* required */
    double model[16];                /* object to world, column-major; all zero = identity */
} antumbra_instance_desc;

/* Places a mesh in the world. [no-gl]
 * Errors: INVALID_ARGUMENT (NULL, NaN/Inf in model, a singular model matrix: one whose
 *         columns are linearly dependent; any uniform or per-axis scale is accepted),
 *         STRUCT_SIZE, INVALID_HANDLE (mesh, also a mesh handle of another scene),
 *         OUT_OF_RANGE (the mesh's bounds in the world reach beyond
 *         ANTUMBRA_MAX_WORLD_COORDINATE). */
ANTUMBRA_API antumbra_status antumbra_instance_create(antumbra_scene* scene,
                                                      const antumbra_instance_desc* desc,
                                                      antumbra_instance* out_instance);
/* Replaces an instance's flags and model matrix (a moving object). [no-gl]
 * Errors: as antumbra_instance_create, plus INVALID_HANDLE (instance). */
ANTUMBRA_API antumbra_status antumbra_instance_update(antumbra_scene* scene,
                                                      antumbra_instance instance,
                                                      const antumbra_instance_desc* desc);
/* Removes an instance. [no-gl]  Errors: INVALID_ARGUMENT, INVALID_HANDLE. */
ANTUMBRA_API antumbra_status antumbra_instance_destroy(antumbra_scene* scene,
                                                       antumbra_instance instance);

/* antumbra_light_desc.flags */
enum {
    ANTUMBRA_LIGHT_NO_SHADOWS = 1u << 0 /* the light casts no shadow: visibility 1 wherever
                                           it reaches, and no shadow pass runs for it */
};

typedef struct antumbra_light_desc {
    uint32_t struct_size;
    antumbra_light_type type;        /* required */
    uint32_t flags;                  /* ANTUMBRA_LIGHT_* */
    uint32_t reserved;               /* must be 0 */
    double position[3];              /* world position; centre for area lights; unused for
                                        directional */
    double direction[3];             /* directional: the direction light travels; spot: the cone
                                        axis; rect/disc: the normal of the emitting face (light
                                        leaves into the half-space it points to). Normalized by
                                        the library; must be non-zero where used. */
    double up[3];                    /* rect: the direction of its height; projected
                                        perpendicular to `direction`; zero = any (fixed rule) */
    double range;                    /* spot/point/area: no light beyond this distance; 0 = unlimited */
    double spot_angle;               /* spot: half-angle of the cone in radians, (0, pi/2) */
    double size[2];                  /* rect: full width and height; disc and sphere: radius in
                                        size[0]; must be > 0 for area lights */
} antumbra_light_desc;

/* Adds a light. [no-gl] The description is copied (normalized); `desc` may go at once.
 * Errors: INVALID_ARGUMENT (NULL, NaN/Inf, zero direction, bad type), STRUCT_SIZE,
 *         OUT_OF_RANGE (spot_angle, size, range < 0, a position or size beyond
 *         ANTUMBRA_MAX_WORLD_COORDINATE). */
ANTUMBRA_API antumbra_status antumbra_light_create(antumbra_scene* scene,
                                                   const antumbra_light_desc* desc,
                                                   antumbra_light* out_light);
/* Replaces a light's description (a moving light: cached shadow maps of it are re-made at
 * the next prepare). [no-gl]
 * Errors: as antumbra_light_create, plus INVALID_HANDLE (light). */
ANTUMBRA_API antumbra_status antumbra_light_update(antumbra_scene* scene, antumbra_light light,
                                                   const antumbra_light_desc* desc);
/* Removes a light. [no-gl]  Errors: INVALID_ARGUMENT, INVALID_HANDLE. */
ANTUMBRA_API antumbra_status antumbra_light_destroy(antumbra_scene* scene, antumbra_light light);

/* GPU memory the scene's buffers hold, in bytes; 0 for NULL. [no-gl] */
ANTUMBRA_API uint64_t antumbra_scene_gpu_memory(const antumbra_scene* scene);

/* ------------------------------------------------------------------------------------ */
/* Techniques and frames                                                                 */
/* ------------------------------------------------------------------------------------ */

/* Creates an instance of a plugin's technique with every parameter at its default. [gl]
 * GL resources are made lazily, at the first prepare/render.
 * Errors: INVALID_ARGUMENT, INVALID_STATE (plugin from another context), PLUGIN. */
ANTUMBRA_API antumbra_status antumbra_technique_create(antumbra_context* context,
                                                       antumbra_plugin* plugin,
                                                       antumbra_technique** out_technique);
/* Destroys a technique and its GL objects. NULL is ignored. [gl] */
ANTUMBRA_API void antumbra_technique_destroy(antumbra_technique* technique);

/* The plugin a technique was made from; NULL for NULL. [no-gl] The pointer lives as long
 * as the context. */
ANTUMBRA_API antumbra_plugin* antumbra_technique_plugin(const antumbra_technique* technique);

/* Extensions (CLAP's model; the rule is in docs/design.md): a technique's optional
 * capability `id`, a versioned string "antumbra.<name>/<n>" (e.g.
 * ANTUMBRA_EXT_SHADOW_MAP_EXPORT), or NULL when its plugin does not offer it. The result
 * points at the extension's frozen table of functions (defined in the extension's own
 * header); its functions take *out_instance first. [no-gl]
 * Pointer lifetime: the table and *out_instance stay valid until the technique is
 * destroyed or re-created (a NEEDS_RECREATE parameter changed and a prepare/render ran):
 * ask again after either. Returns NULL (and *out_instance = NULL) for NULL arguments. */
ANTUMBRA_API const void* antumbra_technique_get_extension(antumbra_technique* technique, const char* id,
                                                          void** out_instance);

/* Reads/writes a parameter by id (see antumbra_param_info.id). Set checks the value against
 * the declared type and range; a refused value leaves the parameter unchanged. [no-gl]
 * Errors: INVALID_ARGUMENT (NULL, NaN, non-integer for bool/int/enum), NOT_FOUND (id),
 *         OUT_OF_RANGE (value outside [min, max] or the enum). */
ANTUMBRA_API antumbra_status antumbra_technique_get_param(const antumbra_technique* technique,
                                                          uint32_t id, double* out_value);
ANTUMBRA_API antumbra_status antumbra_technique_set_param(antumbra_technique* technique,
                                                          uint32_t id, double value);

/* A GL image the host owns, by name: a 2D texture (level 0) or a renderbuffer. */
enum {
    ANTUMBRA_GL_TEXTURE_2D = 0x0DE1,   /* GL_TEXTURE_2D (also what 0 means) */
    ANTUMBRA_GL_RENDERBUFFER = 0x8D41  /* GL_RENDERBUFFER */
};
typedef struct antumbra_gl_image {
    uint32_t name;
    uint32_t target;                 /* ANTUMBRA_GL_TEXTURE_2D (0 = that) or ANTUMBRA_GL_RENDERBUFFER */
} antumbra_gl_image;

/* antumbra_frame_desc.depth_range */
enum {
    ANTUMBRA_DEPTH_NEGATIVE_ONE_TO_ONE = 0, /* GL default: window depth = (z_ndc + 1) / 2 */
    ANTUMBRA_DEPTH_ZERO_TO_ONE = 1          /* glClipControl(..., GL_ZERO_TO_ONE): depth = z_ndc
                                               (use with reversed-Z projections) */
};
/* antumbra_frame_desc.normal_encoding */
enum {
    ANTUMBRA_NORMALS_SIGNED = 0,    /* rgb = world-space unit normal (float/snorm textures) */
    ANTUMBRA_NORMALS_UNSIGNED = 1   /* rgb = normal * 0.5 + 0.5 (unorm textures) */
};

/* What the host hands a technique per frame. The camera must be the one that produced
 * depth_texture. Finite and infinite far planes are both accepted (an infinite one is
 * recognised from the matrix). */
typedef struct antumbra_frame_desc {
    uint32_t struct_size;
    uint32_t depth_range;            /* ANTUMBRA_DEPTH_* of the projection and depth texture */
    double view[16];                 /* world to camera */
    double projection[16];           /* camera to clip, GL convention */
    int32_t viewport[4];             /* x, y, width, height in target pixels; width, height > 0 */
    uint32_t depth_texture;          /* required: 2D depth (or depth-stencil) texture, level 0 */
    uint32_t normal_texture;         /* optional: 2D texture of world normals, or 0 */
    uint32_t normal_encoding;        /* ANTUMBRA_NORMALS_* */
    uint32_t stencil_mask;           /* stencil bits of depth_stencil the technique may use;
                                        techniques count in the lowest granted contiguous run
                                        starting at bit 0; other bits are never written.
                                        k counting bits count modulo 2^k: a pixel whose count
                                        reaches a multiple of 2^k reads as lit. Grant 8. The
                                        count is bounded by the caster layers a light ray
                                        crosses; the library estimates them per mesh (the
                                        most triangles a ray along one of the mesh's axes
                                        crosses, sampled on a 32x32 grid over its bounds;
                                        half that, rounded up, for a closed mesh the light is
                                        outside of, which counts light-facing crossings only)
                                        and sums the estimates
                                        of the visible casting instances. When that sum
                                        reaches 2^k, render goes on and logs an
                                        ANTUMBRA_LOG_WARNING ("... too few for this scene ...
                                        grant at least N bits"), once until the sum or k
                                        changes. The estimate is not a proof: a ray in another
                                        direction may cross more layers. */
    antumbra_gl_image depth_stencil; /* the host framebuffer's depth-stencil attachment holding
                                        the same depth as depth_texture (may be the same
                                        texture); required by NEEDS_STENCIL techniques, and
                                        by a setting whose parameter description says it
                                        counts in the stencil (arealight's sample_technique =
                                        volumes: the flags are static per plugin); without it
                                        such a call returns ANTUMBRA_ERROR_MISSING_TARGET */
    uint32_t output_texture;         /* required: 2D colour-renderable texture; visibility is
                                        written to its red channel inside the viewport; no
                                        other channel and nothing outside it is written */
} antumbra_frame_desc;

#define ANTUMBRA_MAX_PASSES 16

typedef struct antumbra_pass_stats {
    char name[32];                   /* e.g. "shadow_map", "volumes", "resolve" */
    double gpu_ms;                   /* GPU time of the pass (timer query) */
    uint64_t samples_passed;         /* fragments that passed depth/stencil (GL_SAMPLES_PASSED) */
    uint32_t draw_calls;
    uint32_t primitives;             /* triangles submitted (before culling) */
} antumbra_pass_stats;

/* antumbra_stats.flags (input: what to measure) */
enum {
    ANTUMBRA_STATS_GPU_TIME = 1u << 0, /* time each pass with GL_TIME_ELAPSED queries */
    ANTUMBRA_STATS_SAMPLES = 1u << 1   /* count fragments with GL_SAMPLES_PASSED queries */
};

/* Why the library ran no shadow pass for the light of a call (antumbra_stats.skipped).
 * Decided by light culling (see antumbra_technique_set_culling): visible receivers are
 * the receiving instances (not ANTUMBRA_INSTANCE_NO_RECEIVE) whose world box meets the
 * camera frustum; geometry the host draws into its depth buffer without registering it
 * is not known to the library and is treated as receiving no shadow. */
typedef uint32_t antumbra_skip_reason;
enum {
    ANTUMBRA_SKIP_NONE = 0,        /* the technique ran its passes */
    ANTUMBRA_SKIP_NO_SHADOWS = 1,  /* the light has ANTUMBRA_LIGHT_NO_SHADOWS */
    ANTUMBRA_SKIP_OUT_OF_VIEW = 2, /* its reach (range, cone, the lit side of a rect or disc)
                                      meets no visible receiver */
    ANTUMBRA_SKIP_NO_CASTER = 3,   /* no casting instance stands between the light and a
                                      visible receiver in its reach */
    ANTUMBRA_SKIP_REASON_COUNT = 4,
    ANTUMBRA_SKIP_REASON_FORCE_U32 = 0x7FFFFFFF
};

/* A short name of a skip reason ("out_of_view"; "unknown" outside the enum). [no-gl], static. */
ANTUMBRA_API const char* antumbra_skip_reason_name(antumbra_skip_reason reason);

/* Filled by prepare and render when the caller passes one. Measuring is not free: queries
 * add flushes and waits, so time frames without stats and collect stats in separate calls.
 * While measuring, the host must have no GL_TIME_ELAPSED or GL_SAMPLES_PASSED query active. */
typedef struct antumbra_stats {
    uint32_t struct_size;
    uint32_t flags;                  /* in: ANTUMBRA_STATS_*; 0 = counts only, no queries */
    uint32_t pass_count;             /* out: passes issued (at most ANTUMBRA_MAX_PASSES listed) */
    uint32_t draw_calls;             /* out: all draw and dispatch calls issued */
    uint64_t samples_passed;         /* out: sum over passes (0 without ANTUMBRA_STATS_SAMPLES) */
    uint64_t gpu_memory_bytes;       /* out: GPU memory the technique holds after the call */
    double gpu_ms;                   /* out: sum over passes (0 without ANTUMBRA_STATS_GPU_TIME) */
    uint32_t cached;                 /* out: 1 when prepare found its result still valid and
                                        issued nothing */
    antumbra_skip_reason skipped;    /* out: why the light got no shadow work (ANTUMBRA_SKIP_*),
                                        0 when it got its technique's full passes */
    antumbra_pass_stats passes[ANTUMBRA_MAX_PASSES];
} antumbra_stats;

/* What light culling does for a technique's prepare and render calls. */
typedef uint32_t antumbra_culling;
enum {
    /* Default. A skipped light (antumbra_skip_reason) is handed to the technique as a
     * NO_SHADOWS light, so it writes exactly its own reach mask (1 where the light reaches,
     * 0 beyond its range or cone) with no shadow pass; for every light the technique's passes
     * see only the instances whose box meets the light's reach (nothing outside it can
     * shadow what the light lights). The mask is the one culling OFF writes. */
    ANTUMBRA_CULLING_REACH = 0,
    /* As REACH, but a skipped light runs no pass at all: the output's red channel is set
     * to 1 inside the viewport (one clear; the host's shading applies range and cone). */
    ANTUMBRA_CULLING_WRITE_ONE = 1,
    /* As REACH, but a skipped light runs no pass and leaves the output untouched. */
    ANTUMBRA_CULLING_WRITE_NOTHING = 2,
    /* No culling: every call runs the technique on the whole scene. */
    ANTUMBRA_CULLING_OFF = 3,
    ANTUMBRA_CULLING_FORCE_U32 = 0x7FFFFFFF
};

/* Sets what culling does in this technique's later calls (default ANTUMBRA_CULLING_REACH).
 * Ambient-occlusion calls (light {0}) are never culled. [no-gl]
 * Errors: INVALID_ARGUMENT (NULL technique, a value outside the enum). */
ANTUMBRA_API antumbra_status antumbra_technique_set_culling(antumbra_technique* technique,
                                                            antumbra_culling culling);

/* What culling decides for `light` seen by the camera of `frame`, without rendering:
 * *out_reason receives the ANTUMBRA_SKIP_* a render would report (ANTUMBRA_SKIP_NONE when
 * the light needs its passes). Only frame->view, projection and depth_range are read.
 * [no-gl] Errors: INVALID_ARGUMENT (NULL, NaN/Inf in a matrix), STRUCT_SIZE,
 * INVALID_HANDLE (light). */
ANTUMBRA_API antumbra_status antumbra_light_cull(antumbra_scene* scene, antumbra_light light,
                                                 const antumbra_frame_desc* frame,
                                                 antumbra_skip_reason* out_reason);

/* Prepares what the technique needs for one light and the current scene (e.g. renders the
 * shadow map), so hosts can cache it across frames and views. A prepare whose light,
 * casters and (where it matters, e.g. a directional light fitted to the view) camera did
 * not change issues nothing and reports stats->cached = 1. light is {0} for
 * ambient-occlusion techniques. Leaves the host's GL state unchanged. [gl]
 * Errors: INVALID_ARGUMENT (NULL, NaN/Inf in a matrix, a singular matrix), STRUCT_SIZE,
 *         INVALID_HANDLE (light), UNSUPPORTED (light type; no GL context current),
 *         INVALID_STATE (scene of another antumbra context, the message then stored on both;
 *         a GL context current that is not this context's and shares nothing with it),
 *         MISSING_TARGET, GL, PLUGIN. */
ANTUMBRA_API antumbra_status antumbra_technique_prepare(antumbra_technique* technique,
                                                        antumbra_scene* scene,
                                                        antumbra_light light,
                                                        const antumbra_frame_desc* frame,
                                                        antumbra_stats* stats);

/* Writes the visibility mask of one light (or the AO) into frame->output_texture inside the
 * viewport; prepares first when the prepared state is missing or stale. Leaves the host's
 * GL state unchanged and host stencil bits outside stencil_mask untouched; the granted
 * stencil bits hold unspecified values afterwards. [gl]
 * Errors: as antumbra_technique_prepare. */
ANTUMBRA_API antumbra_status antumbra_technique_render(antumbra_technique* technique,
                                                       antumbra_scene* scene,
                                                       antumbra_light light,
                                                       const antumbra_frame_desc* frame,
                                                       antumbra_stats* stats);

/* ------------------------------------------------------------------------------------ */
/* Many lights in one call, and the per-light cache (docs/batch.md)                      */
/* ------------------------------------------------------------------------------------ */

/* The most lights one antumbra_technique_render_lights call takes. */
#define ANTUMBRA_MAX_BATCH_LIGHTS 256u

/* antumbra_light_outputs.kind: where the batch's per-light masks go. Each light's mask is
 * what antumbra_technique_render would write for it alone: visibility in the red channel,
 * inside frame->viewport; no other channel, pixel or layer is written. */
typedef uint32_t antumbra_light_outputs_kind;
enum {
    /* One 2D texture per light: textures[i] receives lights[i] (colour-renderable, at
     * least as large as the viewport needs, all distinct, none the depth or normal texture). */
    ANTUMBRA_LIGHT_OUTPUTS_TEXTURES = 0,
    /* Layers of one GL_TEXTURE_2D_ARRAY with immutable storage (glTextureStorage3D, so
     * that the library can address one layer as a 2D texture view): layer first_layer + i
     * of level 0 receives lights[i]. */
    ANTUMBRA_LIGHT_OUTPUTS_TEXTURE_ARRAY = 1,
    ANTUMBRA_LIGHT_OUTPUTS_KIND_FORCE_U32 = 0x7FFFFFFF
};

typedef struct antumbra_light_outputs {
    uint32_t struct_size;
    antumbra_light_outputs_kind kind;  /* ANTUMBRA_LIGHT_OUTPUTS_* */
    const uint32_t* textures;          /* TEXTURES: one 2D texture name per light */
    uint32_t array_texture;            /* TEXTURE_ARRAY: the GL_TEXTURE_2D_ARRAY name */
    uint32_t first_layer;              /* TEXTURE_ARRAY: the layer of lights[0] */
} antumbra_light_outputs;

/* antumbra_light_stats.result: what the technique did for one light of a batch. */
typedef uint32_t antumbra_light_result;
enum {
    ANTUMBRA_LIGHT_RESULT_NONE = 0,    /* not reached: the call failed before this light */
    ANTUMBRA_LIGHT_RESULT_RAN = 1,     /* its prepared state (shadow map, ...) was made anew */
    ANTUMBRA_LIGHT_RESULT_CACHED = 2,  /* its prepared state was reused from the cache; only
                                          the screen pass ran */
    ANTUMBRA_LIGHT_RESULT_SKIPPED = 3, /* no shadow pass was needed (NO_SHADOWS, nothing
                                          casts in its reach): its mask is the lit/unlit test
                                          alone */
    ANTUMBRA_LIGHT_RESULT_FORCE_U32 = 0x7FFFFFFF
};

/* What one light of a batch cost and whether its cache entry was used. */
typedef struct antumbra_light_stats {
    uint32_t struct_size;
    uint32_t light_id;                 /* out: lights[i].id */
    antumbra_light_result result;      /* out: ANTUMBRA_LIGHT_RESULT_* */
    uint32_t pass_count;               /* out: passes issued for this light alone (a batched
                                          pass shared by every light is counted in the
                                          call's antumbra_stats, not here) */
    uint32_t draw_calls;               /* out */
    uint32_t evictions;                /* out: cache entries evicted to make room for it */
    uint64_t cache_bytes;              /* out: GPU memory its cache entry holds after the call */
    double gpu_ms;                     /* out: with ANTUMBRA_STATS_GPU_TIME in stats->flags */
} antumbra_light_stats;

/* Renders the masks of `light_count` lights of `scene` in one call: the same masks, pixel
 * for pixel, as one antumbra_technique_render per light with frame->output_texture set to
 * that light's output. A plugin offering the "antumbra.light_batch/1" extension
 * (include/antumbra/ext/light_batch.h) renders the batch itself (e.g. every shadow map of
 * the batch, then one screen pass for all lights); for any other plugin the library runs
 * the single-light render once per light. The whole batch is validated before anything is
 * drawn. Leaves the host's GL state unchanged. [gl]
 * frame: as for antumbra_technique_render, except that frame->output_texture must be 0
 *        (the outputs are `outputs`).
 * stats (optional): the sum over the batch (pass_count, draw_calls, samples, gpu_ms;
 *        cached = 1 only when every light was cached).
 * light_stats (optional): light_count entries, each with struct_size set; entry i
 *        describes lights[i]. Written also when the call fails (lights not reached read
 *        ANTUMBRA_LIGHT_RESULT_NONE).
 * Errors: as antumbra_technique_render, plus INVALID_ARGUMENT (lights or outputs NULL,
 *         light_count 0, a light twice, frame->output_texture not 0, an unknown outputs
 *         kind, outputs->textures NULL, two outputs the same texture), OUT_OF_RANGE
 *         (light_count above ANTUMBRA_MAX_BATCH_LIGHTS, layers beyond the array's),
 *         MISSING_TARGET (an output that is not a colour-renderable 2D texture, or not an
 *         immutable 2D array texture, or too small). A failure while drawing (GL, PLUGIN)
 *         may leave the masks of lights before the failing one written; light_stats says
 *         which.
 * Pointer lifetime: every pointer is read during the call only. */
ANTUMBRA_API antumbra_status antumbra_technique_render_lights(antumbra_technique* technique,
                                                              antumbra_scene* scene,
                                                              const antumbra_light* lights,
                                                              uint32_t light_count,
                                                              const antumbra_frame_desc* frame,
                                                              const antumbra_light_outputs* outputs,
                                                              antumbra_stats* stats,
                                                              antumbra_light_stats* light_stats);

/* The per-light cache of a technique instance (shadow maps kept per light, so that lights
 * A, B, A reuse A's map). A technique keeps an entry per light it rendered, re-made only
 * when what it depends on changed (the light, the casters within its reach, the map
 * settings, and for a directional light fitted to the view the fitted frustum), and evicts
 * the least recently used entries while their GPU memory exceeds the budget. */
typedef struct antumbra_cache_info {
    uint32_t struct_size;
    uint32_t per_light;                /* 1: the technique keeps a cache entry per light
                                          ("antumbra.light_cache/1"); 0: it keeps at most
                                          one result and the budget does not apply */
    uint32_t entries;                  /* cache entries held now */
    uint32_t reserved;
    uint64_t bytes;                    /* GPU memory the entries hold */
    uint64_t budget_bytes;             /* the budget set (0 = unlimited) */
    uint64_t hits;                     /* since the technique was created or re-created */
    uint64_t misses;
    uint64_t evictions;
} antumbra_cache_info;

/* Sets the GPU memory the technique's per-light cache may hold, in bytes (0 = unlimited,
 * the default). Entries beyond it are evicted at once, least recently used first; the
 * entry of the light being rendered is always made (a budget below one entry still renders
 * correctly) and evicted after its call. The value is kept across re-creation. For a
 * technique without a per-light cache it is stored and has no effect. [gl] (eviction
 * deletes GL objects)
 * Errors: INVALID_ARGUMENT (technique NULL), UNSUPPORTED / INVALID_STATE (no or the wrong
 *         GL context current), PLUGIN. */
ANTUMBRA_API antumbra_status antumbra_technique_set_cache_budget(antumbra_technique* technique,
                                                                 uint64_t budget_bytes);

/* Marks the cached result of one light (light.id != 0) or of every light (light.id == 0)
 * stale: its next prepare/render re-makes it (and reports it as not cached). Works for
 * every plugin. The scene is needed only to check the handle. [no-gl]
 * Errors: INVALID_ARGUMENT (technique or scene NULL), INVALID_HANDLE (light not in scene),
 *         INVALID_STATE (scene of another context), PLUGIN. */
ANTUMBRA_API antumbra_status antumbra_technique_invalidate(antumbra_technique* technique,
                                                           antumbra_scene* scene,
                                                           antumbra_light light);

/* What the per-light cache holds now. [no-gl]
 * Errors: INVALID_ARGUMENT, STRUCT_SIZE, PLUGIN. */
ANTUMBRA_API antumbra_status antumbra_technique_get_cache_info(const antumbra_technique* technique,
                                                               antumbra_cache_info* out_info);

#ifdef __cplusplus
}
#endif

#endif /* ANTUMBRA_ANTUMBRA_H */
