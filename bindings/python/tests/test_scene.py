"""Meshes from numpy, instances with numpy model matrices, lights and frames from plain
numbers reach a plugin as the Python caller meant them. The scene_echo test plugin logs
what the library hands it; the checks compute the expectations independently with numpy
(e.g. world bounds as model @ corners), so a transposed matrix cannot pass."""
from __future__ import annotations

import json
from typing import Any, Dict

import moderngl
import numpy as np
import pytest

import antumbra
from antumbra import LightType, MeshFlags, matrices
from conftest import helper_plugin
from scenes import box, plane, uv_sphere


@pytest.fixture
def echo(ctx: antumbra.Context) -> antumbra.Technique:
    return ctx.create_technique(ctx.load_plugin(helper_plugin("scene_echo")))


@pytest.fixture
def targets(gl: moderngl.Context) -> Any:
    depth = gl.depth_texture((24, 16))
    normals = gl.texture((24, 16), 4, dtype="f2")
    output = gl.texture((24, 16), 1, dtype="f4")
    stencil = gl.depth_renderbuffer((24, 16))  # moderngl 5.7 has no stencil formats
    yield depth, normals, output, stencil
    for t in (depth, normals, output, stencil):
        t.release()


def echoed(ctx: antumbra.Context) -> Dict[str, Any]:
    prefix = "scene_echo: echo "  # the library names the plugin a message comes from
    messages = [text for _, text in ctx.log_messages if text.startswith(prefix)]
    assert messages, "scene_echo logged nothing"
    return json.loads(messages[-1][len(prefix):])  # type: ignore[no-any-return]


def world_bounds(model: np.ndarray, positions: np.ndarray) -> np.ndarray:
    homogeneous = np.c_[positions.astype(np.float64), np.ones(len(positions))]
    world = (model @ homogeneous.T).T[:, :3]
    return np.array([world.min(axis=0), world.max(axis=0)])


def test_mesh_info_from_numpy(ctx: antumbra.Context) -> None:
    scene = ctx.create_scene()
    closed = scene.add_mesh(*box(1.0, 0.5, 2.0), label="box")
    info = closed.info
    assert (info.vertex_count, info.triangle_count, info.edge_count) == (8, 12, 18)
    assert info.closed and info.boundary_edge_count == 0
    assert info.bounds_min == (-1.0, -0.5, -2.0) and info.bounds_max == (1.0, 0.5, 2.0)
    open_info = scene.add_mesh(*plane(3.0)).info
    assert not open_info.closed and open_info.flags & MeshFlags.HAS_BOUNDARY
    assert open_info.boundary_edge_count == 4
    sphere = scene.add_mesh(*uv_sphere(1.0, 6, 8)).info
    assert sphere.closed and sphere.triangle_count == 2 * 8 * (6 - 1)
    # Non-indexed, float64 and int64 input is converted to the ABI's float32 / uint32.
    positions, indices = box(1, 1, 1)
    soup = scene.add_mesh(positions[indices.reshape(-1)].astype(np.float64)).info
    assert soup.triangle_count == 12 and soup.vertex_count == 36
    assert scene.add_mesh(positions, indices.astype(np.int64)).info.closed
    assert scene.gpu_memory > 0


