"""The wheel of the whole project (the root pyproject.toml, scikit-build-core from PyPI)
built in a scratch folder, installed into a fresh virtual environment, and run from `/`
with no antumbra environment variable: `python -m antumbra info` lists every plugin this
build has, from the wheel's own folder. Also: the build leaves nothing in its source tree (a private copy of the checkout).

Slow (a CMake build of the library and the plugins inside pip) and needs PyPI (for
scikit-build-core and numpy), so it is its own ctest, python.wheel.
"""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[3]


def run(command: list, **kwargs: object) -> subprocess.CompletedProcess:
    result = subprocess.run(command, capture_output=True, text=True, **kwargs)  # type: ignore[call-overload]
    assert result.returncode == 0, f"{command} failed:\n{result.stdout[-4000:]}\n{result.stderr[-4000:]}"
    return result


def snapshot_of_checkout(into: Path) -> Path:
    """A private copy of the checkout as it is now: tracked files and untracked ones git does
    not ignore (so uncommitted edits are what gets built), without build folders or .git.
    The wheel is built from it, so whether the build writes into its source tree is judged on
    a tree nothing else touches: a commit landing or another test writing into the real
    checkout during the (long) build cannot trip the check."""
    listed = run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"], cwd=REPO_ROOT).stdout
    for name in filter(None, listed.split("\0")):
        source = REPO_ROOT / name
        if not source.is_file():  # deleted in the working tree, or a submodule
            continue
        target = into / name
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(source, target)
    return into


def tree_state(root: Path) -> dict:
    """Every path under `root` with its size and modification time (directories too, so an
    empty folder the build leaves behind counts)."""
    state = {}
    for folder, dirs, files in os.walk(root):
        for name in dirs + files:
            path = Path(folder) / name
            info = path.lstat()
            # A folder by its presence only (its time moves when a file inside comes and goes).
            state[str(path.relative_to(root))] = None if path.is_dir() else (info.st_size, info.st_mtime_ns)
    return state


def test_the_wheel_carries_the_library_and_every_plugin() -> None:
    # The scratch folder is outside the checkout (the system's temporary folder).
    with tempfile.TemporaryDirectory(prefix="antumbra-wheel-") as scratch:
        check_the_wheel(Path(scratch))


def check_the_wheel(tmp_path: Path) -> None:
    plugin_dir = Path(os.environ["ANTUMBRA_PLUGIN_DIR"])
    expected = sorted(p.stem for p in plugin_dir.glob("*.so"))
    assert expected, "the build has no plugins to compare with"
    source = snapshot_of_checkout(tmp_path / "source")
    before = tree_state(source)

    # Build: a venv only for pip, the wheel built by pip's isolated build environment
    # (scikit-build-core from PyPI), its CMake build folder in the scratch folder.
    python = os.environ.get("ANTUMBRA_WHEEL_PYTHON", "/usr/bin/python3")
    run([python, "-m", "venv", str(tmp_path / "build-venv")])
    env = {k: v for k, v in os.environ.items() if not k.startswith("ANTUMBRA_") and k != "PYTHONPATH"}
    if shutil.which("ccache"):
        env["CMAKE_ARGS"] = "-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
    # scikit-build-core's build-dir setting (pip before 23.1 has no --config-settings).
    build_env = dict(env, SKBUILD_BUILD_DIR=str(tmp_path / "cmake-build"))
    run([str(tmp_path / "build-venv" / "bin" / "pip"), "wheel", str(source), "--no-deps",
         "-w", str(tmp_path / "dist")], env=build_env, timeout=1500)
    assert (tmp_path / "cmake-build" / "CMakeCache.txt").is_file()
    wheels = list((tmp_path / "dist").glob("antumbra-*.whl"))
    assert len(wheels) == 1, wheels
    assert wheels[0].name.endswith("-py3-none-linux_x86_64.whl"), wheels[0].name

    # Install into a fresh venv, then run from / with no antumbra variable set.
    run([python, "-m", "venv", str(tmp_path / "venv")])
    pip = str(tmp_path / "venv" / "bin" / "pip")
    run([pip, "install", str(wheels[0])], env=env, timeout=600)
    venv_python = str(tmp_path / "venv" / "bin" / "python")
    info = run([venv_python, "-m", "antumbra", "info", "--json"], cwd="/", env=env, timeout=120)
    listed = json.loads(info.stdout)
    site = run([venv_python, "-c", "import antumbra, os; print(os.path.dirname(antumbra.__file__))"],
               cwd="/", env=env).stdout.strip()
    assert listed["library"] == os.path.join(site, "_native", "lib", "libantumbra.so")
    assert sorted(p["name"] for p in listed["plugins"]) == expected
    for plugin in listed["plugins"]:
        assert plugin["path"].startswith(os.path.join(site, "_native", "lib", "antumbra", "plugins")), plugin
    text = run([venv_python, "-m", "antumbra", "info"], cwd="/", env=env, timeout=120).stdout
    assert f"{len(expected)} plugin(s)" in text

    # The metadata pip shows.
    shown = run([pip, "show", "antumbra"], env=env).stdout
    assert "Version: 0.1.0" in shown and "Requires: numpy" in shown

    # Nothing was written into the source tree (no build/, no egg-info, no _skbuild), and
    # nothing in it changed.
    after = tree_state(source)
    added = sorted(set(after) - set(before))
    changed = sorted(k for k in before if k in after and after[k] != before[k])
    removed = sorted(set(before) - set(after))
    assert not (added or changed or removed), f"the wheel build wrote into its source tree: added {added[:20]}, " \
                                              f"changed {changed[:20]}, removed {removed[:20]}"
