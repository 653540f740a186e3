"""Techniques (plugin instances): parameters, prepare and render, statistics."""
from __future__ import annotations

import ctypes
import warnings
from typing import (TYPE_CHECKING, Any, Iterator, List, Literal, MutableMapping, Optional,
                    Sequence, TypedDict, Union, overload)

from . import _abi
from .enums import LightType
from .errors import MissingTargetError, UnsupportedError
from .frame import Frame
from .gl_names import GLName, gl_name
from ._owned import OwnedHandle
from .plugin import Parameter, ParamValue, Plugin

if TYPE_CHECKING:
    from .context import Context
    from .scene import Scene, SceneLight


class PassStats(TypedDict):
    """One pass of a call (antumbra_pass_stats)."""
    name: str
    gpu_ms: float
    samples_passed: int
    draw_calls: int
    primitives: int


class Stats(TypedDict):
    """What a prepare or render call reports (antumbra_stats): passes issued, draw calls,
    fragments (with samples=True), GPU memory held, GPU time (with gpu_time=True)."""
    pass_count: int
    draw_calls: int
    samples_passed: int
    gpu_memory_bytes: int
    gpu_ms: float
    cached: bool
    skipped: str          # why culling ran no shadow pass: "none", "no_shadows", "out_of_view", "no_caster"
    passes: List[PassStats]


SKIP_REASONS = {_abi.SKIP_NONE: "none", _abi.SKIP_NO_SHADOWS: "no_shadows",
                _abi.SKIP_OUT_OF_VIEW: "out_of_view", _abi.SKIP_NO_CASTER: "no_caster"}

CULLING_MODES = {"reach": _abi.CULLING_REACH, "write_one": _abi.CULLING_WRITE_ONE,
                 "write_nothing": _abi.CULLING_WRITE_NOTHING, "off": _abi.CULLING_OFF}


def stats_dict(raw: _abi.antumbra_stats) -> Stats:
    """antumbra_stats as a plain dict (passes: a list of dicts, at most MAX_PASSES)."""
    passes: List[PassStats] = [{
        "name": p.name.decode("utf-8", "replace"),
        "gpu_ms": float(p.gpu_ms),
        "samples_passed": int(p.samples_passed),
        "draw_calls": int(p.draw_calls),
        "primitives": int(p.primitives),
    } for p in raw.passes[:min(raw.pass_count, _abi.MAX_PASSES)]]
    return {
        "pass_count": int(raw.pass_count),
        "draw_calls": int(raw.draw_calls),
        "samples_passed": int(raw.samples_passed),
        "gpu_memory_bytes": int(raw.gpu_memory_bytes),
        "gpu_ms": float(raw.gpu_ms),
        "cached": bool(raw.cached),
        "skipped": SKIP_REASONS.get(int(raw.skipped), "unknown"),
        "passes": passes,
    }


class LightStats(TypedDict):
    """One light of a batch (antumbra_light_stats): result is "ran" (its shadow map or
    other prepared state was made), "cached" (reused), "skipped" (no shadow pass was
    needed) or "none" (not reached: the call failed before it)."""
    light_id: int
    result: str
    pass_count: int
    draw_calls: int
    evictions: int
    cache_bytes: int
    gpu_ms: float


class CacheInfo(TypedDict):
    """What a technique's per-light cache holds (antumbra_cache_info)."""
    per_light: bool
    entries: int
    bytes: int
    budget_bytes: int
    hits: int
    misses: int
    evictions: int


_LIGHT_RESULTS = {_abi.LIGHT_RESULT_NONE: "none", _abi.LIGHT_RESULT_RAN: "ran",
                  _abi.LIGHT_RESULT_CACHED: "cached", _abi.LIGHT_RESULT_SKIPPED: "skipped"}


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


class StencilBitsWarning(UserWarning):
    """A counting technique was granted fewer stencil bits than the scene's casters may
    need: pixels whose count reaches 2**k read as lit. Grant more bits (0xFF)."""


