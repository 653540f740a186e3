"""The function pointers the library keeps (get_proc_address, log) are kept alive by the
binding: the library calls them long after the caller's own references are gone."""
from __future__ import annotations

import gc
import os
import subprocess
import sys
import weakref
from pathlib import Path
from typing import Any, List, Optional, Tuple

import moderngl
import numpy as np
import pytest

import antumbra
from antumbra import gl_loader
from conftest import PACKAGE_ROOT, artefact, helper_plugin


class CountingLoader:
    """A caller's own get_proc_address: EGL's, counting the names asked for."""

    def __init__(self) -> None:
        self.names: List[str] = []
        self._egl = gl_loader.egl()

    def __call__(self, name: str) -> Optional[int]:
        self.names.append(name)
        return self._egl(name)


def callbacks_outlive_the_callers_references() -> None:
    """The scenario, run in a child process by the test below: a binding that let a
    function pointer go would make the library call freed memory, and a crash must fail
    one test, not end the whole run."""
    import moderngl as mgl
    gl = mgl.create_standalone_context(backend="egl", require=450)
    loader = CountingLoader()
    messages: List[Tuple[antumbra.LogLevel, str]] = []
    log = lambda level, text: messages.append((level, text))  # noqa: E731
    ctx = antumbra.Context(loader, log=log)
    names = loader.names
    assert names and all(n.startswith("gl") for n in names)
    loader_ref, log_ref = weakref.ref(loader), weakref.ref(log)
    del loader, log
    for _ in range(3):
        gc.collect()
    assert loader_ref() is not None and log_ref() is not None, "the binding let a callable go"
    asked_before = len(names)
    # Creating a technique makes the plugin load its GL through the library's kept
    # get_proc_address, and probe logs at creation through the kept log callback.
    technique = ctx.create_technique(ctx.load_plugin(helper_plugin("probe")))
    gc.collect()
    assert len(names) > asked_before, "get_proc_address was not called back"
    assert (antumbra.LogLevel.INFO, "probe: probe created") in messages
    depth = gl.depth_texture((8, 8))
    output = gl.texture((8, 8), 1, dtype="f4")
    scene = ctx.create_scene()
    scene.add_instance(scene.add_mesh(np.eye(3, dtype=np.float32)))
    light = scene.add_light(antumbra.Light.directional((0, -1, 0)))
    gc.collect()
    try:  # the failure is logged through the kept callback
        technique.render(scene, light, antumbra.Frame(np.eye(4), np.eye(4), (0, 0, 8, 8), 987654, output))
        raise AssertionError("a depth texture that does not exist was accepted")
    except antumbra.MissingTargetError:
        pass
    assert any("987654 is not a 2D texture" in text for _, text in messages[-2:])
    ctx.close()
    print("callbacks alive")


def test_callbacks_outlive_the_callers_references() -> None:
    artefact("ANTUMBRA_LIBRARY", "libantumbra")
    tests = Path(__file__).resolve().parent
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(PACKAGE_ROOT), str(tests)]))
    result = subprocess.run(
        [sys.executable, "-X", "faulthandler", "-c", "import test_callbacks; test_callbacks.callbacks_outlive_the_callers_references()"],
        capture_output=True, text=True, env=env, cwd=str(tests), timeout=120)
    assert result.returncode == 0 and result.stdout.strip() == "callbacks alive", \
        f"exit status {result.returncode}:\n{result.stderr[-3000:]}"


def test_a_ctypes_function_is_passed_through(gl: moderngl.Context) -> None:
    artefact("ANTUMBRA_LIBRARY", "libantumbra")
    calls = []
    egl = gl_loader.egl()

    def lookup(_user: Any, name: bytes) -> Optional[int]:
        calls.append(name)
        return egl(name.decode())

    native = antumbra._abi.get_proc_address_fn(lookup)
    with antumbra.Context(native) as ctx:
        assert ctx._get_proc_address is native and calls


def test_a_failing_loader_is_the_cause_of_the_error(gl: moderngl.Context) -> None:
    artefact("ANTUMBRA_LIBRARY", "libantumbra")

    def broken(name: str) -> Optional[int]:
        raise RuntimeError(f"no {name} here")

    with pytest.raises(antumbra.AntumbraError) as caught:
        antumbra.Context(broken)
    assert caught.value.status is not None and caught.value.message
    assert isinstance(caught.value.__cause__, RuntimeError)


def test_an_exception_in_the_log_callback_does_not_cross_c(gl: moderngl.Context) -> None:
    artefact("ANTUMBRA_LIBRARY", "libantumbra")

    def angry(level: antumbra.LogLevel, text: str) -> None:
        raise ValueError(text)

    with antumbra.Context(log=angry) as ctx:
        with pytest.warns(RuntimeWarning, match="log callback"):
            ctx.create_technique(ctx.load_plugin(helper_plugin("probe")))
        assert (antumbra.LogLevel.INFO, "probe: probe created") in ctx.log_messages


def test_dropped_objects_are_destroyed_at_the_next_gl_call(ctx: antumbra.Context,
                                                           probe: antumbra.Plugin) -> None:
    """A technique or scene garbage-collected without close() is not destroyed inside the
    collector (GL may not be current there) but at the context's next GL call."""
    technique_ref = weakref.ref(ctx.create_technique(probe))
    scene_ref = weakref.ref(ctx.create_scene())
    gc.collect()
    assert technique_ref() is None and scene_ref() is None
    assert len(ctx._deferred) == 2
    ctx.create_scene().close()
    assert ctx._deferred == []
