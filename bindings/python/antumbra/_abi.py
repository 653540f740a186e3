"""The C ABI of include/antumbra/antumbra.h as ctypes declarations.

Everything that crosses the boundary is declared here once: the constants, the structs
(checked field by field against the C compiler by tests/test_abi_layout.py), the callback
types, and one table with the argtypes, restype and error handling of every function.
Nothing outside this module names a C type.
"""
from __future__ import annotations

import ctypes
from ctypes import (CFUNCTYPE, POINTER, Structure, c_char, c_char_p, c_double, c_float,
                    c_int32, c_uint32, c_uint64, c_void_p)
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

# The binding speaks this library ABI: same major version, at least this minor.
ABI_MAJOR = 0
ABI_MIN_MINOR = 1

# --- status codes -----------------------------------------------------------------------
OK = 0
ERROR_INVALID_ARGUMENT = 1
ERROR_STRUCT_SIZE = 2
ERROR_OUT_OF_RANGE = 3
ERROR_INVALID_HANDLE = 4
ERROR_NOT_FOUND = 5
ERROR_LOAD_FAILED = 6
ERROR_INCOMPATIBLE = 7
ERROR_UNSUPPORTED = 8
ERROR_MISSING_TARGET = 9
ERROR_GL = 10
ERROR_OUT_OF_MEMORY = 11
ERROR_PLUGIN = 12
ERROR_INVALID_STATE = 13

# --- enumerations and flags -------------------------------------------------------------
LIGHT_NONE = 0
LIGHT_DIRECTIONAL = 1
LIGHT_SPOT = 2
LIGHT_POINT = 3
LIGHT_AREA_RECT = 4
LIGHT_AREA_DISC = 5
LIGHT_AREA_SPHERE = 6
LIGHT_TYPE_COUNT = 7

OUTPUT_VISIBILITY = 1
OUTPUT_AMBIENT_OCCLUSION = 2

TECHNIQUE_EXACT = 1 << 0
TECHNIQUE_NEEDS_STENCIL = 1 << 1
TECHNIQUE_NEEDS_NORMALS = 1 << 2
TECHNIQUE_USES_NORMALS = 1 << 3
TECHNIQUE_FRACTIONAL = 1 << 4

PARAM_BOOL = 1
PARAM_INT = 2
PARAM_FLOAT = 3
PARAM_ENUM = 4

PARAM_NEEDS_RECREATE = 1 << 0
PARAM_SWEEP = 1 << 1
PARAM_LOG_SCALE = 1 << 2
PARAM_SAMPLE_COUNT = 1 << 3
PARAM_DEBUG_VIEW = 1 << 4

LOG_DEBUG = 0
LOG_INFO = 1
LOG_WARNING = 2
LOG_ERROR = 3

CONTEXT_CAPTURE_GL_DEBUG = 1 << 0

MESH_CLOSED = 1 << 0
MESH_HAS_BOUNDARY = 1 << 1
MESH_NON_MANIFOLD = 1 << 2
MESH_INCONSISTENT_WINDING = 1 << 3
MESH_HAS_DEGENERATE = 1 << 4

INSTANCE_NO_CAST = 1 << 0
INSTANCE_NO_RECEIVE = 1 << 1
INSTANCE_HIDDEN = 1 << 2

LIGHT_NO_SHADOWS = 1 << 0

GL_TEXTURE_2D = 0x0DE1
GL_RENDERBUFFER = 0x8D41

DEPTH_NEGATIVE_ONE_TO_ONE = 0
DEPTH_ZERO_TO_ONE = 1

NORMALS_SIGNED = 0
NORMALS_UNSIGNED = 1

MAX_PASSES = 16

STATS_GPU_TIME = 1 << 0
STATS_SAMPLES = 1 << 1

MAX_BATCH_LIGHTS = 256
LIGHT_OUTPUTS_TEXTURES = 0
LIGHT_OUTPUTS_TEXTURE_ARRAY = 1
LIGHT_RESULT_NONE = 0
LIGHT_RESULT_RAN = 1
LIGHT_RESULT_CACHED = 2
LIGHT_RESULT_SKIPPED = 3

SKIP_NONE = 0
SKIP_NO_SHADOWS = 1
SKIP_OUT_OF_VIEW = 2
SKIP_NO_CASTER = 3

CULLING_REACH = 0
CULLING_WRITE_ONE = 1
CULLING_WRITE_NOTHING = 2
CULLING_OFF = 3

