"""Bad input raises the exception class of the library's status, carrying the library's
own message (the one it also logs), and changes nothing: no object made, no pixel written."""
from __future__ import annotations

import ctypes
import os
import subprocess
import sys
from typing import Any, Callable, Type

import moderngl
import numpy as np
import pytest

import antumbra
from antumbra import _abi
from conftest import PACKAGE_ROOT, artefact, helper_plugin
from antumbra import matrices
from scenes import box


def raises_library_error(ctx: antumbra.Context, error_class: Type[antumbra.AntumbraError],
                         status: int, call: Callable[[], Any]) -> antumbra.AntumbraError:
    """Runs `call`, which must fail with `error_class`; checks that the exception carries
    the status, its name and exactly the message the library logged for the failure."""
    ctx.log_messages.clear()
    with pytest.raises(error_class) as caught:
        call()
    error = caught.value
    assert error.status == status
    assert error.status_name == antumbra.status_name(status)
    assert error.message, "the library gave no message"
    assert error.message in str(error) and error.status_name in str(error)
    # The library logs each failure as it records it (some messages gain the function's
    # name as a prefix afterwards).
    logged = [text for _, text in ctx.log_messages]
    assert any(text and text in error.message for text in logged), \
        f"{error.message!r} is not the library's message (it logged {logged})"
    return error


@pytest.fixture
def targets(gl: moderngl.Context) -> Any:
    depth = gl.depth_texture((16, 16))
    output = gl.texture((16, 16), 1, dtype="f4")
    output.write(np.full((16, 16), 0.5, np.float32).tobytes())
    yield depth, output
    depth.release()
    output.release()


@pytest.fixture
def scene(ctx: antumbra.Context) -> antumbra.Scene:
    scene = ctx.create_scene()
    positions, indices = box(1, 1, 1)
    scene.add_instance(scene.add_mesh(positions, indices, label="box"))
    return scene


def frame(targets: Any, **changes: Any) -> antumbra.Frame:
    depth, output = targets
    fields = dict(view=np.identity(4), projection=np.identity(4), viewport=(0, 0, 16, 16),
                  depth_texture=depth, output_texture=output)
    fields.update(changes)
    return antumbra.Frame(**fields)


def test_out_of_range_parameter(ctx: antumbra.Context, probe: antumbra.Plugin) -> None:
    technique = ctx.create_technique(probe)
    error = raises_library_error(ctx, antumbra.OutOfRangeError, _abi.ERROR_OUT_OF_RANGE,
                                 lambda: technique.set_param("count", 9))
    assert isinstance(error, ValueError) and error.function == "antumbra_technique_set_param"
    assert technique.params["count"] == 4  # refused values leave the parameter unchanged


def test_non_integer_for_an_int_parameter(ctx: antumbra.Context, probe: antumbra.Plugin) -> None:
    technique = ctx.create_technique(probe)
    raises_library_error(ctx, antumbra.InvalidArgumentError, _abi.ERROR_INVALID_ARGUMENT,
                         lambda: technique.set_param("count", 2.5))
    raises_library_error(ctx, antumbra.InvalidArgumentError, _abi.ERROR_INVALID_ARGUMENT,
                         lambda: technique.set_param("level", float("nan")))


def test_unknown_parameter_name(ctx: antumbra.Context, probe: antumbra.Plugin) -> None:
    technique = ctx.create_technique(probe)
    error = raises_library_error(ctx, antumbra.NotFoundError, _abi.ERROR_NOT_FOUND,
                                 lambda: technique.params["no_such_parameter"])
    assert isinstance(error, LookupError)


