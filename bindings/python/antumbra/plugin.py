"""A loaded plugin: what its technique declares and its parameters, as plain objects."""
from __future__ import annotations

import ctypes
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, FrozenSet, Optional, Tuple, Union

from . import _abi
from ._owned import ContextChild
from .enums import LightType, OutputKind, ParamFlags, ParamType, TechniqueFlags

if TYPE_CHECKING:
    from .context import Context
    from .technique import Technique

ParamValue = Union[bool, int, float, str]


def _text(raw: Optional[bytes]) -> str:
    return raw.decode("utf-8", "replace") if raw else ""


@dataclass(frozen=True)
class TechniqueInfo:
    """What a plugin's technique declares (antumbra_technique_info)."""
    name: str
    description: str
    version: str
    path: str
    interface_version: int
    light_types: FrozenSet[LightType]
    output: OutputKind
    flags: TechniqueFlags
    param_count: int

    @property
    def exact(self) -> bool:
        return bool(self.flags & TechniqueFlags.EXACT)

    @property
    def needs_stencil(self) -> bool:
        return bool(self.flags & TechniqueFlags.NEEDS_STENCIL)

    @property
    def needs_normals(self) -> bool:
        return bool(self.flags & TechniqueFlags.NEEDS_NORMALS)

    @property
    def uses_normals(self) -> bool:
        return bool(self.flags & (TechniqueFlags.USES_NORMALS | TechniqueFlags.NEEDS_NORMALS))

    @property
    def fractional(self) -> bool:
        return bool(self.flags & TechniqueFlags.FRACTIONAL)


@dataclass(frozen=True)
class Parameter:
    """One declared parameter (antumbra_param_info). Values cross the ABI as doubles; the
    binding shows bool parameters as bool, int and enum ones as int."""
    index: int
    id: int
    name: str
    description: str
    type: ParamType
    flags: ParamFlags
    min: float
    max: float
    default: float
    enum_labels: Tuple[str, ...]
    sweep_values: Tuple[float, ...]

    @property
    def needs_recreate(self) -> bool:
        return bool(self.flags & ParamFlags.NEEDS_RECREATE)

    @property
    def sweep(self) -> bool:
        return bool(self.flags & ParamFlags.SWEEP)

    @property
    def log_scale(self) -> bool:
        return bool(self.flags & ParamFlags.LOG_SCALE)

    @property
    def sample_count(self) -> bool:
        """A count of samples the planner's default model may raise (antumbra.h)."""
        return bool(self.flags & ParamFlags.SAMPLE_COUNT)

    @property
    def default_value(self) -> Union[bool, int, float]:
        return self.from_abi(self.default)

    def from_abi(self, value: float) -> Union[bool, int, float]:
        """The Python value of a double the library holds for this parameter."""
        if self.type == ParamType.BOOL:
            return value != 0.0
        if self.type in (ParamType.INT, ParamType.ENUM) and float(value).is_integer():
            return int(value)
        return float(value)

    def to_abi(self, value: ParamValue) -> float:
        """The double to send for `value`: an enum label becomes its index; every number
        goes as it is, so the library, not the binding, judges type and range."""
        if isinstance(value, str):
            if self.type != ParamType.ENUM:
                raise TypeError(f"parameter {self.name!r} is {self.type.name.lower()}, "
                                f"not an enum: got the string {value!r}")
            try:
                return float(self.enum_labels.index(value))
            except ValueError:
                raise ValueError(f"{value!r} is not a label of {self.name!r}; "
                                 f"labels: {', '.join(self.enum_labels)}") from None
        if isinstance(value, bool):
            return 1.0 if value else 0.0
        if isinstance(value, (int, float)):
            return float(value)
        try:  # numpy scalars and the like
            return float(value)
        except (TypeError, ValueError):
            raise TypeError(f"parameter {self.name!r} takes a number"
                            f"{' or a label' if self.type == ParamType.ENUM else ''}, "
                            f"not {type(value).__name__}") from None

    def describe(self) -> str:
        """One line: name, type, range or labels, default, flags."""
        kind = self.type.name.lower()
        if self.type == ParamType.ENUM:
            shape = "{" + ", ".join(self.enum_labels) + "}"
            default: Any = self.enum_labels[int(self.default)] if self.enum_labels else self.default
        elif self.type == ParamType.BOOL:
            shape, default = "", self.default_value
        else:
            shape, default = f"[{self.from_abi(self.min)}, {self.from_abi(self.max)}]", self.default_value
        extras = [str(flag.name).lower() for flag in ParamFlags if flag & self.flags]
        text = f"{self.name} (id {self.id}): {kind}{' ' + shape if shape else ''}, default {default}"
        if self.sweep_values:
            text += f", sweep {[self.from_abi(v) for v in self.sweep_values]}"
        if extras:
            text += f" [{', '.join(extras)}]"
        return text


def _read_info(plugin: "Plugin") -> TechniqueInfo:
    raw = _abi.new(_abi.antumbra_technique_info)
    plugin._lib.antumbra_plugin_get_info(plugin, ctypes.byref(raw))
    return TechniqueInfo(
        name=_text(raw.name), description=_text(raw.description), version=_text(raw.version),
        path=_text(raw.path), interface_version=raw.interface_version,
        light_types=frozenset(t for t in LightType if raw.light_types & (1 << int(t))),
        output=OutputKind(raw.output), flags=TechniqueFlags(raw.flags),
        param_count=raw.param_count)


def _read_parameter(plugin: "Plugin", index: int) -> Parameter:
    raw = _abi.new(_abi.antumbra_param_info)
    plugin._lib.antumbra_plugin_get_param_info(plugin, index, ctypes.byref(raw))
    labels = tuple(_text(raw.enum_labels[i]) for i in range(raw.enum_count)) \
        if raw.enum_labels else ()
    sweep = tuple(float(raw.sweep_values[i]) for i in range(raw.sweep_count)) \
        if raw.sweep_values else ()
    return Parameter(index=index, id=raw.id, name=_text(raw.name),
                     description=_text(raw.description), type=ParamType(raw.type),
                     flags=ParamFlags(raw.flags), min=raw.min_value, max=raw.max_value,
                     default=raw.default_value, enum_labels=labels, sweep_values=sweep)


class Plugin(ContextChild):
    """A plugin loaded into a Context. Made by Context.load_plugin / scan_plugins /
    plugin(name); valid until its context is closed."""

    _lib: Any

    def __init__(self, context: "Context", pointer: Any):
        self._context = context
        self._lib = context._lib
        self._as_parameter_ = pointer
        self.info = _read_info(self)
        self.parameters: Tuple[Parameter, ...] = tuple(
            _read_parameter(self, i) for i in range(self.info.param_count))

    @property
    def name(self) -> str:
        return self.info.name

    def supports(self, light_type: LightType) -> bool:
        return LightType(light_type) in self.info.light_types

    def parameter(self, name: str) -> Parameter:
        """The parameter called `name` (NotFoundError with the library's message if none)."""
        self._context._require_open()
        found = ctypes.c_uint32()
        self._lib.antumbra_plugin_find_param(self, name.encode("utf-8"), ctypes.byref(found))
        return next(p for p in self.parameters if p.id == found.value)

    def create_technique(self) -> "Technique":
        return self._context.create_technique(self)

    def __repr__(self) -> str:
        return f"<antumbra.Plugin {self.info.name} {self.info.version} from {self.info.path}>"