# planner.h
POLICY_EXACT = 0
POLICY_MAX_ERROR = 1
POLICY_BUDGET_MS = 2
PLAN_AMBIENT_OCCLUSION = 1 << 0
PLAN_NO_CULLING = 1 << 1
PLAN_NO_REUSE = 1 << 2
PLAN_KEEP_OUTPUTS = 1 << 3
PLAN_RELATIVE_TARGETS = 1 << 4
PLAN_DEPTH_BOUNDS = 1 << 5
PLAN_SKIP = 0
PLAN_RUN = 1
PLAN_REUSE = 2
PLAN_MAX_PARAMS = 8

# --- opaque objects and handles ---------------------------------------------------------


class antumbra_context(Structure):
    pass


class antumbra_plugin(Structure):
    pass


class antumbra_technique(Structure):
    pass


class antumbra_scene(Structure):
    pass


class antumbra_planner(Structure):
    pass


ContextPtr = POINTER(antumbra_context)
PluginPtr = POINTER(antumbra_plugin)
TechniquePtr = POINTER(antumbra_technique)
ScenePtr = POINTER(antumbra_scene)
PlannerPtr = POINTER(antumbra_planner)


class antumbra_mesh(Structure):
    _fields_ = [("id", c_uint32)]


class antumbra_instance(Structure):
    _fields_ = [("id", c_uint32)]


class antumbra_light(Structure):
    _fields_ = [("id", c_uint32)]


# --- callbacks --------------------------------------------------------------------------
# antumbra_proc (*)(void* user, const char* name): the GL function address comes back as
# a plain pointer-sized integer, which is what a void (*)(void) is on every ABI we target.
get_proc_address_fn = CFUNCTYPE(c_void_p, c_void_p, c_char_p)
log_fn = CFUNCTYPE(None, c_void_p, c_uint32, c_char_p)

# --- structs ----------------------------------------------------------------------------


class antumbra_context_desc(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("flags", c_uint32),
        ("get_proc_address", get_proc_address_fn),
        ("get_proc_address_user", c_void_p),
        ("log", log_fn),
        ("log_user", c_void_p),
    ]


class antumbra_technique_info(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("interface_version", c_uint32),
        ("name", c_char_p),
        ("description", c_char_p),
        ("version", c_char_p),
        ("path", c_char_p),
        ("light_types", c_uint32),
        ("output", c_uint32),
        ("flags", c_uint32),
        ("param_count", c_uint32),
    ]


class antumbra_param_info(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("id", c_uint32),
        ("name", c_char_p),
        ("description", c_char_p),
        ("type", c_uint32),
        ("flags", c_uint32),
        ("min_value", c_double),
        ("max_value", c_double),
        ("default_value", c_double),
        ("enum_count", c_uint32),
        ("enum_labels", POINTER(c_char_p)),
        ("sweep_count", c_uint32),
        ("sweep_values", POINTER(c_double)),
    ]


class antumbra_mesh_desc(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("vertex_count", c_uint32),
        ("index_count", c_uint32),
        ("positions", POINTER(c_float)),
        ("position_stride", c_uint32),
        ("indices", POINTER(c_uint32)),
        ("gl_position_buffer", c_uint32),
        ("gl_position_stride", c_uint32),
        ("gl_position_offset", c_uint64),
        ("gl_index_buffer", c_uint32),
        ("gl_index_type", c_uint32),
        ("gl_index_offset", c_uint64),
        ("label", c_char_p),
    ]


class antumbra_mesh_positions_desc(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("vertex_count", c_uint32),
        ("positions", POINTER(c_float)),
        ("position_stride", c_uint32),
        ("gl_position_buffer", c_uint32),
        ("gl_position_stride", c_uint32),
        ("reserved", c_uint32),
        ("gl_position_offset", c_uint64),
    ]


class antumbra_mesh_info(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("flags", c_uint32),
        ("vertex_count", c_uint32),
        ("triangle_count", c_uint32),
        ("edge_count", c_uint32),
        ("boundary_edge_count", c_uint32),
        ("nonmanifold_edge_count", c_uint32),
        ("degenerate_triangle_count", c_uint32),
        ("bounds_min", c_float * 3),
        ("bounds_max", c_float * 3),
        ("gpu_memory_bytes", c_uint64),
    ]


class antumbra_instance_desc(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("flags", c_uint32),
        ("mesh", antumbra_mesh),
        ("model", c_double * 16),
    ]


class antumbra_light_desc(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("type", c_uint32),
        ("flags", c_uint32),
        ("reserved", c_uint32),
        ("position", c_double * 3),
        ("direction", c_double * 3),
        ("up", c_double * 3),
        ("range", c_double),
        ("spot_angle", c_double),
        ("size", c_double * 2),
    ]


