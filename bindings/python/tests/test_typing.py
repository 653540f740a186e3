"""mypy --strict passes on the package and the samples, and catches what the types say:
a str is not a GLName, and render(stats=True) returns Stats, not Optional[Stats]."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import PACKAGE_ROOT, REPO_ROOT, STRICT


def mypy(*args: str) -> subprocess.CompletedProcess:
    try:
        import mypy  # noqa: F401
    except ImportError:
        message = "mypy is not installed (scripts/install-deps installs Debian's)"
        if STRICT:
            pytest.fail(message)
        pytest.skip(message)
    env = dict(os.environ, MYPYPATH=str(PACKAGE_ROOT))
    return subprocess.run([sys.executable, "-m", "mypy", "--strict", "--no-incremental", "--cache-dir", os.devnull,
                           "--config-file", str(PACKAGE_ROOT / "pyproject.toml"), *args],
                          capture_output=True, text=True, env=env, cwd=PACKAGE_ROOT, timeout=600)


def test_mypy_strict_passes_on_the_package_and_the_samples() -> None:
    result = mypy("antumbra", str(REPO_ROOT / "samples" / "python"))
    assert result.returncode == 0, result.stdout + result.stderr
    assert result.stdout.startswith("Success: no issues found")


def test_the_types_catch_a_string_name_and_know_stats(tmp_path: Path) -> None:
    user = tmp_path / "user_code.py"
    user.write_text(
        "import antumbra\n"
        "def use(tech: antumbra.Technique, scene: antumbra.Scene, frame: antumbra.Frame) -> int:\n"
        "    stats = tech.render(scene, None, frame, stats=True)\n"
        "    nothing = tech.render(scene, None, frame)\n"
        "    reveal_type(nothing)\n"
        "    antumbra.Frame(1, 2, (0, 0, 1, 1), depth_texture='depth', output_texture=3)\n"
        "    return stats['draw_calls']\n")
    result = mypy(str(user))
    lines = result.stdout.splitlines()
    assert any("user_code.py:5: note: Revealed type is \"None\"" in line for line in lines), lines
    assert any("user_code.py:6: error: Argument \"depth_texture\" to \"Frame\" has incompatible "
               "type \"str\"" in line for line in lines), lines
    assert not any("user_code.py:7" in line for line in lines), lines  # Stats, not Optional
