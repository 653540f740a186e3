"""Techniques (plugin instances), the frame a host hands them, and statistics."""
from __future__ import annotations

import ctypes
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Dict, Iterator, MutableMapping, Optional, Sequence, Union

from . import _abi
from .enums import DepthRange, NormalEncoding
from .matrices import MatrixLike, to_column_major
from ._owned import OwnedHandle
from .plugin import Parameter, ParamValue, Plugin

if TYPE_CHECKING:
    from .context import Context
    from .scene import Scene, SceneLight


@dataclass(frozen=True)
class GLImage:
    """A GL image by name: a 2D texture (the default) or a renderbuffer."""
    name: int
    target: int = _abi.GL_TEXTURE_2D

    @classmethod
    def renderbuffer(cls, name: Any) -> "GLImage":
        return cls(gl_name(name), _abi.GL_RENDERBUFFER)


GLName = Union[int, Any]  # a GL name, or an object with .glo (moderngl)


def gl_name(obj: GLName) -> int:
    """The GL name of an int or of an object with a ``glo`` attribute (moderngl objects)."""
    if obj is None:
        return 0
    if isinstance(obj, int):
        return obj
    glo = getattr(obj, "glo", None)
    if glo is None:
        raise TypeError(f"expected a GL name or an object with .glo, not {type(obj).__name__}")
    return int(glo)


def _gl_image(obj: Union[GLName, GLImage]) -> GLImage:
    if isinstance(obj, GLImage):
        return obj
    # moderngl's renderbuffers are the one kind of object whose target is not a texture.
    if type(obj).__name__ == "Renderbuffer" and hasattr(obj, "glo"):
        return GLImage.renderbuffer(obj)
    return GLImage(gl_name(obj))


@dataclass
class Frame:
    """What the host hands a technique per frame (antumbra_frame_desc).

    view, projection: the camera that produced depth_texture, as 4x4 ``m[row, col]``
        matrices (or 16 column-major numbers; see antumbra.matrices).
    viewport: (x, y, width, height) in target pixels; every target's pixel (x, y)
        corresponds, so the viewport may sit inside larger targets.
    depth_texture: the camera's depth (or depth-stencil) 2D texture. Required.
    output_texture: the colour-renderable 2D texture the technique writes visibility to,
        red channel, inside the viewport only. Required.
    normal_texture: optional world-space normals (normal_encoding says how they are stored).
    depth_stencil: the host framebuffer's depth-stencil attachment holding the same depth
        (may be the same texture; a GLImage for a renderbuffer); techniques that need
        stencil use the bits granted by stencil_mask.
    Every GL object is a name or an object with .glo (moderngl textures, renderbuffers).
    """
    view: MatrixLike
    projection: MatrixLike
    viewport: Sequence[int]
    depth_texture: GLName
    output_texture: GLName
    normal_texture: GLName = 0
    normal_encoding: NormalEncoding = NormalEncoding.SIGNED
    depth_stencil: Union[GLName, GLImage] = 0
    stencil_mask: int = 0
    depth_range: DepthRange = DepthRange.NEGATIVE_ONE_TO_ONE

    def to_abi(self) -> _abi.antumbra_frame_desc:
        desc: _abi.antumbra_frame_desc = _abi.new(_abi.antumbra_frame_desc)
        desc.depth_range = int(self.depth_range)
        desc.view[:] = to_column_major(self.view, "view").tolist()
        desc.projection[:] = to_column_major(self.projection, "projection").tolist()
        viewport = [int(v) for v in self.viewport]
        if len(viewport) != 4:
            raise ValueError(f"viewport must be (x, y, width, height), not {self.viewport!r}")
        desc.viewport[:] = viewport
        desc.depth_texture = gl_name(self.depth_texture)
        desc.normal_texture = gl_name(self.normal_texture)
        desc.normal_encoding = int(self.normal_encoding)
        desc.stencil_mask = int(self.stencil_mask)
        image = _gl_image(self.depth_stencil)
        desc.depth_stencil.name = image.name
        desc.depth_stencil.target = image.target
        desc.output_texture = gl_name(self.output_texture)
        return desc


Stats = Dict[str, Any]


def stats_dict(raw: _abi.antumbra_stats) -> Stats:
    """antumbra_stats as a plain dict (passes: a list of dicts, at most MAX_PASSES)."""
    passes = [{
        "name": p.name.decode("utf-8", "replace"),
        "gpu_ms": p.gpu_ms,
        "samples_passed": p.samples_passed,
        "draw_calls": p.draw_calls,
        "primitives": p.primitives,
    } for p in raw.passes[:min(raw.pass_count, _abi.MAX_PASSES)]]
    return {
        "pass_count": raw.pass_count,
        "draw_calls": raw.draw_calls,
        "samples_passed": raw.samples_passed,
        "gpu_memory_bytes": raw.gpu_memory_bytes,
        "gpu_ms": raw.gpu_ms,
        "cached": bool(raw.cached),
        "passes": passes,
    }