def test_missing_depth_texture_writes_nothing(ctx: antumbra.Context, probe: antumbra.Plugin,
                                              scene: antumbra.Scene, targets: Any) -> None:
    technique = ctx.create_technique(probe)
    light = scene.add_light(antumbra.Light.directional((0, -1, 0)))
    with pytest.raises(antumbra.MissingTargetError,
                       match=r"^Frame.depth_texture is 0: the camera's depth texture is required$"):
        technique.render(scene, light, frame(targets, depth_texture=0))
    raises_library_error(ctx, antumbra.MissingTargetError, _abi.ERROR_MISSING_TARGET,
                         lambda: technique.render(scene, light, frame(targets, depth_texture=987654)))
    assert np.all(ctx.read_red(targets[1]) == np.float32(0.5))
    technique.render(scene, light, frame(targets))  # the same call with the depth works
    assert np.all(ctx.read_red(targets[1]) == np.float32(1.0))


def test_viewport_larger_than_the_targets(ctx: antumbra.Context, probe: antumbra.Plugin,
                                          scene: antumbra.Scene, targets: Any) -> None:
    technique = ctx.create_technique(probe)
    light = scene.add_light(antumbra.Light.directional((0, -1, 0)))
    raises_library_error(ctx, antumbra.MissingTargetError, _abi.ERROR_MISSING_TARGET,
                         lambda: technique.render(scene, light, frame(targets, viewport=(8, 8, 16, 16))))


def test_singular_camera(ctx: antumbra.Context, probe: antumbra.Plugin, scene: antumbra.Scene,
                         targets: Any) -> None:
    technique = ctx.create_technique(probe)
    light = scene.add_light(antumbra.Light.directional((0, -1, 0)))
    # Refused by the Frame itself, in Python's names, before any library call.
    with pytest.raises(ValueError, match=r"^Frame.view is all zeros, which is not a transform$"):
        technique.render(scene, light, frame(targets, view=np.zeros((4, 4))))
    with pytest.raises(antumbra.InvalidArgumentError,
                       match=r"^Frame.projection is singular \(not invertible\)$"):
        frame(targets, projection=np.diag([1.0, 1.0, 0.0, 1.0]))
    # Scale-free: a camera 1e5 units out, or scaled by 1e-110, is invertible.
    frame(targets, view=matrices.translation(1e5, 0, 0), projection=np.identity(4) * 1e-110)


def test_unsupported_light_type(ctx: antumbra.Context, probe: antumbra.Plugin,
                                scene: antumbra.Scene, targets: Any) -> None:
    assert not probe.supports(antumbra.LightType.POINT)
    technique = ctx.create_technique(probe)
    light = scene.add_light(antumbra.Light.point((0, 3, 0)))
    with pytest.raises(antumbra.UnsupportedError) as caught:
        technique.render(scene, light, frame(targets))
    assert str(caught.value) == ("technique 'probe' does not handle point lights; point "
                                 "lights are handled by: no loaded technique")


def test_bad_meshes(ctx: antumbra.Context, scene: antumbra.Scene) -> None:
    positions, indices = box(1, 1, 1)
    nan = positions.copy()
    nan[3, 1] = np.nan
    raises_library_error(ctx, antumbra.InvalidArgumentError, _abi.ERROR_INVALID_ARGUMENT,
                         lambda: scene.add_mesh(nan, indices))
    raises_library_error(ctx, antumbra.InvalidArgumentError, _abi.ERROR_INVALID_ARGUMENT,
                         lambda: scene.add_mesh(positions, [0, 1, 8]))
    raises_library_error(ctx, antumbra.OutOfRangeError, _abi.ERROR_OUT_OF_RANGE,
                         lambda: scene.add_mesh(positions, [0, 1, 2, 3]))
    # What numpy cannot carry as the ABI's types is refused before the call.
    with pytest.raises(ValueError):
        scene.add_mesh(positions, [0, 1, -2])
    with pytest.raises(TypeError):
        scene.add_mesh(positions, [0.0, 1.0, 2.0])
    with pytest.raises(ValueError):
        scene.add_mesh(np.zeros((4, 2), np.float32))