class antumbra_gl_image(Structure):
    _fields_ = [
        ("name", c_uint32),
        ("target", c_uint32),
    ]


class antumbra_frame_desc(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("depth_range", c_uint32),
        ("view", c_double * 16),
        ("projection", c_double * 16),
        ("viewport", c_int32 * 4),
        ("depth_texture", c_uint32),
        ("normal_texture", c_uint32),
        ("normal_encoding", c_uint32),
        ("stencil_mask", c_uint32),
        ("depth_stencil", antumbra_gl_image),
        ("output_texture", c_uint32),
    ]


class antumbra_pass_stats(Structure):
    _fields_ = [
        ("name", c_char * 32),
        ("gpu_ms", c_double),
        ("samples_passed", c_uint64),
        ("draw_calls", c_uint32),
        ("primitives", c_uint32),
    ]


class antumbra_stats(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("flags", c_uint32),
        ("pass_count", c_uint32),
        ("draw_calls", c_uint32),
        ("samples_passed", c_uint64),
        ("gpu_memory_bytes", c_uint64),
        ("gpu_ms", c_double),
        ("cached", c_uint32),
        ("skipped", c_uint32),
        ("passes", antumbra_pass_stats * MAX_PASSES),
    ]


class antumbra_light_outputs(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("kind", c_uint32),
        ("textures", POINTER(c_uint32)),
        ("array_texture", c_uint32),
        ("first_layer", c_uint32),
    ]


class antumbra_light_stats(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("light_id", c_uint32),
        ("result", c_uint32),
        ("pass_count", c_uint32),
        ("draw_calls", c_uint32),
        ("evictions", c_uint32),
        ("cache_bytes", c_uint64),
        ("gpu_ms", c_double),
    ]


class antumbra_planner_desc(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("reserved", c_uint32),
        ("calibration_path", c_char_p),
    ]


class antumbra_plan_policy(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("kind", c_uint32),
        ("flags", c_uint32),
        ("reserved", c_uint32),
        ("max_misclassified", c_double),
        ("max_mae", c_double),
        ("budget_ms", c_double),
    ]


class antumbra_plan_entry(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("action", c_uint32),
        ("light", antumbra_light),
        ("skip_reason", c_uint32),
        ("plugin", PluginPtr),
        ("hard_by_penumbra", c_uint32),
        ("param_count", c_uint32),
        ("param_ids", c_uint32 * PLAN_MAX_PARAMS),
        ("param_values", c_double * PLAN_MAX_PARAMS),
        ("predicted_ms", c_double),
        ("predicted_error", c_double),
        ("penumbra_pixels", c_double),
        ("executed", c_uint32),
        ("cached", c_uint32),
        ("pass_count", c_uint32),
        ("reserved", c_uint32),
        ("gpu_ms", c_double),
    ]


class antumbra_cache_info(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("per_light", c_uint32),
        ("entries", c_uint32),
        ("reserved", c_uint32),
        ("bytes", c_uint64),
        ("budget_bytes", c_uint64),
        ("hits", c_uint64),
        ("misses", c_uint64),
        ("evictions", c_uint64),
    ]


# Every public struct of antumbra.h and planner.h, by its C name (the layout test walks this).
STRUCTS: Dict[str, type] = {
    cls.__name__: cls
    for cls in (antumbra_context_desc, antumbra_technique_info, antumbra_param_info,
                antumbra_mesh, antumbra_instance, antumbra_light, antumbra_mesh_desc,
                antumbra_mesh_positions_desc, antumbra_mesh_info, antumbra_instance_desc, antumbra_light_desc,
                antumbra_gl_image, antumbra_frame_desc, antumbra_pass_stats, antumbra_stats,
                antumbra_light_outputs, antumbra_light_stats, antumbra_cache_info,
                antumbra_planner_desc, antumbra_plan_policy, antumbra_plan_entry)
}


def new(struct_type: Any) -> Any:
    """A zeroed struct with struct_size set, the ABI's "all zero means default" start."""
    value = struct_type()
    value.struct_size = ctypes.sizeof(struct_type)
    return value


# --- the function table -----------------------------------------------------------------
# Where the message of a failing call lives (antumbra_get_error_message's argument):
#   "context": the first argument is the context;
#   "owner":   the first argument is a plugin, scene or technique whose binding object
#              knows its context (attribute _antumbra_context);
#   "thread":  no context yet (antumbra_context_create): the thread's message, NULL.
# A row whose `errors` is None returns a value, not a status.
Row = Tuple[str, Any, Sequence[Any], Optional[str]]
c_uint32_p = POINTER(c_uint32)
c_double_p = POINTER(c_double)

