"""Light descriptions from plain numbers (antumbra_light_desc). Angles in radians."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence, Tuple, Union

import numpy.typing as npt

from . import _abi
from .enums import LightType

Vec3 = Tuple[float, float, float]
Vec3Like = Union[Sequence[float], npt.NDArray[Any]]  # three numbers


def _vec3(v: Vec3Like, what: str = "vector") -> Vec3:
    try:
        values = [float(c) for c in v]
    except (TypeError, ValueError):
        raise TypeError(f"{what} must be 3 numbers (x, y, z), not {v!r}") from None
    if len(values) != 3:
        raise ValueError(f"{what} must be 3 numbers (x, y, z), not {len(values)}: "
                         f"{tuple(values)!r}")
    return (values[0], values[1], values[2])


@dataclass(frozen=True)
class Light:
    """A light as the ABI describes it; build one with the classmethods. The library
    normalizes directions and validates everything when the light is added to a scene."""
    type: LightType
    position: Vec3 = (0.0, 0.0, 0.0)
    direction: Vec3 = (0.0, 0.0, 0.0)
    up: Vec3 = (0.0, 0.0, 0.0)
    range: float = 0.0          # 0 = unlimited
    spot_angle: float = 0.0     # spot: half-angle of the cone
    size: Tuple[float, float] = (0.0, 0.0)
    cast_shadows: bool = True

    @classmethod
    def directional(cls, direction: Vec3Like, *, cast_shadows: bool = True) -> "Light":
        """Parallel light travelling along `direction` (e.g. (0, -1, 0) shines down)."""
        return cls(LightType.DIRECTIONAL, direction=_vec3(direction, "Light.directional: direction"),
                   cast_shadows=cast_shadows)

    @classmethod
    def spot(cls, position: Vec3Like, direction: Vec3Like, angle: float,
             *, range: float = 0.0, cast_shadows: bool = True) -> "Light":
        """A point at `position` lighting a cone of half-angle `angle` around `direction`."""
        return cls(LightType.SPOT, position=_vec3(position, "Light.spot: position"),
                   direction=_vec3(direction, "Light.spot: direction"),
                   spot_angle=float(angle), range=float(range), cast_shadows=cast_shadows)

    @classmethod
    def point(cls, position: Vec3Like, *, range: float = 0.0,
              cast_shadows: bool = True) -> "Light":
        return cls(LightType.POINT, position=_vec3(position, "Light.point: position"),
                   range=float(range),
                   cast_shadows=cast_shadows)

    @classmethod
    def rect(cls, position: Vec3Like, direction: Vec3Like, width: float,
             height: float, *, up: Vec3Like = (0.0, 0.0, 0.0), range: float = 0.0,
             cast_shadows: bool = True) -> "Light":
        """A one-sided rectangle centred at `position` emitting towards `direction`."""
        return cls(LightType.AREA_RECT, position=_vec3(position, "Light.rect: position"),
                   direction=_vec3(direction, "Light.rect: direction"),
                   up=_vec3(up, "Light.rect: up"), size=(float(width), float(height)), range=float(range),
                   cast_shadows=cast_shadows)

    @classmethod
    def disc(cls, position: Vec3Like, direction: Vec3Like, radius: float, *,
             range: float = 0.0, cast_shadows: bool = True) -> "Light":
        return cls(LightType.AREA_DISC, position=_vec3(position, "Light.disc: position"),
                   direction=_vec3(direction, "Light.disc: direction"),
                   size=(float(radius), 0.0), range=float(range), cast_shadows=cast_shadows)

    @classmethod
    def sphere(cls, position: Vec3Like, radius: float, *, range: float = 0.0,
               cast_shadows: bool = True) -> "Light":
        return cls(LightType.AREA_SPHERE, position=_vec3(position, "Light.sphere: position"),
                   size=(float(radius), 0.0),
                   range=float(range), cast_shadows=cast_shadows)

    def to_abi(self) -> _abi.antumbra_light_desc:
        desc: _abi.antumbra_light_desc = _abi.new(_abi.antumbra_light_desc)
        desc.type = int(self.type)
        desc.flags = 0 if self.cast_shadows else _abi.LIGHT_NO_SHADOWS
        desc.position[:] = self.position
        desc.direction[:] = self.direction
        desc.up[:] = self.up
        desc.range = self.range
        desc.spot_angle = self.spot_angle
        desc.size[:] = self.size
        return desc

    @classmethod
    def from_abi(cls, desc: _abi.antumbra_light_desc) -> "Light":
        return cls(LightType(desc.type), position=_vec3(desc.position),
                   direction=_vec3(desc.direction), up=_vec3(desc.up), range=desc.range,
                   spot_angle=desc.spot_angle, size=(desc.size[0], desc.size[1]),
                   cast_shadows=not desc.flags & _abi.LIGHT_NO_SHADOWS)