def test_bad_instances_and_lights(ctx: antumbra.Context, scene: antumbra.Scene) -> None:
    positions, indices = box(1, 1, 1)
    mesh = scene.add_mesh(positions, indices)
    raises_library_error(ctx, antumbra.InvalidArgumentError, _abi.ERROR_INVALID_ARGUMENT,
                         lambda: scene.add_instance(mesh, np.diag([1.0, 0.0, 1.0, 1.0])))
    raises_library_error(ctx, antumbra.OutOfRangeError, _abi.ERROR_OUT_OF_RANGE,
                         lambda: scene.add_light(antumbra.Light.spot((0, 1, 0), (0, -1, 0), 2.0)))
    raises_library_error(ctx, antumbra.InvalidArgumentError, _abi.ERROR_INVALID_ARGUMENT,
                         lambda: scene.add_light(antumbra.Light.directional((0, 0, 0))))
    instance = scene.add_instance(mesh)
    raises_library_error(ctx, antumbra.InvalidStateError, _abi.ERROR_INVALID_STATE, mesh.remove)
    instance.remove()
    mesh.remove()
    with pytest.raises(antumbra.ClosedError):
        scene.add_instance(mesh)


def test_stale_handle_through_the_raw_table(ctx: antumbra.Context, scene: antumbra.Scene) -> None:
    """The C functions are reachable raw too, with the same error handling."""
    lib = ctx._lib
    raises_library_error(ctx, antumbra.InvalidHandleError, _abi.ERROR_INVALID_HANDLE,
                         lambda: lib.antumbra_light_destroy(scene, _abi.antumbra_light(4242)))
    desc = antumbra.Light.directional((0, -1, 0)).to_abi()
    desc.struct_size = 8
    raises_library_error(ctx, antumbra.StructSizeError, _abi.ERROR_STRUCT_SIZE,
                         lambda: lib.antumbra_light_create(scene, ctypes.byref(desc),
                                                           ctypes.byref(_abi.antumbra_light())))


def test_plugins_that_do_not_load(ctx: antumbra.Context, tmp_path: Any) -> None:
    error = raises_library_error(ctx, antumbra.NotFoundError, _abi.ERROR_NOT_FOUND,
                                 lambda: ctx.load_plugin(tmp_path / "missing.so"))
    assert "missing.so" in error.message
    ctx.load_plugin(helper_plugin("probe"))
    raises_library_error(ctx, antumbra.NotFoundError, _abi.ERROR_NOT_FOUND,
                         lambda: ctx.plugin("no_such_technique"))
    library = artefact("ANTUMBRA_LIBRARY", "libantumbra")  # a shared library, not a plugin
    raises_library_error(ctx, antumbra.LoadFailedError, _abi.ERROR_LOAD_FAILED,
                         lambda: ctx.load_plugin(library))


def test_objects_after_close_raise_closed_error(gl: moderngl.Context, probe: antumbra.Plugin) -> None:
    ctx = probe.context
    technique = ctx.create_technique(probe)
    scene = ctx.create_scene()
    ctx.close()
    assert technique.closed and scene.closed
    with pytest.raises(antumbra.ClosedError):
        technique.params["level"] = 0.5
    with pytest.raises(antumbra.ClosedError):
        scene.add_light(antumbra.Light.directional((0, -1, 0)))
    with pytest.raises(antumbra.ClosedError):
        ctx.create_scene()
    ctx.close()  # closing twice is harmless


def test_context_without_a_current_gl_context() -> None:
    """antumbra_context_create's own message (the thread's, as there is no context yet)."""
    artefact("ANTUMBRA_LIBRARY", "libantumbra")
    code = ("import antumbra\n"
            "try:\n    antumbra.Context()\n"
            "except antumbra.UnsupportedError as e:\n"
            "    print('raised', e.status_name, '|', e.message)\n")
    env = dict(os.environ, PYTHONPATH=str(PACKAGE_ROOT))
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            env=env, timeout=60)
    assert result.returncode == 0, result.stderr
    line = result.stdout.strip()
    assert line.startswith("raised ANTUMBRA_ERROR_UNSUPPORTED | ") and len(line) > 40, line
