"""Where the library gets GL entry points: antumbra_context_desc.get_proc_address.

The library and every plugin load their own GL functions through the host's loader, so
the loader must be the one of the host's GL context. EGL's eglGetProcAddress is the
default (moderngl's standalone and EGL contexts, headless hosts); GLX hosts may pass
"glx", and any other host a callable ``name -> address or None`` (e.g. a windowing
library's get_proc_address) or a ready ctypes function of the C signature.
"""
from __future__ import annotations

import ctypes
from typing import Any, Callable, Dict, List, Optional, Tuple, Union

from . import _abi

# A lookup from a GL function name to its address (0 or None when unknown).
ProcLookup = Callable[[str], Optional[int]]
ProcAddressSource = Union[None, str, ProcLookup, Any]

_EGL_NAMES = ("libEGL.so.1", "libEGL.so", "libEGL.dylib", "libEGL.dll")
_GLX_NAMES = ("libGL.so.1", "libGL.so")


def _open_first(names: Tuple[str, ...], what: str) -> ctypes.CDLL:
    errors = []
    for name in names:
        try:
            return ctypes.CDLL(name)
        except OSError as error:
            errors.append(f"{name}: {error}")
    raise OSError(f"could not load {what} ({'; '.join(errors)})")


_egl_lookup: Optional[ProcLookup] = None


def egl() -> ProcLookup:
    """eglGetProcAddress of the process's libEGL (the same library moderngl uses)."""
    global _egl_lookup
    if _egl_lookup is None:
        lib = _open_first(_EGL_NAMES, "libEGL")
        function = lib.eglGetProcAddress
        function.restype = ctypes.c_void_p
        function.argtypes = [ctypes.c_char_p]

        def lookup(name: str) -> Optional[int]:
            address = function(name.encode("ascii"))
            return int(address) if address else None

        _egl_lookup = lookup
    return _egl_lookup


def glx() -> ProcLookup:
    """glXGetProcAddressARB of libGL, for hosts whose context is a GLX one."""
    lib = _open_first(_GLX_NAMES, "libGL (GLX)")
    function = lib.glXGetProcAddressARB
    function.restype = ctypes.c_void_p
    function.argtypes = [ctypes.c_char_p]

    def lookup(name: str) -> Optional[int]:
        address = function(name.encode("ascii"))
        return int(address) if address else None

    return lookup


def lookup_for(source: ProcAddressSource) -> ProcLookup:
    """A name -> address lookup for "egl" (also None), "glx" or a callable."""
    if source is None or source == "egl":
        return egl()
    if source == "glx":
        return glx()
    if callable(source):
        return source
    raise TypeError(f"get_proc_address must be None, 'egl', 'glx' or a callable, not {source!r}")


def c_callback(source: ProcAddressSource, on_error: Callable[[BaseException], None]) -> Any:
    """The get_proc_address_fn the library calls: `source` itself when it already is one,
    else a trampoline around the lookup. The caller must keep the result alive for as long
    as the library may call it (the binding's Context does)."""
    if isinstance(source, _abi.get_proc_address_fn):
        return source
    lookup = lookup_for(source)

    def trampoline(_user: Any, name: bytes) -> Optional[int]:
        try:
            address = lookup(name.decode("ascii"))
            return int(address) if address else None
        except BaseException as error:  # an exception must not unwind through C
            on_error(error)
            return None

    return _abi.get_proc_address_fn(trampoline)


class GLFunctions:
    """A few GL functions the binding itself calls (readback and state queries), loaded
    through a lookup; `missing` names the ones the context did not give."""

    # The functions, declared for type checkers; each is a ctypes function once loaded.
    glGetIntegerv: Any
    glGetTextureLevelParameteriv: Any
    glGetTextureImage: Any
    glIsTexture: Any
    glBindBuffer: Any
    glPixelStorei: Any

    _SIGNATURES: Dict[str, Tuple[Any, List[Any]]] = {
        "glGetIntegerv": (None, [ctypes.c_uint, ctypes.POINTER(ctypes.c_int)]),
        "glGetTextureLevelParameteriv": (None, [ctypes.c_uint, ctypes.c_int, ctypes.c_uint,
                                                ctypes.POINTER(ctypes.c_int)]),
        "glGetTextureImage": (None, [ctypes.c_uint, ctypes.c_int, ctypes.c_uint, ctypes.c_uint,
                                     ctypes.c_int, ctypes.c_void_p]),
        "glIsTexture": (ctypes.c_ubyte, [ctypes.c_uint]),
        "glBindBuffer": (None, [ctypes.c_uint, ctypes.c_uint]),
        "glPixelStorei": (None, [ctypes.c_uint, ctypes.c_int]),
    }

    def __init__(self, lookup: ProcLookup):
        self.missing: List[str] = []
        for name, (restype, argtypes) in self._SIGNATURES.items():
            address = lookup(name)
            if not address:
                self.missing.append(name)
                continue
            setattr(self, name, ctypes.CFUNCTYPE(restype, *argtypes)(address))
