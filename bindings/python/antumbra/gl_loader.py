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


_u, _i, _p = ctypes.c_uint, ctypes.c_int, ctypes.c_void_p
_up, _ip, _fp = ctypes.POINTER(ctypes.c_uint), ctypes.POINTER(ctypes.c_int), ctypes.POINTER(ctypes.c_float)

# Every GL function the binding itself calls (readback, state queries, the targets helper
# and its depth pass), all core OpenGL 4.5, by name: (restype, argtypes).
GL_SIGNATURES: Dict[str, Tuple[Any, List[Any]]] = {
    "glGetIntegerv": (None, [_u, _ip]),
    "glGetIntegeri_v": (None, [_u, _u, _ip]),
    "glGetBooleanv": (None, [_u, ctypes.POINTER(ctypes.c_ubyte)]),
    "glGetFloatv": (None, [_u, _fp]),
    "glIsEnabled": (ctypes.c_ubyte, [_u]),
    "glEnable": (None, [_u]),
    "glDisable": (None, [_u]),
    "glGetError": (_u, []),
    "glGetTextureLevelParameteriv": (None, [_u, _i, _u, _ip]),
    "glGetTextureImage": (None, [_u, _i, _u, _u, _i, _p]),
    "glIsTexture": (ctypes.c_ubyte, [_u]),
    "glBindBuffer": (None, [_u, _u]),
    "glPixelStorei": (None, [_u, _i]),
    "glCreateTextures": (None, [_u, _i, _up]),
    "glDeleteTextures": (None, [_i, _up]),
    "glTextureStorage2D": (None, [_u, _i, _u, _i, _i]),
    "glTextureParameteri": (None, [_u, _u, _i]),
    "glCreateFramebuffers": (None, [_i, _up]),
    "glDeleteFramebuffers": (None, [_i, _up]),
    "glNamedFramebufferTexture": (None, [_u, _u, _u, _i]),
    "glNamedFramebufferDrawBuffers": (None, [_u, _i, _up]),
    "glCheckNamedFramebufferStatus": (_u, [_u, _u]),
    "glClearNamedFramebufferfi": (None, [_u, _u, _i, ctypes.c_float, _i]),
    "glClearNamedFramebufferfv": (None, [_u, _u, _i, _fp]),
    "glBindFramebuffer": (None, [_u, _u]),
    "glViewport": (None, [_i, _i, _i, _i]),
    "glDepthFunc": (None, [_u]),
    "glDepthMask": (None, [ctypes.c_ubyte]),
    "glColorMask": (None, [ctypes.c_ubyte] * 4),
    "glStencilMask": (None, [_u]),
    "glStencilMaskSeparate": (None, [_u, _u]),
    "glCreateShader": (_u, [_u]),
    "glShaderSource": (None, [_u, _i, ctypes.POINTER(ctypes.c_char_p), _ip]),
    "glCompileShader": (None, [_u]),
    "glGetShaderiv": (None, [_u, _u, _ip]),
    "glGetShaderInfoLog": (None, [_u, _i, _ip, ctypes.c_char_p]),
    "glDeleteShader": (None, [_u]),
    "glCreateProgram": (_u, []),
    "glAttachShader": (None, [_u, _u]),
    "glLinkProgram": (None, [_u]),
    "glGetProgramiv": (None, [_u, _u, _ip]),
    "glGetProgramInfoLog": (None, [_u, _i, _ip, ctypes.c_char_p]),
    "glDeleteProgram": (None, [_u]),
    "glUseProgram": (None, [_u]),
    "glGetUniformLocation": (_i, [_u, ctypes.c_char_p]),
    "glProgramUniformMatrix4fv": (None, [_u, _i, _i, ctypes.c_ubyte, _fp]),
    "glCreateBuffers": (None, [_i, _up]),
    "glDeleteBuffers": (None, [_i, _up]),
    "glNamedBufferData": (None, [_u, ctypes.c_ssize_t, _p, _u]),
    "glCreateVertexArrays": (None, [_i, _up]),
    "glDeleteVertexArrays": (None, [_i, _up]),
    "glBindVertexArray": (None, [_u]),
    "glVertexArrayVertexBuffer": (None, [_u, _u, _u, ctypes.c_ssize_t, _i]),
    "glVertexArrayElementBuffer": (None, [_u, _u]),
    "glEnableVertexArrayAttrib": (None, [_u, _u]),
    "glVertexArrayAttribFormat": (None, [_u, _u, _i, _u, ctypes.c_ubyte, _u]),
    "glVertexArrayAttribBinding": (None, [_u, _u, _u]),
    "glDrawElements": (None, [_u, _i, _u, _p]),
    "glDrawArrays": (None, [_u, _i, _i]),
}


class GLFunctions:
    """The GL functions the binding itself calls (GL_SIGNATURES), loaded through a lookup
    on the current context; `missing` names the ones the context did not give. Each
    function is an attribute of the same name (typed Any: ctypes functions)."""

    def __init__(self, lookup: ProcLookup):
        self.missing: List[str] = []
        for name, (restype, argtypes) in GL_SIGNATURES.items():
            address = lookup(name)
            if not address:
                self.missing.append(name)
                continue
            setattr(self, name, ctypes.CFUNCTYPE(restype, *argtypes)(address))

    def __getattr__(self, name: str) -> Any:
        # Only reached for a function the context did not give (or a typo): say which.
        raise AttributeError(f"the GL context gave no {name}")
