"""A headless OpenGL 4.5 core context on EGL's surfaceless platform, for scripts with no
GL context of their own (``python -m antumbra info``). Hosts with a context (moderngl,
a window) do not need this."""
from __future__ import annotations

import ctypes
from typing import Any, Optional

from .errors import AntumbraError

_EGL_PLATFORM_SURFACELESS_MESA = 0x31DD
_EGL_CONTEXT_MAJOR_VERSION = 0x3098
_EGL_CONTEXT_MINOR_VERSION = 0x30FB
_EGL_CONTEXT_OPENGL_PROFILE_MASK = 0x30FD
_EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT = 0x1
_EGL_CONTEXT_OPENGL_DEBUG = 0x31B0
_EGL_OPENGL_API = 0x30A2
_EGL_NONE = 0x3038


class HeadlessContext:
    """Creates the context and makes it current on this thread; close() releases it."""

    def __init__(self, major: int = 4, minor: int = 5, debug: bool = False):
        egl = ctypes.CDLL("libEGL.so.1")
        self._egl = egl
        egl.eglGetProcAddress.restype = ctypes.c_void_p
        egl.eglGetProcAddress.argtypes = [ctypes.c_char_p]
        egl.eglGetError.restype = ctypes.c_int
        egl.eglInitialize.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p]
        egl.eglBindAPI.argtypes = [ctypes.c_uint]
        egl.eglCreateContext.restype = ctypes.c_void_p
        egl.eglCreateContext.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p,
                                         ctypes.POINTER(ctypes.c_int)]
        egl.eglMakeCurrent.argtypes = [ctypes.c_void_p] * 4
        egl.eglDestroyContext.argtypes = [ctypes.c_void_p, ctypes.c_void_p]
        address = egl.eglGetProcAddress(b"eglGetPlatformDisplayEXT")
        if not address:
            raise AntumbraError("EGL lacks eglGetPlatformDisplayEXT (EGL_EXT_platform_base)")
        get_display = ctypes.CFUNCTYPE(ctypes.c_void_p, ctypes.c_uint, ctypes.c_void_p,
                                       ctypes.c_void_p)(address)
        display = get_display(_EGL_PLATFORM_SURFACELESS_MESA, None, None)
        if not display or not egl.eglInitialize(display, None, None):
            raise AntumbraError(self._error("eglInitialize(surfaceless display)"))
        if not egl.eglBindAPI(_EGL_OPENGL_API):
            raise AntumbraError(self._error("eglBindAPI(EGL_OPENGL_API)"))
        attribs = (ctypes.c_int * 9)(
            _EGL_CONTEXT_MAJOR_VERSION, major, _EGL_CONTEXT_MINOR_VERSION, minor,
            _EGL_CONTEXT_OPENGL_PROFILE_MASK, _EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
            _EGL_CONTEXT_OPENGL_DEBUG, 1 if debug else 0, _EGL_NONE)
        context = egl.eglCreateContext(display, None, None, attribs)
        if not context:
            raise AntumbraError(self._error(f"eglCreateContext(OpenGL {major}.{minor} core)"))
        self._display: Optional[Any] = display
        self._context: Optional[Any] = context
        self.make_current()

    def _error(self, what: str) -> str:
        return f"{what} failed (EGL error 0x{self._egl.eglGetError():04X})"

    def make_current(self) -> None:
        if not self._egl.eglMakeCurrent(self._display, None, None, self._context):
            raise AntumbraError(self._error("eglMakeCurrent(surfaceless)"))

    def close(self) -> None:
        # The display is shared by everything in the process that uses it (moderngl
        # too): release and destroy only our context, never eglTerminate.
        if self._context:
            self._egl.eglMakeCurrent(self._display, None, None, None)
            self._egl.eglDestroyContext(self._display, self._context)
            self._context = None

    def __enter__(self) -> "HeadlessContext":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
