"""Fixtures of the binding's tests. ctest (bindings/python/CMakeLists.txt) points them at
the build through environment variables; run by hand, set the same ones, e.g.

  ANTUMBRA_LIBRARY=build/lib/libantumbra.so ANTUMBRA_PLUGIN_DIR=build/plugins \\
  ANTUMBRA_TEST_PLUGIN_DIR=build/test-plugins ANTUMBRA_ABI_LAYOUT=build/bin/antumbra-abi-layout \\
  ANTUMBRA_CROSSCHECK_HOST=build/bin/antumbra-python-crosscheck python3 -m pytest bindings/python/tests

A test whose build artefact is missing is skipped, except under ANTUMBRA_TEST_STRICT=1
(ctest), where it fails: a test that cannot run must not pass silently.
"""
from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import Iterator, List

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

import antumbra  # noqa: E402

STRICT = os.environ.get("ANTUMBRA_TEST_STRICT") == "1"
PACKAGE_ROOT = Path(__file__).resolve().parent.parent   # bindings/python
REPO_ROOT = PACKAGE_ROOT.parent.parent


def artefact(variable: str, what: str) -> Path:
    value = os.environ.get(variable)
    if not value or not Path(value).exists():
        message = f"${variable} ({what}) is not set or does not exist; run the tests through ctest"
        if STRICT:
            pytest.fail(message)
        pytest.skip(message)
    return Path(value)


def plugin_files() -> List[Path]:
    """Every technique plugin of the build, whatever has landed (collected at import)."""
    folder = os.environ.get("ANTUMBRA_PLUGIN_DIR")
    if not folder or not Path(folder).is_dir():
        return []
    return sorted(Path(folder).glob("*.so"))


def helper_plugin(name: str) -> Path:
    return artefact("ANTUMBRA_TEST_PLUGIN_DIR", "test plugins") / f"{name}.so"


@pytest.fixture(scope="session")
def gl() -> Iterator["object"]:
    moderngl = pytest.importorskip("moderngl")
    context = moderngl.create_standalone_context(backend="egl", require=450)
    yield context
    context.release()


@pytest.fixture(scope="session")
def raw(gl: object) -> "object":
    from gl_raw import RawGL
    return RawGL()


@pytest.fixture
def ctx(gl: object) -> Iterator[antumbra.Context]:
    artefact("ANTUMBRA_LIBRARY", "libantumbra")
    with antumbra.Context() as context:
        yield context


@pytest.fixture
def probe(ctx: antumbra.Context) -> antumbra.Plugin:
    return ctx.load_plugin(helper_plugin("probe"))
