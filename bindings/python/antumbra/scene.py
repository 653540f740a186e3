"""A scene registered with antumbra: meshes from numpy arrays (or GL buffers), instances
with 4x4 model matrices, lights. One scene serves every technique of its context."""
from __future__ import annotations

import ctypes
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Dict, List, Optional, Tuple

import numpy as np
import numpy.typing as npt

from . import _abi
from .enums import MeshFlags
from .errors import ClosedError
from .gl_names import gl_name
from .lights import Light
from ._owned import OwnedHandle
from .matrices import MatrixLike, from_column_major, to_column_major

if TYPE_CHECKING:
    from .context import Context

GL_UNSIGNED_INT = 0x1405


@dataclass(frozen=True)
class MeshSource:
    """Where a mesh's triangles are, for the binding's depth pass: the numpy arrays it was
    made from, or the host's GL buffers and their layout."""
    positions: Optional[npt.NDArray[np.float32]] = None
    indices: Optional[npt.NDArray[np.uint32]] = None
    position_buffer: int = 0
    vertex_count: int = 0
    position_stride: int = 12
    position_offset: int = 0
    index_buffer: int = 0
    index_count: int = 0
    index_type: int = GL_UNSIGNED_INT
    index_offset: int = 0


@dataclass(frozen=True)
class MeshInfo:
    """What the library derived from a mesh when it was registered (antumbra_mesh_info)."""
    flags: MeshFlags
    vertex_count: int
    triangle_count: int
    edge_count: int
    boundary_edge_count: int
    nonmanifold_edge_count: int
    degenerate_triangle_count: int
    bounds_min: Tuple[float, float, float]
    bounds_max: Tuple[float, float, float]
    gpu_memory_bytes: int

    @property
    def closed(self) -> bool:
        return bool(self.flags & MeshFlags.CLOSED)


