"""How the package finds libantumbra (env var, next to the package, the checkout's build
folder, the system), what it says when it cannot, and that `pip install` of the package
works offline and the installed copy finds its library and plugins."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any, Dict

import pytest

from antumbra import IncompatibleError, LibraryNotFoundError, _library
from conftest import PACKAGE_ROOT, REPO_ROOT, artefact, plugin_files


def test_the_environment_variable_wins_and_fails_loudly(monkeypatch: Any, tmp_path: Path) -> None:
    missing = tmp_path / "nowhere" / "libantumbra.so"
    monkeypatch.setenv("ANTUMBRA_LIBRARY", str(missing))
    assert _library.candidates() == [("$ANTUMBRA_LIBRARY", missing)]
    with pytest.raises(LibraryNotFoundError) as caught:
        _library.find_and_load()
    assert str(missing) in str(caught.value) and "$ANTUMBRA_LIBRARY" in str(caught.value)
    assert isinstance(caught.value, OSError)
    monkeypatch.setenv("ANTUMBRA_LIBRARY", str(tmp_path))  # a folder holding the library
    assert [p for _, p in _library.candidates()][0] == tmp_path / "libantumbra.so"


def test_search_order_without_the_variable(monkeypatch: Any) -> None:
    monkeypatch.delenv("ANTUMBRA_LIBRARY", raising=False)
    places = _library.candidates()
    kinds = [where for where, _ in places]
    assert kinds[0] == "the wheel's native folder"
    assert places[0][1] == PACKAGE_ROOT / "antumbra" / "_native" / "lib" / "libantumbra.so"
    assert kinds.index("the wheel's native folder") < kinds.index("next to the package")
    assert dict((p, w) for w, p in places)[PACKAGE_ROOT / "antumbra" / "libantumbra.so"] == \
        "next to the package"
    checkout = [p for where, p in places if where == "the checkout's build folder"]
    assert checkout[0] == REPO_ROOT / "build" / "lib" / "libantumbra.so"  # run from a checkout
    assert kinds[-1] == "the system library path" and places[-1][1] is None
    assert kinds.index("next to the package") < kinds.index("the checkout's build folder")


def test_a_library_that_is_not_antumbra_is_refused(tmp_path: Path) -> None:
    class FakeFunction:
        def __init__(self, value: int) -> None:
            self.value = value

        def __call__(self) -> int:
            return self.value

    class Fake:
        def __init__(self, version: int) -> None:
            self.antumbra_library_version = FakeFunction(version)

    with pytest.raises(IncompatibleError, match=r"antumbra 1\.0\.0; this binding speaks 0\.1"):
        _library.Library(Fake(1 << 22), "fake.so")  # type: ignore[arg-type]
    with pytest.raises(IncompatibleError, match="lacks antumbra_context_create.*0.1 ABI"):
        _library.Library(Fake(1 << 12), "fake.so")  # type: ignore[arg-type]


@pytest.fixture(scope="module")
def installed(tmp_path_factory: Any) -> Path:
    """The package installed by pip from a copy of bindings/python, offline: no index, no
    build isolation (setuptools comes from the system), no dependencies fetched."""
    root = tmp_path_factory.mktemp("pip")
    source = root / "source"
    shutil.copytree(PACKAGE_ROOT, source, ignore=shutil.ignore_patterns(
        "tests", "build", "*.egg-info", "__pycache__"))
    target = root / "site"
    result = subprocess.run(
        [sys.executable, "-m", "pip", "install", "--no-build-isolation", "--no-index",
         "--no-deps", "--no-cache-dir", "--disable-pip-version-check", "--target", str(target),
         str(source)], capture_output=True, text=True, timeout=240)
    assert result.returncode == 0, result.stdout + result.stderr
    assert (target / "antumbra" / "py.typed").is_file()
    return target


def run_installed(site: Path, *args: str, **env_changes: Any) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "ANTUMBRA_LIBRARY")}
    env["PYTHONPATH"] = str(site)
    for key, value in env_changes.items():
        if value is None:
            env.pop(key, None)
        else:
            env[key] = str(value)
    return subprocess.run([sys.executable, *args], capture_output=True, text=True, env=env,
                          cwd=str(site), timeout=120)


def info_json(result: subprocess.CompletedProcess) -> Dict[str, Any]:
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout)  # type: ignore[no-any-return]


def test_the_installed_package_uses_the_variable(installed: Path) -> None:
    library = artefact("ANTUMBRA_LIBRARY", "libantumbra")
    plugins = artefact("ANTUMBRA_PLUGIN_DIR", "the build's plugins")
    result = run_installed(installed, "-c", "import antumbra, sys; print(antumbra.__file__)")
    assert result.stdout.strip() == str(installed / "antumbra" / "__init__.py")
    info = info_json(run_installed(installed, "-m", "antumbra", "info", "--json",
                                   ANTUMBRA_LIBRARY=library, ANTUMBRA_PLUGIN_PATH=plugins))
    assert Path(info["library"]).resolve() == library.resolve()
    assert sorted(p["name"] for p in info["plugins"]) == sorted(
        p.stem for p in plugin_files())


def test_the_installed_package_finds_a_library_placed_next_to_it(installed: Path) -> None:
    library = artefact("ANTUMBRA_LIBRARY", "libantumbra")
    plugins = artefact("ANTUMBRA_PLUGIN_DIR", "the build's plugins")
    beside = installed / "antumbra" / "libantumbra.so"
    shutil.copy2(library.resolve(), beside)
    try:
        info = info_json(run_installed(installed, "-m", "antumbra", "info", "--json",
                                       ANTUMBRA_PLUGIN_PATH=plugins))
        assert Path(info["library"]) == beside
        assert info["plugins"], "no plugin found"
    finally:
        beside.unlink()


def test_the_installed_package_says_where_it_looked(installed: Path) -> None:
    result = run_installed(installed, "-m", "antumbra", "info", LD_LIBRARY_PATH=None)
    assert result.returncode == 1
    message = result.stderr
    assert "libantumbra was not found" in message
    assert str(installed / "antumbra" / "libantumbra.so") in message
    assert "the system library path" in message and "$ANTUMBRA_LIBRARY" in message
    assert "build folder" not in message  # an installed copy is no checkout