FUNCTIONS: List[Row] = [
    # name                              restype      argtypes                                               errors
    ("antumbra_context_create",         c_uint32,    [POINTER(antumbra_context_desc), POINTER(ContextPtr)], "thread"),
    ("antumbra_context_destroy",        None,        [ContextPtr],                                          None),
    ("antumbra_get_error_message",      c_char_p,    [ContextPtr],                                          None),
    ("antumbra_status_name",            c_char_p,    [c_uint32],                                            None),
    ("antumbra_library_version",        c_uint32,    [],                                                    None),
    ("antumbra_plugin_load",            c_uint32,    [ContextPtr, c_char_p, POINTER(PluginPtr)],            "context"),
    ("antumbra_plugin_scan",            c_uint32,    [ContextPtr, c_char_p, c_uint32_p],                    "context"),
    ("antumbra_default_plugin_folder",  c_char_p,    [],                                                    None),
    ("antumbra_plugin_count",           c_uint32,    [ContextPtr],                                          None),
    ("antumbra_plugin_get",             PluginPtr,   [ContextPtr, c_uint32],                                None),
    ("antumbra_plugin_find",            c_uint32,    [ContextPtr, c_char_p, POINTER(PluginPtr)],            "context"),
    ("antumbra_plugin_get_info",        c_uint32,    [PluginPtr, POINTER(antumbra_technique_info)],         "owner"),
    ("antumbra_plugin_get_param_info",  c_uint32,    [PluginPtr, c_uint32, POINTER(antumbra_param_info)],   "owner"),
    ("antumbra_plugin_find_param",      c_uint32,    [PluginPtr, c_char_p, c_uint32_p],                     "owner"),
    ("antumbra_scene_create",           c_uint32,    [ContextPtr, POINTER(ScenePtr)],                       "context"),
    ("antumbra_scene_destroy",          None,        [ScenePtr],                                            None),
    ("antumbra_mesh_create",            c_uint32,    [ScenePtr, POINTER(antumbra_mesh_desc), POINTER(antumbra_mesh)], "owner"),
    ("antumbra_mesh_get_info",          c_uint32,    [ScenePtr, antumbra_mesh, POINTER(antumbra_mesh_info)], "owner"),
    ("antumbra_mesh_update_positions",  c_uint32,    [ScenePtr, antumbra_mesh, POINTER(antumbra_mesh_positions_desc)], "owner"),
    ("antumbra_mesh_destroy",           c_uint32,    [ScenePtr, antumbra_mesh],                             "owner"),
    ("antumbra_instance_create",        c_uint32,    [ScenePtr, POINTER(antumbra_instance_desc), POINTER(antumbra_instance)], "owner"),
    ("antumbra_instance_update",        c_uint32,    [ScenePtr, antumbra_instance, POINTER(antumbra_instance_desc)], "owner"),
    ("antumbra_instance_destroy",       c_uint32,    [ScenePtr, antumbra_instance],                         "owner"),
    ("antumbra_light_create",           c_uint32,    [ScenePtr, POINTER(antumbra_light_desc), POINTER(antumbra_light)], "owner"),
    ("antumbra_light_update",           c_uint32,    [ScenePtr, antumbra_light, POINTER(antumbra_light_desc)], "owner"),
    ("antumbra_light_destroy",          c_uint32,    [ScenePtr, antumbra_light],                            "owner"),
    ("antumbra_scene_gpu_memory",       c_uint64,    [ScenePtr],                                            None),
    ("antumbra_technique_create",       c_uint32,    [ContextPtr, PluginPtr, POINTER(TechniquePtr)],        "context"),
    ("antumbra_technique_destroy",      None,        [TechniquePtr],                                        None),
    ("antumbra_technique_plugin",       PluginPtr,   [TechniquePtr],                                        None),
    ("antumbra_technique_get_extension", c_void_p,   [TechniquePtr, c_char_p, POINTER(c_void_p)],           None),
    ("antumbra_technique_get_param",    c_uint32,    [TechniquePtr, c_uint32, c_double_p],                  "owner"),
    ("antumbra_technique_set_param",    c_uint32,    [TechniquePtr, c_uint32, c_double],                    "owner"),
    ("antumbra_technique_prepare",      c_uint32,    [TechniquePtr, ScenePtr, antumbra_light, POINTER(antumbra_frame_desc), POINTER(antumbra_stats)], "owner"),
    ("antumbra_technique_render",       c_uint32,    [TechniquePtr, ScenePtr, antumbra_light, POINTER(antumbra_frame_desc), POINTER(antumbra_stats)], "owner"),
    ("antumbra_technique_render_lights", c_uint32,   [TechniquePtr, ScenePtr, POINTER(antumbra_light), c_uint32, POINTER(antumbra_frame_desc),
                                                      POINTER(antumbra_light_outputs), POINTER(antumbra_stats), POINTER(antumbra_light_stats)], "owner"),
    ("antumbra_technique_set_cache_budget", c_uint32, [TechniquePtr, c_uint64],                              "owner"),
    ("antumbra_technique_invalidate",   c_uint32,    [TechniquePtr, ScenePtr, antumbra_light],              "owner"),
    ("antumbra_technique_get_cache_info", c_uint32,  [TechniquePtr, POINTER(antumbra_cache_info)],          "owner"),
    ("antumbra_skip_reason_name",       c_char_p,    [c_uint32],                                            None),
    ("antumbra_technique_set_culling",  c_uint32,    [TechniquePtr, c_uint32],                              "owner"),
    ("antumbra_light_cull",             c_uint32,    [ScenePtr, antumbra_light, POINTER(antumbra_frame_desc), c_uint32_p], "owner"),
    # planner.h
    ("antumbra_planner_create",         c_uint32,    [ContextPtr, POINTER(antumbra_planner_desc), POINTER(PlannerPtr)], "context"),
    ("antumbra_planner_destroy",        None,        [PlannerPtr],                                          None),
    ("antumbra_plan",                   c_uint32,    [PlannerPtr, ScenePtr, POINTER(antumbra_light), c_uint32, POINTER(antumbra_frame_desc), POINTER(antumbra_plan_policy)], "owner"),
    ("antumbra_plan_entry_count",       c_uint32,    [PlannerPtr],                                          None),
    ("antumbra_plan_get_entry",         c_uint32,    [PlannerPtr, c_uint32, POINTER(antumbra_plan_entry)],  "owner"),
    ("antumbra_plan_execute",           c_uint32,    [PlannerPtr, ScenePtr, POINTER(antumbra_frame_desc), c_uint32_p, c_uint32], "owner"),
    ("antumbra_plan_report",            c_char_p,    [PlannerPtr],                                          None),
]