class Scene(OwnedHandle):
    """Made by Context.create_scene(). close() (or leaving a ``with`` block) destroys it
    and its GL buffers; so does closing its context. [gl] methods need the context's GL
    context current, as every antumbra call that touches GL does."""

    def __init__(self, context: "Context"):
        self._context = context
        self._lib = context._lib
        pointer = _abi.ScenePtr()
        context._flush_deferred()
        self._lib.antumbra_scene_create(context, ctypes.byref(pointer))
        self._pointer = pointer
        self._instances: Dict[int, "Instance"] = {}  # by id, in creation order
        context._adopt(self)

    _destroy_function = "antumbra_scene_destroy"
    _null_pointer = _abi.ScenePtr

    def _closed_message(self) -> str:
        return "the scene is closed"

    # -- content ---------------------------------------------------------------------
    def add_mesh(self, positions: npt.ArrayLike, indices: Optional[npt.ArrayLike] = None,
                 *, label: Optional[str] = None) -> "Mesh":
        """Registers a triangle mesh from xyz positions (N x 3, any float type, converted to
        float32) and optional triangle-list indices (M x 3 or 3M, non-negative integers,
        sent as uint32). The library copies both. [gl]"""
        self._require_open()
        points = np.ascontiguousarray(positions, dtype=np.float32)
        if points.ndim == 1 and points.size % 3 == 0:
            points = points.reshape(-1, 3)
        if points.ndim != 2 or points.shape[1] != 3:
            raise ValueError(f"positions must be N x 3, not an array of shape {points.shape}")
        desc = _abi.new(_abi.antumbra_mesh_desc)
        desc.vertex_count = points.shape[0]
        desc.positions = points.ctypes.data_as(ctypes.POINTER(ctypes.c_float))
        index_array = None
        if indices is not None:
            index_array = _as_indices(indices)
            desc.index_count = index_array.size
            desc.indices = index_array.ctypes.data_as(ctypes.POINTER(ctypes.c_uint32))
        mesh = self._create_mesh(desc, label, keep=(points, index_array))
        # Kept for the binding's own depth pass (Targets.render_depth); the library has
        # its own copy.
        mesh._draw_source = MeshSource(positions=points, indices=index_array)
        return mesh

    def add_mesh_from_buffers(self, position_buffer: Any, vertex_count: int, *,
                              index_buffer: Any = 0, index_count: int = 0,
                              index_type: int = GL_UNSIGNED_INT, position_stride: int = 0,
                              position_offset: int = 0, index_offset: int = 0,
                              label: Optional[str] = None) -> "Mesh":
        """Registers a mesh from the host's GL buffers (names, or objects with .glo such as
        moderngl buffers): float xyz positions, optional indices. Read once. [gl]"""
        self._require_open()
        desc = _abi.new(_abi.antumbra_mesh_desc)
        desc.vertex_count = vertex_count
        desc.index_count = index_count
        desc.gl_position_buffer = gl_name(position_buffer, "position_buffer")
        desc.gl_position_stride = position_stride
        desc.gl_position_offset = position_offset
        desc.gl_index_buffer = gl_name(index_buffer, "index_buffer")
        desc.gl_index_type = index_type
        desc.gl_index_offset = index_offset
        mesh = self._create_mesh(desc, label, keep=())
        mesh._draw_source = MeshSource(
            position_buffer=desc.gl_position_buffer, vertex_count=vertex_count,
            position_stride=position_stride or 12, position_offset=position_offset,
            index_buffer=desc.gl_index_buffer, index_count=index_count, index_type=index_type,
            index_offset=index_offset)
        return mesh

    def _create_mesh(self, desc: Any, label: Optional[str], keep: Tuple[Any, ...]) -> "Mesh":
        encoded = label.encode("utf-8") if label else None
        desc.label = encoded
        handle = _abi.antumbra_mesh()
        self._context._flush_deferred()
        self._lib.antumbra_mesh_create(self, ctypes.byref(desc), ctypes.byref(handle))
        del keep  # the library copied the arrays during the call
        return Mesh(self, handle, label or "")

    def add_instance(self, mesh: "Mesh", model: Optional[MatrixLike] = None, *,
                     casts: bool = True, receives: bool = True,
                     hidden: bool = False) -> "Instance":
        """Places `mesh` in the world with a 4x4 object-to-world matrix (``m[row, col]``,
        column vectors; None = identity). [no-gl]"""
        self._require_open()
        instance = Instance(self, mesh, casts, receives, hidden)
        desc = instance._desc(model)
        handle = _abi.antumbra_instance()
        self._lib.antumbra_instance_create(self, ctypes.byref(desc), ctypes.byref(handle))
        instance._handle = handle
        instance._model = from_column_major(list(desc.model))
        self._instances[int(handle.id)] = instance
        return instance

    def add_light(self, light: Light) -> "SceneLight":
        """Adds a light (see antumbra.Light). [no-gl]"""
        self._require_open()
        desc = light.to_abi()
        handle = _abi.antumbra_light()
        self._lib.antumbra_light_create(self, ctypes.byref(desc), ctypes.byref(handle))
        return SceneLight(self, handle, light)

    @property
    def instances(self) -> List["Instance"]:
        """The scene's instances, in the order they were added."""
        return list(self._instances.values())

    @property
    def gpu_memory(self) -> int:
        """Bytes of GPU memory the scene's buffers hold."""
        self._require_open()
        return int(self._lib.antumbra_scene_gpu_memory(self))

    def __repr__(self) -> str:
        return f"<antumbra.Scene{' (closed)' if self.closed else ''}>"


def _as_indices(indices: npt.ArrayLike) -> npt.NDArray[np.uint32]:
    array = np.asarray(indices)
    if array.size == 0:
        return np.zeros(0, dtype=np.uint32)
    if not np.issubdtype(array.dtype, np.integer):
        raise TypeError(f"indices must be integers, not {array.dtype}")
    if array.min() < 0 or array.max() > 0xFFFFFFFF:
        raise ValueError("indices must lie in 0 .. 2**32 - 1")
    return np.ascontiguousarray(array, dtype=np.uint32).reshape(-1)


def _xyz(values: Any) -> Tuple[float, float, float]:
    return (float(values[0]), float(values[1]), float(values[2]))


class _SceneItem:
    _scene: Scene
    _handle: Any

    @property
    def scene(self) -> Scene:
        return self._scene

    @property
    def id(self) -> int:
        return int(self._handle.id)

    @property
    def removed(self) -> bool:
        return self._handle is None

    def _require_live(self) -> None:
        if self._handle is None:
            raise ClosedError(f"this {type(self).__name__.lower()} was removed")
        self._scene._require_open()


