"""4x4 matrices between numpy and the ABI.

Convention of this binding: a matrix is a 4x4 array written the way it is printed in a
book, ``m[row, column]``, acting on column vectors: ``p_world = model @ p_object``. The
ABI stores matrices column-major (OpenGL/GLM order), so the binding sends ``m.T.ravel()``;
you never transpose by hand. A flat sequence of 16 numbers is taken as already
column-major, the order ``glUniformMatrix4fv(..., GL_FALSE, ...)`` expects (moderngl's
``uniform.write(m.T.astype('f4'))``, GLM's value_ptr). Libraries with row-vector
conventions (pyrr's Matrix44) hold the transpose of this one: pass ``m.T``.

The helpers build cameras in GL conventions from plain numbers (angles in radians).
"""
from __future__ import annotations

import math
from typing import Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

from .enums import DepthRange

MatrixLike = Union[npt.ArrayLike, Sequence[float]]
Matrix = npt.NDArray[np.float64]


def to_column_major(matrix: MatrixLike, what: str = "matrix") -> Matrix:
    """16 doubles in the ABI's column-major order (see the module's convention)."""
    try:
        array = np.asarray(matrix, dtype=np.float64)
    except (TypeError, ValueError):
        raise TypeError(f"{what} must be a 4x4 matrix or 16 column-major numbers, "
                        f"not {type(matrix).__name__}") from None
    if array.shape == (4, 4):
        flat = np.ascontiguousarray(array.T).reshape(16)
    elif array.shape == (16,):
        flat = np.ascontiguousarray(array)
    else:
        raise ValueError(f"{what} must be a 4x4 matrix or 16 column-major numbers, "
                         f"not an array of shape {array.shape}")
    # The C ABI reads an all-zero model matrix as the identity (its zero-is-default rule);
    # in Python a matrix is what it says: None is the way to ask for the identity.
    if not np.any(flat):
        hint = "; pass None (or np.identity(4)) for the identity" if "model" in what else ""
        raise ValueError(f"{what} is all zeros, which is not a transform{hint}")
    return flat


def from_column_major(values: Sequence[float]) -> Matrix:
    """The 4x4 ``m[row, column]`` matrix of 16 column-major numbers."""
    matrix: Matrix = np.asarray(values, dtype=np.float64).reshape(4, 4).T.copy()
    return matrix


def _unit(v: Matrix) -> Matrix:
    return v / np.linalg.norm(v)


def look_at(eye: Sequence[float], target: Sequence[float],
            up: Sequence[float] = (0.0, 1.0, 0.0)) -> Matrix:
    """World-to-camera matrix of a camera at `eye` looking at `target` (GL: looking down -z)."""
    e, t, u = (np.asarray(v, dtype=np.float64) for v in (eye, target, up))
    forward = _unit(t - e)
    side = np.cross(forward, u)
    if np.linalg.norm(side) < 1e-9:  # looking along `up`: any perpendicular will do
        side = np.cross(forward, (0.0, 0.0, 1.0))
    side = _unit(side)
    true_up = np.cross(side, forward)
    view = np.identity(4)
    view[0, :3], view[1, :3], view[2, :3] = side, true_up, -forward
    view[:3, 3] = (-side @ e, -true_up @ e, forward @ e)
    return view


def perspective(fovy: float, aspect: float, near: float, far: Optional[float] = None,
                depth_range: DepthRange = DepthRange.NEGATIVE_ONE_TO_ONE) -> Matrix:
    """GL perspective projection; `fovy` in radians, far None (or <= near) = infinite.
    With DepthRange.ZERO_TO_ONE it is reversed-Z (near -> 1, far -> 0), for use with
    glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE)."""
    f = 1.0 / math.tan(fovy * 0.5)
    infinite = far is None or not far > near
    p = np.zeros((4, 4))
    p[0, 0] = f / aspect
    p[1, 1] = f
    p[3, 2] = -1.0
    if depth_range == DepthRange.ZERO_TO_ONE:
        p[2, 2] = 0.0 if infinite else near / (far - near)  # type: ignore[operator]
        p[2, 3] = near if infinite else far * near / (far - near)  # type: ignore[operator]
    else:
        p[2, 2] = -1.0 if infinite else -(far + near) / (far - near)  # type: ignore[operator]
        p[2, 3] = -2.0 * near if infinite else -2.0 * far * near / (far - near)  # type: ignore[operator]
    return p


def orthographic(left: float, right: float, bottom: float, top: float, near: float,
                 far: float) -> Matrix:
    """GL orthographic projection (depth range -1..1)."""
    p = np.identity(4)
    p[0, 0] = 2.0 / (right - left)
    p[1, 1] = 2.0 / (top - bottom)
    p[2, 2] = -2.0 / (far - near)
    p[:3, 3] = (-(right + left) / (right - left), -(top + bottom) / (top - bottom),
                -(far + near) / (far - near))
    return p


def translation(x: float, y: float, z: float) -> Matrix:
    m = np.identity(4)
    m[:3, 3] = (x, y, z)
    return m


def scaling(x: float, y: Optional[float] = None, z: Optional[float] = None) -> Matrix:
    return np.diag([x, x if y is None else y, x if z is None else z, 1.0])


def rotation(axis: Sequence[float], angle: float) -> Matrix:
    """Rotation by `angle` radians about `axis` (right-handed)."""
    x, y, z = _unit(np.asarray(axis, dtype=np.float64))
    c, s = math.cos(angle), math.sin(angle)
    m = np.identity(4)
    m[:3, :3] = [[c + x * x * (1 - c), x * y * (1 - c) - z * s, x * z * (1 - c) + y * s],
                 [y * x * (1 - c) + z * s, c + y * y * (1 - c), y * z * (1 - c) - x * s],
                 [z * x * (1 - c) - y * s, z * y * (1 - c) + x * s, c + z * z * (1 - c)]]
    return m
