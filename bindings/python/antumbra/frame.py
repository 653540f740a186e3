"""The frame a host hands a technique (antumbra_frame_desc), checked in Python's names.

Frame checks what Python can see without GL when it is made and again when it is sent
(its fields may be changed in between): matrix shapes, finite and invertible matrices,
the viewport, the stencil grant, GL names. Each failure is a ValueError or TypeError whose
message names the Frame field (``Frame.viewport ...``), not the C struct: the classes
are the library's (InvalidArgumentError and OutOfRangeError are ValueErrors,
MissingTargetError), with no status code since no library call was made. What needs GL
(formats, sizes, the technique's needs) the library checks, with its own messages.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import _abi
from .enums import DepthRange, NormalEncoding
from .errors import InvalidArgumentError, MissingTargetError, OutOfRangeError
from .gl_names import GLImage, GLName, gl_image, gl_name
from .matrices import MatrixLike, to_column_major

# Every depth-stencil format GL has carries 8 stencil bits.
MAX_STENCIL_MASK = 0xFF


def is_invertible(matrix: "npt.NDArray[Any]") -> bool:
    """Numerically invertible, whatever the scale: each row is divided by its largest
    entry (a camera 1e5 from the origin or scaled by 1e-110 stays invertible), then the
    rank is read from the singular values."""
    rows = np.max(np.abs(matrix), axis=1, keepdims=True)
    if np.any(rows == 0.0):
        return False
    return int(np.linalg.matrix_rank(matrix / rows)) == matrix.shape[0]


def _checked_matrix(value: MatrixLike, field: str) -> "npt.NDArray[Any]":
    column_major = to_column_major(value, f"Frame.{field}")
    if not np.all(np.isfinite(column_major)):
        raise InvalidArgumentError(f"Frame.{field} has NaN or Inf")
    if not is_invertible(column_major.reshape(4, 4)):
        raise InvalidArgumentError(f"Frame.{field} is singular (not invertible)")
    return column_major


def _checked_viewport(value: Sequence[int]) -> Tuple[int, int, int, int]:
    try:
        items = list(value)
    except TypeError:
        raise TypeError(f"Frame.viewport must be (x, y, width, height), not {value!r}") from None
    if len(items) != 4:
        raise InvalidArgumentError(f"Frame.viewport must be 4 integers (x, y, width, height), "
                         f"not {len(items)} values: {tuple(items)!r}")
    numbers = []
    for item in items:
        if isinstance(item, bool) or not float(item).is_integer():
            raise InvalidArgumentError(f"Frame.viewport must hold whole numbers, not {tuple(items)!r}")
        numbers.append(int(item))
    x, y, width, height = numbers
    if width <= 0 or height <= 0:
        raise OutOfRangeError(f"Frame.viewport is empty ({width}x{height}): width and height "
                         f"must be > 0")
    if x < 0 or y < 0:
        raise OutOfRangeError(f"Frame.viewport starts at ({x}, {y}): x and y must be >= 0")
    if x + width > 0x7FFFFFFF or y + height > 0x7FFFFFFF:
        raise OutOfRangeError("Frame.viewport reaches beyond 2**31 - 1 pixels")
    return (x, y, width, height)


def _checked_stencil(mask: int, depth_stencil: GLImage) -> int:
    if isinstance(mask, bool) or not isinstance(mask, (int, np.integer)):
        raise TypeError(f"Frame.stencil_mask must be an int (the stencil bits granted, "
                        f"e.g. 0xFF), not {type(mask).__name__}")
    mask = int(mask)
    if mask < 0 or mask > MAX_STENCIL_MASK:
        raise OutOfRangeError(f"Frame.stencil_mask must lie in 0 .. 0xFF (depth-stencil formats "
                         f"have 8 stencil bits), not {mask:#x}")
    if mask and not depth_stencil.name:
        raise MissingTargetError(f"Frame.stencil_mask grants {mask:#x} but Frame.depth_stencil is "
                         f"not given: pass the framebuffer's depth-stencil attachment")
    return mask


@dataclass
class Frame:
    """What the host hands a technique per frame (antumbra_frame_desc).

    view, projection: the camera that produced depth_texture, 4x4 ``m[row, col]``
        matrices (or 16 column-major numbers; see antumbra.matrices); finite, invertible.
    viewport: (x, y, width, height) in target pixels, width and height > 0; every
        target's pixel (x, y) corresponds, so the viewport may sit inside larger targets.
    depth_texture: the camera's depth (or depth-stencil) 2D texture. Required.
    output_texture: the colour-renderable 2D texture the technique writes visibility to,
        red channel, inside the viewport only. Required.
    normal_texture: optional world-space normals (normal_encoding says how they are stored).
    depth_stencil: the host framebuffer's depth-stencil attachment holding the same depth
        (may be the same texture as depth_texture; a GLImage for a renderbuffer).
        Techniques that count in the stencil (``Plugin.info.needs_stencil``: volumes)
        require it.
    stencil_mask: the stencil bits of depth_stencil a technique may use (0 .. 0xFF). A
        counting technique counts in the run of granted bits from bit 0 and counts modulo
        2**k with k bits: a pixel crossed by 2**k casters reads as lit. Grant 0xFF. The
        library estimates how deep the scene's casters stack and, when k bits are too
        few, warns (antumbra.StencilBitsWarning and the log) but renders.
    depth_range: the clip convention of projection and depth_texture.

    Every GL object is a name or an object with .glo (moderngl objects, antumbra.Targets
    members). antumbra.Targets.frame(view, projection) fills every field for you.
    """
    view: MatrixLike
    projection: MatrixLike
    viewport: Sequence[int]
    depth_texture: GLName
    output_texture: GLName
    normal_texture: Union[GLName, None] = 0
    normal_encoding: NormalEncoding = NormalEncoding.SIGNED
    depth_stencil: Union[GLName, GLImage, None] = 0
    stencil_mask: int = 0
    depth_range: DepthRange = DepthRange.NEGATIVE_ONE_TO_ONE

    def __post_init__(self) -> None:
        self.to_abi()  # refuse a bad frame where it is made, not only where it is used

    def to_abi(self, *, with_output: bool = True) -> _abi.antumbra_frame_desc:
        """The C struct, after checking every field (ValueError/TypeError naming it).
        with_output=False leaves output_texture 0, as Technique.render_lights needs (its
        outputs are per light)."""
        desc: _abi.antumbra_frame_desc = _abi.new(_abi.antumbra_frame_desc)
        try:
            depth_range = DepthRange(self.depth_range)
        except ValueError:
            raise InvalidArgumentError(f"Frame.depth_range must be a DepthRange, not {self.depth_range!r}") from None
        try:
            encoding = NormalEncoding(self.normal_encoding)
        except ValueError:
            raise InvalidArgumentError(f"Frame.normal_encoding must be a NormalEncoding, "
                             f"not {self.normal_encoding!r}") from None
        desc.depth_range = int(depth_range)
        desc.view[:] = _checked_matrix(self.view, "view").tolist()
        desc.projection[:] = _checked_matrix(self.projection, "projection").tolist()
        desc.viewport[:] = _checked_viewport(self.viewport)
        desc.depth_texture = gl_name(self.depth_texture, "Frame.depth_texture")
        if desc.depth_texture == 0:
            raise MissingTargetError("Frame.depth_texture is 0: the camera's depth texture is required")
        desc.output_texture = gl_name(self.output_texture, "Frame.output_texture") if with_output else 0
        if with_output and desc.output_texture == 0:
            raise MissingTargetError("Frame.output_texture is 0: a texture to write visibility to "
                             "is required")
        desc.normal_texture = gl_name(self.normal_texture, "Frame.normal_texture")
        desc.normal_encoding = int(encoding)
        image = gl_image(self.depth_stencil, "Frame.depth_stencil")
        desc.stencil_mask = _checked_stencil(self.stencil_mask, image)
        desc.depth_stencil.name = image.name
        desc.depth_stencil.target = image.target
        return desc