def test_instances_arrive_with_the_numpy_matrix(ctx: antumbra.Context, echo: antumbra.Technique,
                                                targets: Any) -> None:
    depth, normals, output, stencil = targets
    scene = ctx.create_scene()
    positions, indices = box(1.0, 0.5, 0.25)
    mesh = scene.add_mesh(positions, indices)
    model = (matrices.translation(10.0, -2.0, 3.5) @ matrices.rotation((1.0, 2.0, 0.5), 0.7)
             @ matrices.scaling(2.0, 1.0, 3.0))
    moving = scene.add_instance(mesh, model)
    scene.add_instance(mesh, matrices.translation(0, 5, 0), casts=False)
    scene.add_instance(mesh, hidden=True)
    light = scene.add_light(antumbra.Light.directional((0.0, -2.0, 0.0)))
    frame = antumbra.Frame(np.identity(4), np.identity(4), (0, 0, 24, 16), depth, output)
    echo.render(scene, light, frame)
    seen = echoed(ctx)
    assert len(seen["instances"]) == 2, "a hidden instance is left out"
    first, second = seen["instances"]
    np.testing.assert_array_equal(matrices.from_column_major(first["model"]), model)
    expected = world_bounds(model, positions)
    np.testing.assert_allclose([first["world_min"], first["world_max"]], expected, rtol=0, atol=1e-12)
    assert second["flags"] == antumbra._abi.INSTANCE_NO_CAST
    np.testing.assert_allclose(second["world_min"], [-1.0, 4.5, -0.25])
    # The mesh arrives exactly as the numpy arrays were.
    np.testing.assert_array_equal(np.asarray(seen["meshes"][0]["positions"], np.float32).reshape(-1, 3), positions)
    np.testing.assert_array_equal(np.asarray(seen["meshes"][0]["indices"]).reshape(-1, 3), indices)

    moved = matrices.translation(-4.0, 0.0, 0.0)
    moving.update(moved, casts=False)
    echo.render(scene, light, frame)
    first = echoed(ctx)["instances"][0]
    np.testing.assert_allclose([first["world_min"], first["world_max"]], world_bounds(moved, positions))
    assert first["flags"] == antumbra._abi.INSTANCE_NO_CAST and not moving.casts
    np.testing.assert_array_equal(moving.model, moved)


def test_frame_and_light_arrive_as_given(ctx: antumbra.Context, echo: antumbra.Technique,
                                         targets: Any) -> None:
    depth, normals, output, stencil = targets
    scene = ctx.create_scene()
    scene.add_instance(scene.add_mesh(*box(1, 1, 1)))
    spot = antumbra.Light.spot((1.0, 6.0, 2.0), (0.0, -3.0, 4.0), 0.6, range=25.0)
    light = scene.add_light(spot)
    view = matrices.look_at((4.0, 3.0, 5.0), (0.0, 0.5, 0.0))
    projection = matrices.perspective(0.8, 1.5, 0.1, 100.0)
    frame = antumbra.Frame(view, projection, (2, 1, 20, 14), depth_texture=depth,
                           output_texture=output, normal_texture=normals,
                           normal_encoding=antumbra.NormalEncoding.SIGNED,
                           depth_stencil=stencil, stencil_mask=0)
    echo.render(scene, light, frame)
    seen = echoed(ctx)
    f = seen["frame"]
    np.testing.assert_array_equal(matrices.from_column_major(f["view"]), view)
    np.testing.assert_array_equal(matrices.from_column_major(f["projection"]), projection)
    # The GL convention: a point in front of the camera has negative view-space z.
    target_in_view = view @ np.array([0.0, 0.5, 0.0, 1.0])
    assert target_in_view[2] < 0 and abs(target_in_view[0]) < 1e-12
    assert f["viewport"] == [2, 1, 20, 14] and f["stencil_mask"] == 0
    assert (f["depth_texture"], f["normal_texture"], f["output_texture"]) == (depth.glo, normals.glo, output.glo)
    assert f["depth_stencil"] == [stencil.glo, antumbra._abi.GL_RENDERBUFFER]
    ls = seen["light"]
    assert ls["type"] == LightType.SPOT and ls["range"] == 25.0 and ls["spot_angle"] == 0.6
    assert ls["position"] == [1.0, 6.0, 2.0]
    np.testing.assert_allclose(ls["direction"], [0.0, -0.6, 0.8])  # normalized by the library
    assert seen["params"] == [1.0]

    light.update(antumbra.Light.spot((1.0, 6.0, 2.0), (0.0, -1.0, 0.0), 0.3, cast_shadows=False))
    echo.params["gain"] = 2.5
    echo.render(scene, light, frame)
    seen = echoed(ctx)
    assert seen["light"]["spot_angle"] == 0.3 and seen["light"]["flags"] == antumbra._abi.LIGHT_NO_SHADOWS
    assert seen["params"] == [2.5]


