"""The ABI's enumerations and flag sets as Python enums (values equal the C constants)."""
from __future__ import annotations

import enum

from . import _abi


class LightType(enum.IntEnum):
    NONE = _abi.LIGHT_NONE              # "no light": ambient-occlusion techniques
    DIRECTIONAL = _abi.LIGHT_DIRECTIONAL
    SPOT = _abi.LIGHT_SPOT
    POINT = _abi.LIGHT_POINT
    AREA_RECT = _abi.LIGHT_AREA_RECT
    AREA_DISC = _abi.LIGHT_AREA_DISC
    AREA_SPHERE = _abi.LIGHT_AREA_SPHERE

    @property
    def label(self) -> str:
        """The short name the samples use: directional, spot, point, rect, disc, sphere."""
        return {"AREA_RECT": "rect", "AREA_DISC": "disc", "AREA_SPHERE": "sphere"}.get(
            self.name, self.name.lower())


class OutputKind(enum.IntEnum):
    VISIBILITY = _abi.OUTPUT_VISIBILITY
    AMBIENT_OCCLUSION = _abi.OUTPUT_AMBIENT_OCCLUSION


class TechniqueFlags(enum.IntFlag):
    EXACT = _abi.TECHNIQUE_EXACT
    NEEDS_STENCIL = _abi.TECHNIQUE_NEEDS_STENCIL
    NEEDS_NORMALS = _abi.TECHNIQUE_NEEDS_NORMALS
    USES_NORMALS = _abi.TECHNIQUE_USES_NORMALS
    FRACTIONAL = _abi.TECHNIQUE_FRACTIONAL


class ParamType(enum.IntEnum):
    BOOL = _abi.PARAM_BOOL
    INT = _abi.PARAM_INT
    FLOAT = _abi.PARAM_FLOAT
    ENUM = _abi.PARAM_ENUM


class ParamFlags(enum.IntFlag):
    NEEDS_RECREATE = _abi.PARAM_NEEDS_RECREATE
    SWEEP = _abi.PARAM_SWEEP
    LOG_SCALE = _abi.PARAM_LOG_SCALE
    SAMPLE_COUNT = _abi.PARAM_SAMPLE_COUNT
    DEBUG_VIEW = _abi.PARAM_DEBUG_VIEW


class LogLevel(enum.IntEnum):
    DEBUG = _abi.LOG_DEBUG
    INFO = _abi.LOG_INFO
    WARNING = _abi.LOG_WARNING
    ERROR = _abi.LOG_ERROR


class MeshFlags(enum.IntFlag):
    CLOSED = _abi.MESH_CLOSED
    HAS_BOUNDARY = _abi.MESH_HAS_BOUNDARY
    NON_MANIFOLD = _abi.MESH_NON_MANIFOLD
    INCONSISTENT_WINDING = _abi.MESH_INCONSISTENT_WINDING
    HAS_DEGENERATE = _abi.MESH_HAS_DEGENERATE


class DepthRange(enum.IntEnum):
    NEGATIVE_ONE_TO_ONE = _abi.DEPTH_NEGATIVE_ONE_TO_ONE  # GL default
    ZERO_TO_ONE = _abi.DEPTH_ZERO_TO_ONE                  # glClipControl, reversed-Z


class NormalEncoding(enum.IntEnum):
    SIGNED = _abi.NORMALS_SIGNED      # rgb = unit normal (float/snorm textures)
    UNSIGNED = _abi.NORMALS_UNSIGNED  # rgb = normal * 0.5 + 0.5 (unorm textures)