# The library's warning for too few stencil bits contains this (lib/core/stencil_budget.cpp).
STENCIL_WARNING_MARK = "too few for this scene"

class Technique(OwnedHandle):
    """An instance of a plugin's technique with its own parameter values and GL
    resources. Made by Context.create_technique(plugin or name).

    ``params`` maps parameter names to values (see the ``params`` property); ``render``
    writes a visibility mask into a Frame's output texture."""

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
        self._params = ParameterValues(self)

    _destroy_function = "antumbra_technique_destroy"
    _null_pointer = _abi.TechniquePtr

    def _closed_message(self) -> str:
        return f"the {self.name} technique is closed"

    @property
    def params(self) -> ParameterValues:
        """The parameter values by name, a mutable mapping: ``tech.params["resolution"] =
        2048``. Reads give bool, int (enum: the label's index) or float; writes take the
        same or an enum label, and the library checks type and range (OutOfRangeError,
        InvalidArgumentError) leaving a refused value unchanged. ``plugin.parameters``
        describes each (range, default, labels); ``reset_params()`` restores defaults."""
        return self._params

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

    def set_culling(self, mode: str) -> None:
        """What light culling does in later calls (antumbra_technique_set_culling):
        "reach" (default: a skipped light gets the technique's own reach mask, no shadow
        pass), "write_one" (no pass, red = 1), "write_nothing" (no pass, nothing written),
        "off" (no culling). [no-gl]"""
        self._require_open()
        if mode not in CULLING_MODES:
            raise ValueError(f"culling mode {mode!r} is not one of {', '.join(CULLING_MODES)}")
        self._lib.antumbra_technique_set_culling(self, CULLING_MODES[mode])

    # -- frames ----------------------------------------------------------------------
    @overload
    def prepare(self, scene: "Scene", light: Optional["SceneLight"], frame: Frame, *,
                stats: Literal[True], gpu_time: bool = ..., samples: bool = ...) -> Stats: ...

    @overload
    def prepare(self, scene: "Scene", light: Optional["SceneLight"], frame: Frame, *,
                stats: Literal[False] = ..., gpu_time: Literal[False] = ...,
                samples: Literal[False] = ...) -> None: ...

    @overload
    def prepare(self, scene: "Scene", light: Optional["SceneLight"], frame: Frame, *,
                stats: bool = ..., gpu_time: bool = ..., samples: bool = ...) -> Optional[Stats]: ...

    def prepare(self, scene: "Scene", light: Optional["SceneLight"], frame: Frame, *,
                stats: bool = False, gpu_time: bool = False,
                samples: bool = False) -> Optional[Stats]:
        """Prepares what the technique needs for `light` (e.g. renders the shadow map). [gl]
        Returns the statistics (a Stats dict) when stats, gpu_time or samples is true,
        else None; gpu_time and samples add GL queries, and so cost time."""
        return self._run(self._lib.antumbra_technique_prepare, scene, light, frame,
                         stats, gpu_time, samples)

    @overload
    def render(self, scene: "Scene", light: Optional["SceneLight"], frame: Frame, *,
               stats: Literal[True], gpu_time: bool = ..., samples: bool = ...) -> Stats: ...

    @overload
    def render(self, scene: "Scene", light: Optional["SceneLight"], frame: Frame, *,
               stats: Literal[False] = ..., gpu_time: Literal[False] = ...,
               samples: Literal[False] = ...) -> None: ...

    @overload
    def render(self, scene: "Scene", light: Optional["SceneLight"], frame: Frame, *,
               stats: bool = ..., gpu_time: bool = ..., samples: bool = ...) -> Optional[Stats]: ...

    def render(self, scene: "Scene", light: Optional["SceneLight"], frame: Frame, *,
               stats: bool = False, gpu_time: bool = False,
               samples: bool = False) -> Optional[Stats]:
        """Writes the visibility mask of `light` (None for ambient-occlusion techniques)
        into frame.output_texture, preparing first when needed; leaves the GL state as it
        was. [gl] Returns a Stats dict when stats, gpu_time or samples is true, else None.
        Warns with StencilBitsWarning when a counting technique's stencil bits are too
        few for the scene."""
        return self._run(self._lib.antumbra_technique_render, scene, light, frame,
                         stats, gpu_time, samples)

    def render_lights(self, scene: "Scene", lights: Sequence["SceneLight"], frame: Frame, *,
                      outputs: Optional[Sequence[GLName]] = None,
                      array_texture: Optional[GLName] = None, first_layer: int = 0,
                      gpu_time: bool = False) -> List[LightStats]:
        """Writes the mask of every light in `lights` in one call: into ``outputs[i]`` (one
        2D texture per light) or into layer ``first_layer + i`` of ``array_texture`` (an
        immutable GL_TEXTURE_2D_ARRAY). frame.output_texture is not used. The masks equal
        one render() per light; plugins that batch render all maps and resolve every light
        in fewer passes. [gl] Returns one LightStats per light."""
        self._require_open()
        scene._require_open()
        if scene.context is not self._context:
            raise ValueError("the scene belongs to another antumbra context")
        if not isinstance(frame, Frame):
            raise TypeError(f"frame must be an antumbra.Frame, not {type(frame).__name__}")
        if (outputs is None) == (array_texture is None):
            raise ValueError("give either outputs (one 2D texture per light) or array_texture")
        handles = (_abi.antumbra_light * max(len(lights), 1))()
        for i, light in enumerate(lights):
            handles[i] = self._light_handle(scene, light, f"lights[{i}]")
            self._check_light(light)
        desc = frame.to_abi(with_output=False)
        self._check_stencil(frame, desc)
        out = _abi.new(_abi.antumbra_light_outputs)
        if outputs is not None:
            if len(outputs) != len(lights):
                raise ValueError(f"{len(outputs)} outputs for {len(lights)} lights: give one per light")
            names = (ctypes.c_uint32 * max(len(outputs), 1))(
                *[gl_name(o, f"outputs[{i}]") for i, o in enumerate(outputs)])
            out.kind = _abi.LIGHT_OUTPUTS_TEXTURES
            out.textures = ctypes.cast(names, ctypes.POINTER(ctypes.c_uint32))
        else:
            out.kind = _abi.LIGHT_OUTPUTS_TEXTURE_ARRAY
            out.array_texture = gl_name(array_texture, "array_texture")
            out.first_layer = int(first_layer)
        raw_stats = _abi.new(_abi.antumbra_stats)
        raw_stats.flags = _abi.STATS_GPU_TIME if gpu_time else 0
        per_light = (_abi.antumbra_light_stats * max(len(lights), 1))()
        for entry in per_light:
            entry.struct_size = ctypes.sizeof(_abi.antumbra_light_stats)
        self._context._flush_deferred()
        self._context._take_stencil_warnings()
        self._lib.antumbra_technique_render_lights(self, scene, handles, len(lights), ctypes.byref(desc),
                                                   ctypes.byref(out), ctypes.byref(raw_stats), per_light)
        for text in self._context._take_stencil_warnings():
            warnings.warn(text, StencilBitsWarning, stacklevel=2)
        return [{"light_id": int(e.light_id), "result": _LIGHT_RESULTS.get(e.result, "none"),
                 "pass_count": int(e.pass_count), "draw_calls": int(e.draw_calls),
                 "evictions": int(e.evictions), "cache_bytes": int(e.cache_bytes),
                 "gpu_ms": float(e.gpu_ms)} for e in per_light[:len(lights)]]

    # -- the per-light cache -----------------------------------------------------------
    def set_cache_budget(self, budget_bytes: int) -> None:
        """GPU memory the per-light cache may hold (0 = unlimited); least recently used
        entries beyond it are evicted at once. [gl]"""
        self._require_open()
        if budget_bytes < 0:
            raise ValueError("budget_bytes must be >= 0 (0 = unlimited)")
        self._lib.antumbra_technique_set_cache_budget(self, int(budget_bytes))

    def invalidate(self, scene: "Scene", light: Optional["SceneLight"] = None) -> None:
        """Marks the cached result of `light` (None: every light) stale."""
        self._require_open()
        scene._require_open()
        self._lib.antumbra_technique_invalidate(self, scene, self._light_handle(scene, light))

    def cache_info(self) -> CacheInfo:
        """What the per-light cache holds now."""
        self._require_open()
        raw = _abi.new(_abi.antumbra_cache_info)
        self._lib.antumbra_technique_get_cache_info(self, ctypes.byref(raw))
        return {"per_light": bool(raw.per_light), "entries": int(raw.entries), "bytes": int(raw.bytes),
                "budget_bytes": int(raw.budget_bytes), "hits": int(raw.hits), "misses": int(raw.misses),
                "evictions": int(raw.evictions)}

    @staticmethod
    def _light_handle(scene: "Scene", light: Optional["SceneLight"], what: str = "the light") -> Any:
        """The C handle of a live light of `scene` ({0} for None)."""
        if light is None:
            return _abi.antumbra_light()
        light._require_live()
        if light.scene is not scene:
            raise ValueError(f"{what} belongs to another scene")
        return light._handle

    def _check_light(self, light: Optional["SceneLight"]) -> None:
        info = self._plugin.info
        light_type = LightType.NONE if light is None else light.light.type
        if light_type in info.light_types:
            return
        if light is None:
            handled = ", ".join(t.label for t in sorted(info.light_types))
            raise UnsupportedError(f"technique '{self.name}' needs a light ({handled}); "
                                   f"render(scene, None, ...) is for ambient-occlusion "
                                   f"techniques")
        others = [p.name for p in self._context.plugins if light_type in p.info.light_types]
        by = ", ".join(others) if others else "no loaded technique"
        raise UnsupportedError(f"technique '{self.name}' does not handle {light_type.label} "
                               f"lights; {light_type.label} lights are handled by: {by}")

    def _check_stencil(self, frame: Frame, desc: Any) -> None:
        if not self._plugin.info.needs_stencil:
            return
        if desc.depth_stencil.name == 0 or not desc.stencil_mask & 1:
            raise MissingTargetError(
                f"technique '{self.name}' counts in the stencil: the Frame needs "
                f"depth_stencil (the framebuffer's depth-stencil attachment) and a "
                f"stencil_mask that grants bit 0 (0xFF grants all 8); "
                f"antumbra.Targets(ctx, w, h).frame(view, projection) does both")

    def _run(self, function: Any, scene: "Scene", light: Optional["SceneLight"], frame: Frame,
             stats: bool, gpu_time: bool, samples: bool) -> Optional[Stats]:
        self._require_open()
        scene._require_open()
        if scene.context is not self._context:
            raise ValueError("the scene belongs to another antumbra context")
        handle = self._light_handle(scene, light)
        if not isinstance(frame, Frame):
            raise TypeError(f"frame must be an antumbra.Frame, not {type(frame).__name__}")
        self._check_light(light)
        desc = frame.to_abi()
        self._check_stencil(frame, desc)
        raw_stats = None
        if stats or gpu_time or samples:
            raw_stats = _abi.new(_abi.antumbra_stats)
            raw_stats.flags = ((_abi.STATS_GPU_TIME if gpu_time else 0)
                               | (_abi.STATS_SAMPLES if samples else 0))
        self._context._flush_deferred()
        self._context._take_stencil_warnings()
        function(self, scene, handle, ctypes.byref(desc),
                 ctypes.byref(raw_stats) if raw_stats is not None else None)
        for text in self._context._take_stencil_warnings():
            warnings.warn(text, StencilBitsWarning, stacklevel=3)
        return stats_dict(raw_stats) if raw_stats is not None else None

    def __repr__(self) -> str:
        return f"<antumbra.Technique {self.name}{' (closed)' if self.closed else ''}>"
