"""Messages in Python's words, each asserted verbatim; every error printed once."""
from __future__ import annotations

import logging
import os
import pydoc
import subprocess
import sys
from typing import Any

import moderngl
import numpy as np
import pytest

import antumbra
from antumbra import shapes
from conftest import PACKAGE_ROOT, artefact


@pytest.fixture
def loaded(ctx: antumbra.Context) -> antumbra.Context:
    ctx.scan_plugins(artefact("ANTUMBRA_PLUGIN_DIR", "the build's plugins"))
    return ctx


@pytest.fixture
def targets(gl: moderngl.Context) -> Any:
    depth = gl.depth_texture((16, 16))
    output = gl.texture((16, 16), 1, dtype="f4")
    yield depth, output
    depth.release()
    output.release()


def frame(targets: Any, **changes: Any) -> antumbra.Frame:
    depth, output = targets
    fields: Any = dict(view=np.identity(4), projection=np.identity(4), viewport=(0, 0, 16, 16),
                       depth_texture=depth, output_texture=output)
    fields.update(changes)
    return antumbra.Frame(**fields)


def test_an_unsupported_light_names_its_type_and_who_handles_it(loaded: antumbra.Context,
                                                                 targets: Any) -> None:
    scene = loaded.create_scene()
    scene.add_instance(scene.add_mesh(*shapes.box(1, 1, 1)))
    light = scene.add_light(antumbra.Light.point((0, 3, 0)))
    handlers = [p.name for p in loaded.plugins if antumbra.LightType.POINT in p.info.light_types]
    assert {"cubemap", "volumes"} <= set(handlers)
    with loaded.create_technique("shadowmap") as tech:
        with pytest.raises(antumbra.UnsupportedError) as caught:
            tech.render(scene, light, frame(targets))
    assert str(caught.value) == ("technique 'shadowmap' does not handle point lights; point "
                                 f"lights are handled by: {', '.join(handlers)}")


def test_no_plugins_loaded_says_to_scan(ctx: antumbra.Context) -> None:
    with pytest.raises(antumbra.NotFoundError) as caught:
        ctx.create_technique("shadowmap")
    assert str(caught.value) == ("no plugin named 'shadowmap': no plugins loaded: call "
                                 "Context.scan_plugins() (or load_plugin(path)) first")
    with pytest.raises(antumbra.NotFoundError) as missing:
        ctx.scan_plugins("/no/such/folder")
    assert str(missing.value) == "plugin folder '/no/such/folder' does not exist"


def test_light_vectors_of_the_wrong_length() -> None:
    with pytest.raises(ValueError) as caught:
        antumbra.Light.directional((0, -1))
    assert str(caught.value) == ("Light.directional: direction must be 3 numbers (x, y, z), "
                                 "not 2: (0.0, -1.0)")
    with pytest.raises(TypeError) as wrong:
        antumbra.Light.point("up")
    assert str(wrong.value) == "Light.point: position must be 3 numbers (x, y, z), not 'up'"


def test_an_all_zero_model_matrix_is_refused(ctx: antumbra.Context) -> None:
    scene = ctx.create_scene()
    mesh = scene.add_mesh(*shapes.box(1, 1, 1))
    with pytest.raises(ValueError) as caught:
        scene.add_instance(mesh, np.zeros((4, 4)))
    assert str(caught.value) == ("model is all zeros, which is not a transform; pass None "
                                 "(or np.identity(4)) for the identity")
    assert scene.instances == []
    instance = scene.add_instance(mesh, None)
    assert np.array_equal(instance.model, np.identity(4))