class Mesh(_SceneItem):
    """A registered mesh (a handle into its scene)."""

    def __init__(self, scene: Scene, handle: Any, label: str):
        self._scene, self._handle, self.label = scene, handle, label
        self._draw_source: Optional[MeshSource] = None

    @property
    def info(self) -> MeshInfo:
        """Topology and bounds the library derived once at registration. [no-gl]"""
        self._require_live()
        raw = _abi.new(_abi.antumbra_mesh_info)
        self._scene._lib.antumbra_mesh_get_info(self._scene, self._handle, ctypes.byref(raw))
        return MeshInfo(MeshFlags(raw.flags), raw.vertex_count, raw.triangle_count,
                        raw.edge_count, raw.boundary_edge_count, raw.nonmanifold_edge_count,
                        raw.degenerate_triangle_count, _xyz(raw.bounds_min),
                        _xyz(raw.bounds_max), raw.gpu_memory_bytes)

    def remove(self) -> None:
        """Destroys the mesh (InvalidStateError while an instance uses it). [gl]"""
        self._require_live()
        self._scene._context._flush_deferred()
        self._scene._lib.antumbra_mesh_destroy(self._scene, self._handle)
        self._handle = None
        self._draw_source = None

    def __repr__(self) -> str:
        return f"<antumbra.Mesh {self.label or '?'}{' (removed)' if self.removed else ''}>"


class Instance(_SceneItem):
    """A mesh placed in the world."""

    def __init__(self, scene: Scene, mesh: Mesh, casts: bool, receives: bool, hidden: bool):
        self._scene, self._handle, self.mesh = scene, None, mesh
        self._casts, self._receives, self._hidden = casts, receives, hidden
        self._model = np.identity(4)

    def _desc(self, model: Optional[MatrixLike]) -> Any:
        desc = _abi.new(_abi.antumbra_instance_desc)
        desc.flags = ((0 if self._casts else _abi.INSTANCE_NO_CAST)
                      | (0 if self._receives else _abi.INSTANCE_NO_RECEIVE)
                      | (_abi.INSTANCE_HIDDEN if self._hidden else 0))
        self.mesh._require_live()
        desc.mesh = self.mesh._handle
        matrix = np.identity(4) if model is None else model
        desc.model[:] = to_column_major(matrix, "model").tolist()
        return desc

    @property
    def model(self) -> npt.NDArray[np.float64]:
        """The object-to-world matrix as last sent (``m[row, col]``)."""
        return self._model.copy()

    @property
    def casts(self) -> bool:
        return self._casts

    @property
    def receives(self) -> bool:
        return self._receives

    @property
    def hidden(self) -> bool:
        return self._hidden

    def update(self, model: Optional[MatrixLike] = None, *, casts: Optional[bool] = None,
               receives: Optional[bool] = None, hidden: Optional[bool] = None) -> None:
        """Moves the instance and/or changes its flags; what is not given stays. [no-gl]"""
        self._require_live()
        before = (self._casts, self._receives, self._hidden)
        if casts is not None:
            self._casts = casts
        if receives is not None:
            self._receives = receives
        if hidden is not None:
            self._hidden = hidden
        desc = self._desc(self._model if model is None else model)
        try:
            self._scene._lib.antumbra_instance_update(self._scene, self._handle, ctypes.byref(desc))
        except Exception:
            self._casts, self._receives, self._hidden = before
            raise
        self._model = from_column_major(list(desc.model))

    def remove(self) -> None:
        self._require_live()
        self._scene._lib.antumbra_instance_destroy(self._scene, self._handle)
        self._scene._instances.pop(int(self._handle.id), None)
        self._handle = None

    def __repr__(self) -> str:
        return f"<antumbra.Instance of {self.mesh!r}{' (removed)' if self.removed else ''}>"


class SceneLight(_SceneItem):
    """A light added to a scene; pass it to Technique.render."""

    def __init__(self, scene: Scene, handle: Any, light: Light):
        self._scene, self._handle, self.light = scene, handle, light

    def update(self, light: Light) -> None:
        """Replaces the light's description (a moving or changed light). [no-gl]"""
        self._require_live()
        desc = light.to_abi()
        self._scene._lib.antumbra_light_update(self._scene, self._handle, ctypes.byref(desc))
        self.light = light

    def remove(self) -> None:
        self._require_live()
        self._scene._lib.antumbra_light_destroy(self._scene, self._handle)
        self._handle = None

    def __repr__(self) -> str:
        return f"<antumbra.SceneLight {self.light.type.label}{' (removed)' if self.removed else ''}>"