class ParameterValues(MutableMapping[str, Union[bool, int, float]]):
    """A technique's parameter values by name: ``tech.params["resolution"] = 2048``.
    Enum parameters read as their index and accept an index or a label."""

    def __init__(self, technique: "Technique"):
        self._technique = technique

    def __getitem__(self, name: str) -> Union[bool, int, float]:
        return self._technique.get_param(name)

    def __setitem__(self, name: str, value: ParamValue) -> None:
        self._technique.set_param(name, value)

    def __delitem__(self, name: str) -> None:
        raise TypeError("parameters cannot be deleted; set them to their default instead")

    def __iter__(self) -> Iterator[str]:
        return (p.name for p in self._technique.plugin.parameters)

    def __len__(self) -> int:
        return len(self._technique.plugin.parameters)

    def __repr__(self) -> str:
        return repr(dict(self))


class Technique(OwnedHandle):
    """An instance of a plugin's technique with its own parameter values and GL
    resources. Made by Context.create_technique(plugin or name)."""

    def __init__(self, context: "Context", plugin: Plugin):
        self._context = context
        self._lib = context._lib
        self._plugin = plugin
        pointer = _abi.TechniquePtr()
        context._flush_deferred()
        context._call_with_callbacks(self._lib.antumbra_technique_create, context, plugin,
                                     ctypes.byref(pointer))
        self._pointer = pointer
        context._adopt(self)
        self.params = ParameterValues(self)

    _destroy_function = "antumbra_technique_destroy"
    _null_pointer = _abi.TechniquePtr

    def _closed_message(self) -> str:
        return f"the {self.name} technique is closed"

    @property
    def plugin(self) -> Plugin:
        return self._plugin

    @property
    def name(self) -> str:
        return self._plugin.info.name

    # -- parameters ------------------------------------------------------------------
    def _parameter(self, name: str) -> Parameter:
        for parameter in self._plugin.parameters:
            if parameter.name == name:
                return parameter
        # Not declared: ask the library, whose NotFoundError names what it looked for.
        return self._plugin.parameter(name)

    def get_param(self, name: str) -> Union[bool, int, float]:
        self._require_open()
        parameter = self._parameter(name)
        value = ctypes.c_double()
        self._lib.antumbra_technique_get_param(self, parameter.id, ctypes.byref(value))
        return parameter.from_abi(value.value)

    def set_param(self, name: str, value: ParamValue) -> None:
        """Sets a parameter; the library checks type and range (OutOfRangeError,
        InvalidArgumentError with its message) and leaves a refused value unchanged."""
        self._require_open()
        parameter = self._parameter(name)
        self._lib.antumbra_technique_set_param(self, parameter.id, parameter.to_abi(value))

    def reset_params(self) -> None:
        """Sets every parameter back to its declared default."""
        self._require_open()
        for parameter in self._plugin.parameters:
            self._lib.antumbra_technique_set_param(self, parameter.id, parameter.default)

    # -- frames ----------------------------------------------------------------------
    def prepare(self, scene: "Scene", light: Optional["SceneLight"], frame: Frame, *,
                stats: bool = False, gpu_time: bool = False,
                samples: bool = False) -> Optional[Stats]:
        """Prepares what the technique needs for `light` (e.g. renders the shadow map). [gl]
        Returns the statistics as a dict when asked for (gpu_time and samples add GL
        queries, and so cost time)."""
        return self._run(self._lib.antumbra_technique_prepare, scene, light, frame,
                         stats, gpu_time, samples)

    def render(self, scene: "Scene", light: Optional["SceneLight"], frame: Frame, *,
               stats: bool = False, gpu_time: bool = False,
               samples: bool = False) -> Optional[Stats]:
        """Writes the visibility mask of `light` (None for ambient-occlusion techniques)
        into frame.output_texture, preparing first when needed; leaves the GL state as it
        was. [gl]"""
        return self._run(self._lib.antumbra_technique_render, scene, light, frame,
                         stats, gpu_time, samples)

    def _run(self, function: Any, scene: "Scene", light: Optional["SceneLight"], frame: Frame,
             stats: bool, gpu_time: bool, samples: bool) -> Optional[Stats]:
        self._require_open()
        scene._require_open()
        if scene.context is not self._context:
            raise ValueError("the scene belongs to another antumbra context")
        handle = _abi.antumbra_light()
        if light is not None:
            light._require_live()
            if light.scene is not scene:
                raise ValueError("the light belongs to another scene")
            handle = light._handle
        desc = frame.to_abi()
        raw_stats = None
        if stats or gpu_time or samples:
            raw_stats = _abi.new(_abi.antumbra_stats)
            raw_stats.flags = ((_abi.STATS_GPU_TIME if gpu_time else 0)
                               | (_abi.STATS_SAMPLES if samples else 0))
        self._context._flush_deferred()
        function(self, scene, handle, ctypes.byref(desc),
                 ctypes.byref(raw_stats) if raw_stats is not None else None)
        return stats_dict(raw_stats) if raw_stats is not None else None

    def __repr__(self) -> str:
        return f"<antumbra.Technique {self.name}{' (closed)' if self.closed else ''}>"