def test_frame_checks_in_python_names(targets: Any) -> None:
    cases = [
        (dict(viewport=(0, 0, 16)), antumbra.InvalidArgumentError,
         "Frame.viewport must be 4 integers (x, y, width, height), not 3 values: (0, 0, 16)"),
        (dict(viewport=(0, 0, 0, 16)), antumbra.OutOfRangeError,
         "Frame.viewport is empty (0x16): width and height must be > 0"),
        (dict(viewport=(-1, 0, 4, 4)), antumbra.OutOfRangeError,
         "Frame.viewport starts at (-1, 0): x and y must be >= 0"),
        (dict(view=np.identity(3)), ValueError,
         "Frame.view must be a 4x4 matrix or 16 column-major numbers, not an array of shape (3, 3)"),
        (dict(projection=np.full((4, 4), np.nan)), antumbra.InvalidArgumentError,
         "Frame.projection has NaN or Inf"),
        (dict(stencil_mask=0x100), antumbra.OutOfRangeError,
         "Frame.stencil_mask must lie in 0 .. 0xFF (depth-stencil formats have 8 stencil "
         "bits), not 0x100"),
        (dict(stencil_mask=0xFF), antumbra.MissingTargetError,
         "Frame.stencil_mask grants 0xff but Frame.depth_stencil is not given: pass the "
         "framebuffer's depth-stencil attachment"),
        (dict(depth_texture="depth"), TypeError,
         "Frame.depth_texture must be a GL name (int) or an object with .glo (e.g. a moderngl "
         "texture), not str"),
        (dict(output_texture=0), antumbra.MissingTargetError,
         "Frame.output_texture is 0: a texture to write visibility to is required"),
    ]
    for changes, error_class, message in cases:
        with pytest.raises(error_class) as caught:
            frame(targets, **changes)
        assert str(caught.value) == message, changes


def test_a_counting_technique_without_stencil_says_how(loaded: antumbra.Context,
                                                       targets: Any) -> None:
    scene = loaded.create_scene()
    scene.add_instance(scene.add_mesh(*shapes.box(1, 1, 1)))
    light = scene.add_light(antumbra.Light.directional((0, -1, 0)))
    with loaded.create_technique("volumes") as tech:
        with pytest.raises(antumbra.MissingTargetError) as caught:
            tech.render(scene, light, frame(targets))
    assert str(caught.value) == (
        "technique 'volumes' counts in the stencil: the Frame needs depth_stencil (the "
        "framebuffer's depth-stencil attachment) and a stencil_mask that grants bit 0 (0xFF "
        "grants all 8); antumbra.Targets(ctx, w, h).frame(view, projection) does both")


def test_library_errors_are_raised_not_also_logged(loaded: antumbra.Context, targets: Any,
                                                   caplog: pytest.LogCaptureFixture) -> None:
    scene = loaded.create_scene()
    scene.add_instance(scene.add_mesh(*shapes.box(1, 1, 1)))
    light = scene.add_light(antumbra.Light.directional((0, -1, 0)))
    caplog.set_level(logging.DEBUG, logger="antumbra")
    with loaded.create_technique("shadowmap") as tech:
        with pytest.raises(antumbra.MissingTargetError) as caught:
            tech.render(scene, light, frame(targets, depth_texture=987654))
        with pytest.raises(antumbra.OutOfRangeError):
            tech.params["resolution"] = 3
    assert "987654 is not a 2D texture" in str(caught.value)
    errors = [r for r in caplog.records if r.levelno >= logging.ERROR]
    assert errors == [], [r.getMessage() for r in errors]
    # The library's log is still all there for whoever wants it, and slices like a list.
    texts = [text for _, text in loaded.log_messages[-2:]]
    assert any("987654 is not a 2D texture" in t for t in texts)


def test_a_missing_plugin_folder_prints_once() -> None:
    artefact("ANTUMBRA_LIBRARY", "libantumbra")
    code = ("import antumbra\nfrom antumbra.egl import HeadlessContext\n"
            "with HeadlessContext(), antumbra.Context() as ctx:\n"
            "    ctx.scan_plugins()\n")
    env = dict(os.environ, PYTHONPATH=str(PACKAGE_ROOT), ANTUMBRA_PLUGIN_PATH="/no/such/plugins")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            env=env, timeout=60)
    assert result.returncode == 1
    mentions = result.stderr.count("/no/such/plugins")
    # Only the exception (the traceback's last line), not also the library's log lines.
    assert result.stderr.strip().splitlines()[-1] == (
        "antumbra.errors.NotFoundError: antumbra_plugin_scan: ANTUMBRA_ERROR_NOT_FOUND: no "
        "plugin folder found: looked in '/no/such/plugins'")
    assert mentions == 1, result.stderr


def test_help_shows_params_and_render_is_typed_by_stats() -> None:
    text = pydoc.render_doc(antumbra.Technique, renderer=pydoc.plaintext)
    assert "params" in text and "tech.params[\"resolution\"] =" in text
    assert "StencilBitsWarning" in text
