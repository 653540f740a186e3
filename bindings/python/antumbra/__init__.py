"""antumbra: real-time shadow techniques as plugins, driven from Python.

A ctypes binding over the C ABI (include/antumbra/antumbra.h). A host makes a Context on
its own current OpenGL 4.5 context (a moderngl standalone context is the usual one),
registers its scene once, and per frame hands a technique its own depth texture and an
output texture by GL name; the technique writes visibility (1 lit, 0 shadowed) into the
output's red channel::

    import moderngl, numpy as np, antumbra
    gl = moderngl.create_standalone_context(backend="egl", require=450)
    with antumbra.Context() as ctx:
        ctx.scan_plugins()
        scene = ctx.create_scene()
        box = scene.add_mesh(positions, indices)
        scene.add_instance(box, antumbra.matrices.translation(0, 1, 0))
        sun = scene.add_light(antumbra.Light.directional((0.3, -1, 0.2)))
        tech = ctx.create_technique("shadowmap")
        frame = antumbra.Frame(view, projection, (0, 0, w, h),
                               depth_texture=depth.glo, output_texture=mask.glo)
        stats = tech.render(scene, sun, frame, stats=True)
        visibility = ctx.read_red(mask)

Matrices are numpy ``m[row, col]`` (column vectors); the binding converts to the ABI's
column-major doubles (see antumbra.matrices).
"""
from . import matrices, shapes
from .context import Context, default_plugin_folder, library_path, status_name
from .enums import (DepthRange, LightType, LogLevel, MeshFlags, NormalEncoding, OutputKind,
                    ParamFlags, ParamType, TechniqueFlags)
from .errors import (AntumbraError, ClosedError, GLError, IncompatibleError,
                     InvalidArgumentError, InvalidHandleError, InvalidStateError,
                     LibraryNotFoundError, LoadFailedError, MissingTargetError, NotFoundError,
                     OutOfMemoryError, OutOfRangeError, PluginError, StructSizeError,
                     UnsupportedError)
from .frame import Frame
from .gl_names import GLImage, GLName, HasGLO, gl_name
from .lights import Light
from .planner import PlanEntry, Planner
from .plugin import Parameter, Plugin, TechniqueInfo
from .scene import Instance, Mesh, MeshInfo, Scene, SceneLight
from .targets import Target, Targets
from .technique import (CacheInfo, LightStats, ParameterValues, PassStats, Stats, StencilBitsWarning,
                        Technique)

__version__ = "0.1.0"

__all__ = [
    "AntumbraError", "CacheInfo", "ClosedError", "LightStats", "Context", "DepthRange", "Frame", "GLError", "GLImage",
    "GLName", "HasGLO", "PassStats", "Stats", "StencilBitsWarning", "Target", "Targets",
    "gl_name", "shapes", "IncompatibleError", "Instance", "InvalidArgumentError", "InvalidHandleError",
    "InvalidStateError", "LibraryNotFoundError", "Light", "LightType", "LoadFailedError",
    "LogLevel", "Mesh", "MeshFlags", "MeshInfo", "MissingTargetError", "NormalEncoding",
    "NotFoundError", "OutOfMemoryError", "OutOfRangeError", "OutputKind", "ParamFlags",
    "ParamType", "Parameter", "ParameterValues", "PlanEntry", "Planner", "Plugin", "PluginError", "Scene",
    "SceneLight", "StructSizeError", "Technique", "TechniqueFlags", "TechniqueInfo",
    "UnsupportedError", "default_plugin_folder", "library_path", "matrices", "status_name",
]
