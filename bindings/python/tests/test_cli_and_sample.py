"""`python -m antumbra info` lists what the plugins declare; the Python sample renders
with the techniques that are built and says which are not."""
from __future__ import annotations

import json
import re
import os
import struct
import subprocess
import sys
import zlib
from pathlib import Path
from typing import Any, Tuple

import numpy as np
import pytest

from conftest import PACKAGE_ROOT, REPO_ROOT, artefact, helper_plugin


def run(*args: str, **env_changes: str) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONPATH=str(PACKAGE_ROOT), **env_changes)
    return subprocess.run([sys.executable, *args], capture_output=True, text=True, env=env,
                          timeout=120)


def test_info_lists_plugins_capabilities_and_parameters() -> None:
    artefact("ANTUMBRA_LIBRARY", "libantumbra")
    probe = helper_plugin("probe")
    plugins = artefact("ANTUMBRA_PLUGIN_DIR", "the build's plugins")
    text = run("-m", "antumbra", "info", "--plugins", str(probe.parent), "--plugins", str(plugins))
    assert text.returncode == 0, text.stderr
    out = text.stdout
    assert "probe 0.0.1: Test plugin: writes its level parameter." in out
    assert "lights: directional; output: visibility; approximate" in out
    assert "- level (id 1): float [0.0, 1.0], default 1.0, sweep [0.0, 0.5, 1.0] [sweep]" in out
    assert "- mode (id 4): enum {first, second, third}, default second" in out
    assert "- size (id 5): int [16, 4096], default 256 [needs_recreate]" in out
    for plugin in sorted(plugins.glob("*.so")):
        assert f"\n{plugin.stem} " in out, f"{plugin.stem} not listed"
    # A plugin that fails to load is skipped and reported, not fatal.
    assert "bad_table.so" in text.stderr

    listed = json.loads(run("-m", "antumbra", "info", "--json", "--plugins", str(probe.parent)).stdout)
    by_name = {p["name"]: p for p in listed["plugins"]}
    assert by_name["probe"]["light_types"] == ["directional"]
    assert [p["name"] for p in by_name["probe"]["parameters"]] == ["level", "flag", "count", "mode", "size"]
    assert by_name["scene_echo"]["uses_normals"] and not by_name["scene_echo"]["needs_normals"]


def test_info_without_folders_uses_the_librarys_default_folder() -> None:
    plugins = artefact("ANTUMBRA_PLUGIN_DIR", "the build's plugins")
    env = {k: v for k, v in os.environ.items() if k != "ANTUMBRA_PLUGIN_PATH"}
    env["PYTHONPATH"] = str(PACKAGE_ROOT)
    result = subprocess.run([sys.executable, "-m", "antumbra", "info", "--json"], capture_output=True,
                            text=True, env=env, timeout=120)
    assert result.returncode == 0, result.stderr
    names = sorted(p["name"] for p in json.loads(result.stdout)["plugins"])
    assert names == sorted(p.stem for p in plugins.glob("*.so"))


def read_png(path: Path) -> np.ndarray:
    """Decodes the sample's 8-bit RGB PNGs (filter 0 rows), to check what it wrote."""
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, size = 8, b"", (0, 0)
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            size = struct.unpack(">II", body[:8])
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    w, h = size
    rows = np.frombuffer(zlib.decompress(idat), np.uint8).reshape(h, 1 + 3 * w)
    assert np.all(rows[:, 0] == 0)
    return rows[:, 1:].reshape(h, w, 3)


def test_the_sample_renders_what_is_built_and_names_what_is_not(tmp_path: Path) -> None:
    artefact("ANTUMBRA_LIBRARY", "libantumbra")
    test_plugins = helper_plugin("scene_echo").parent
    plugins = artefact("ANTUMBRA_PLUGIN_DIR", "the build's plugins")
    sample = REPO_ROOT / "samples" / "python" / "two_techniques.py"
    result = run(str(sample), "--out", str(tmp_path), "--size", "64", "48",
                 "no_such_technique", "none", "scene_echo",
                 ANTUMBRA_PLUGIN_PATH=f"{plugins}:{test_plugins}")
    assert result.returncode == 0, result.stderr
    assert "no_such_technique: not built; skipping (plugins found: " in result.stdout
    shapes: Tuple[Any, ...] = ()
    for name in ("none", "scene_echo"):
        mask = read_png(tmp_path / f"{name}_mask.png")
        shaded = read_png(tmp_path / f"{name}_shaded.png")
        shapes += (mask.shape, shaded.shape)
        if name == "none":
            assert np.all(mask == 255), "none lights everything"
        else:
            assert len(np.unique(mask)) > 10, "scene_echo's mask follows the depth"
    assert set(shapes) == {(48, 64, 3)}
    assert not (tmp_path / "no_such_technique_mask.png").exists()


def test_the_interactive_sample_runs_frames_under_xvfb() -> None:
    """samples/python/orbit.py in a pyglet window on Xvfb: a few frames, the technique
    switched every frame; each frame's mask and the shaded picture are reported."""
    import shutil
    artefact("ANTUMBRA_LIBRARY", "libantumbra")
    plugins = artefact("ANTUMBRA_PLUGIN_DIR", "the build's plugins")
    xvfb = shutil.which("xvfb-run")
    try:
        import pyglet  # noqa: F401
    except ImportError:
        xvfb = None
    if xvfb is None:
        message = "xvfb-run or pyglet is missing (scripts/install-deps installs both)"
        if os.environ.get("ANTUMBRA_TEST_STRICT") == "1":
            pytest.fail(message)
        pytest.skip(message)
    sample = REPO_ROOT / "samples" / "python" / "orbit.py"
    env = dict(os.environ, PYTHONPATH=str(PACKAGE_ROOT), ANTUMBRA_PLUGIN_PATH=str(plugins))
    result = subprocess.run([xvfb, "-a", "-s", "-screen 0 640x480x24", sys.executable, str(sample),
                             "--frames", "8", "--cycle", "--size", "160", "100"],
                            capture_output=True, text=True, env=env, timeout=240)
    assert result.returncode == 0, result.stderr
    frames = re.findall(r"^frame (\d+): (\w+) under a (\w+) light, ([\d.]+)% shadowed, "
                        r"screen mean ([\d.]+)$", result.stdout, re.M)
    assert [int(f[0]) for f in frames] == list(range(8)), result.stdout
    shown = {(name, light): (float(shadow), float(mean)) for _, name, light, shadow, mean in frames}
    assert {"none", "shadowmap", "volumes"} <= {name for name, _ in shown}
    assert {light for _, light in shown} >= {"directional", "spot"}
    for (name, light), (shadow, mean) in shown.items():
        if name == "none":
            assert shadow == 0.0
        else:
            assert shadow > 0.5, (name, light)
            # The shadow darkens the picture against the unshadowed frame of that light.
            assert mean < shown[("none", light)][1], (name, light)