def _message_context(errors: str, arguments: Tuple[Any, ...]) -> Any:
    if errors == "thread" or not arguments:
        return None
    first = arguments[0]
    if errors == "context":
        return first
    return getattr(first, "_antumbra_context", None)


def make_errcheck(lib: Any, raise_status: Callable[..., None], errors: str) -> Callable[..., Any]:
    """errcheck for a status-returning function: ANTUMBRA_OK passes, anything else raises
    through raise_status(status, status_name, message, function_name)."""

    def errcheck(result: int, func: Any, arguments: Tuple[Any, ...]) -> int:
        where = _message_context(errors, arguments)
        # The binding's Context decides what of the call's log reaches Python's logger:
        # a failure's message is raised, not also logged (_settle_log).
        settle = getattr(where, "_settle_log", None)
        if result == OK:
            if settle is not None:
                settle(None)
            return result
        # Read at once: the message is only valid until the next call on that context.
        raw = lib.antumbra_get_error_message(where)
        message = raw.decode("utf-8", "replace") if raw else ""
        if not message and errors == "owner" and where is None:
            message = "(no message: the call was made on a raw pointer, not a binding object)"
        if settle is not None:
            settle(message)
        name = lib.antumbra_status_name(result).decode("ascii", "replace")
        raise_status(result, name, message, func.__name__)
        return result  # not reached: raise_status raises

    return errcheck


class MissingSymbolError(Exception):
    def __init__(self, missing: List[str]):
        super().__init__(", ".join(missing))
        self.missing = missing


def bind(lib: Any, raise_status: Callable[..., None]) -> None:
    """Declares every function of the table on `lib` (a ctypes.CDLL)."""
    missing = [name for name, _, _, _ in FUNCTIONS if not hasattr(lib, name)]
    if missing:
        raise MissingSymbolError(missing)
    for name, restype, argtypes, errors in FUNCTIONS:
        function = getattr(lib, name)
        function.restype = restype
        function.argtypes = list(argtypes)
        if errors is not None:
            function.errcheck = make_errcheck(lib, raise_status, errors)
