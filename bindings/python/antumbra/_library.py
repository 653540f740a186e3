"""Finding and loading libantumbra.

The search, first hit wins:
  1. the ANTUMBRA_LIBRARY environment variable (a file, or a folder holding the library);
     when it is set, nothing else is tried: an explicit choice that fails is an error;
  2. the wheel's own copy, antumbra/_native/lib (the root pyproject.toml's wheel, whose
     library finds the plugins beside it, in _native/lib/antumbra/plugins);
  3. next to this package (a copy placed in the installed package's folder);
  4. the build folder of the checkout this package sits in (<repo>/build/lib);
  5. the system's library search path (an installed libantumbra).
A failure raises LibraryNotFoundError naming every place looked at and why it was refused.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import os
import sys
from pathlib import Path
from typing import List, Optional, Tuple

from . import _abi
from .errors import IncompatibleError, LibraryNotFoundError, raise_status

ENV_VAR = "ANTUMBRA_LIBRARY"
PACKAGE_DIR = Path(__file__).resolve().parent

if sys.platform == "win32":
    _FILE_NAMES = ("antumbra.dll",)
elif sys.platform == "darwin":
    _FILE_NAMES = ("libantumbra.dylib", "libantumbra.0.dylib")
else:
    _FILE_NAMES = ("libantumbra.so", "libantumbra.so.0")


def _checkout_root() -> Optional[Path]:
    """The repository root when this package is the source in bindings/python/antumbra."""
    root = PACKAGE_DIR.parent.parent.parent
    if (root / "include" / "antumbra" / "antumbra.h").is_file():
        return root
    return None


def candidates() -> List[Tuple[str, Optional[Path]]]:
    """(description, path) of every place searched, in order; path None for the system
    search (ctypes.util.find_library)."""
    override = os.environ.get(ENV_VAR)
    if override:
        path = Path(override)
        if path.is_dir():
            return [(f"${ENV_VAR} folder", path / name) for name in _FILE_NAMES]
        return [(f"${ENV_VAR}", path)]
    places: List[Tuple[str, Optional[Path]]] = [
        ("the wheel's native folder", PACKAGE_DIR / "_native" / "lib" / name)
        for name in _FILE_NAMES]
    places += [("next to the package", PACKAGE_DIR / name) for name in _FILE_NAMES]
    root = _checkout_root()
    if root is not None:
        places += [("the checkout's build folder", root / "build" / "lib" / name)
                   for name in _FILE_NAMES]
    places.append(("the system library path", None))
    return places


class Library:
    """The loaded shared library with every function of the table declared."""

    def __init__(self, cdll: ctypes.CDLL, path: str):
        self.cdll = cdll
        self.path = path
        self.version = _check_version(cdll, path)
        try:
            _abi.bind(cdll, raise_status)
        except _abi.MissingSymbolError as missing:
            raise IncompatibleError(
                f"{path} (library version {_version_text(self.version)}) lacks "
                f"{missing}: this binding needs the antumbra {_abi.ABI_MAJOR}."
                f"{_abi.ABI_MIN_MINOR} ABI or a newer minor version") from None


def _version_text(version: int) -> str:
    return f"{version >> 22}.{(version >> 12) & 0x3FF}.{version & 0xFFF}"


def _check_version(cdll: ctypes.CDLL, path: str) -> int:
    try:
        version_fn = cdll.antumbra_library_version
    except AttributeError:
        raise IncompatibleError(f"{path} has no antumbra_library_version: "
                                "not an antumbra library") from None
    version_fn.restype = ctypes.c_uint32
    version_fn.argtypes = []
    version = int(version_fn())
    major, minor = version >> 22, (version >> 12) & 0x3FF
    if major != _abi.ABI_MAJOR or minor < _abi.ABI_MIN_MINOR:
        raise IncompatibleError(
            f"{path} is antumbra {_version_text(version)}; this binding speaks "
            f"{_abi.ABI_MAJOR}.{_abi.ABI_MIN_MINOR} up to the next major version")
    return version


def find_and_load() -> Library:
    searched: List[str] = []
    if not os.environ.get(ENV_VAR):
        searched.append(f"${ENV_VAR}: not set")
    for where, path in candidates():
        if path is None:
            name = ctypes.util.find_library("antumbra")
            if name is None:
                searched.append(f"{where}: no libantumbra found by ctypes.util.find_library")
                continue
            target = name
        else:
            if not path.is_file():
                searched.append(f"{where}: {path} (no such file)")
                continue
            target = str(path)
        try:
            cdll = ctypes.CDLL(target)
        except OSError as error:
            searched.append(f"{where}: {target} (could not be loaded: {error})")
            continue
        return Library(cdll, target)
    lines = "\n  ".join(searched)
    raise LibraryNotFoundError(
        f"libantumbra was not found. Looked in:\n  {lines}\n"
        f"Build it (make, or cmake --build build) or set ${ENV_VAR} to the library file.",
        searched)


_loaded: Optional[Library] = None


def library() -> Library:
    """The process-wide library, loaded at first use."""
    global _loaded
    if _loaded is None:
        _loaded = find_and_load()
    return _loaded