def test_flat_column_major_matrices_are_taken_as_they_are(ctx: antumbra.Context,
                                                          echo: antumbra.Technique, targets: Any) -> None:
    depth, _, output, _ = targets
    scene = ctx.create_scene()
    scene.add_instance(scene.add_mesh(*box(1, 1, 1)), matrices.translation(1, 2, 3).T.reshape(16))
    light = scene.add_light(antumbra.Light.directional((0, -1, 0)))
    view = matrices.translation(0, 0, -5)
    echo.render(scene, light, antumbra.Frame(view.T.reshape(16).tolist(), np.identity(4),
                                             (0, 0, 24, 16), depth, output))
    seen = echoed(ctx)
    np.testing.assert_allclose(seen["instances"][0]["world_min"], [0, 1, 2])
    np.testing.assert_array_equal(matrices.from_column_major(seen["frame"]["view"]), view)
    with pytest.raises(ValueError, match="4x4"):
        antumbra.Frame(np.identity(3), np.identity(4), (0, 0, 1, 1), depth, output).to_abi()


def test_statistics_are_a_dict(ctx: antumbra.Context, echo: antumbra.Technique, targets: Any) -> None:
    depth, _, output, _ = targets
    scene = ctx.create_scene()
    scene.add_instance(scene.add_mesh(*box(1, 1, 1)))
    light = scene.add_light(antumbra.Light.directional((0, -1, 0)))
    frame = antumbra.Frame(np.identity(4), np.identity(4), (0, 0, 24, 16), depth, output)
    assert echo.render(scene, light, frame) is None
    stats = echo.render(scene, light, frame, stats=True, samples=True)
    assert stats is not None
    assert stats["pass_count"] == 1 and stats["draw_calls"] == 1 and not stats["cached"]
    assert stats["passes"] == [{"name": "mask", "gpu_ms": 0.0, "samples_passed": 24 * 16,
                                "draw_calls": 1, "primitives": 1}]
    assert stats["samples_passed"] == 24 * 16
    timed = echo.render(scene, light, frame, gpu_time=True)
    assert timed is not None and timed["gpu_ms"] >= 0.0


def test_meshes_from_the_hosts_gl_buffers(gl: moderngl.Context, ctx: antumbra.Context,
                                          echo: antumbra.Technique, targets: Any) -> None:
    """A moderngl buffer is read once into the library's own (here at an offset, with a
    stride, and with 16-bit indices) and arrives as the CPU path's mesh does."""
    depth, _, output, _ = targets
    positions, indices = box(0.5, 1.0, 1.5)
    padded = np.zeros((len(positions), 4), np.float32)  # xyz + one float of padding
    padded[:, :3] = positions
    vertex_bytes = b"\0" * 16 + padded.tobytes()
    vbo = gl.buffer(vertex_bytes)
    ibo = gl.buffer(indices.astype(np.uint16).tobytes())
    scene = ctx.create_scene()
    mesh = scene.add_mesh_from_buffers(vbo, len(positions), index_buffer=ibo, index_count=indices.size,
                                       index_type=0x1403, position_stride=16, position_offset=16,
                                       label="from moderngl")  # GL_UNSIGNED_SHORT
    assert mesh.info == scene.add_mesh(positions, indices).info
    scene.add_instance(mesh)
    light = scene.add_light(antumbra.Light.directional((0, -1, 0)))
    echo.render(scene, light, antumbra.Frame(np.identity(4), np.identity(4), (0, 0, 24, 16), depth, output))
    seen = echoed(ctx)["meshes"][0]
    np.testing.assert_array_equal(np.asarray(seen["positions"], np.float32).reshape(-1, 3), positions)
    np.testing.assert_array_equal(np.asarray(seen["indices"]).reshape(-1, 3), indices)
    with pytest.raises(antumbra.GLError):
        scene.add_mesh_from_buffers(vbo, 999, position_stride=16)  # larger than the buffer
    vbo.release()
    ibo.release()


def test_prepare_returns_statistics_too(ctx: antumbra.Context, echo: antumbra.Technique,
                                        targets: Any) -> None:
    depth, _, output, _ = targets
    scene = ctx.create_scene()
    scene.add_instance(scene.add_mesh(*box(1, 1, 1)))
    light = scene.add_light(antumbra.Light.directional((0, -1, 0)))
    frame = antumbra.Frame(np.identity(4), np.identity(4), (0, 0, 24, 16), depth, output)
    stats = echo.prepare(scene, light, frame, stats=True)
    assert stats is not None and stats["pass_count"] == 0 and stats["passes"] == []
