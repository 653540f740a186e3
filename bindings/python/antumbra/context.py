"""The antumbra context: made on the caller's current GL context, it loads plugins and
makes scenes and techniques, and owns the callbacks the library calls."""
from __future__ import annotations

import ctypes
import logging
import warnings
import weakref
from pathlib import Path
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import _abi, gl_loader
from ._library import library
from .enums import LogLevel
from .errors import AntumbraError, ClosedError, GLError, NotFoundError
from .gl_names import GLName, gl_name
from .plugin import Plugin
from .scene import Scene
from .technique import STENCIL_WARNING_MARK, Technique
from .planner import Planner

LogCallback = Callable[[LogLevel, str], None]
LOG_MESSAGES_KEPT = 1000
_logger = logging.getLogger("antumbra")
_PY_LEVELS = {LogLevel.DEBUG: logging.DEBUG, LogLevel.INFO: logging.INFO,
              LogLevel.WARNING: logging.WARNING, LogLevel.ERROR: logging.ERROR}

_GL_TEXTURE_WIDTH, _GL_TEXTURE_HEIGHT = 0x1000, 0x1001
_GL_RED, _GL_DEPTH_COMPONENT, _GL_FLOAT = 0x1903, 0x1902, 0x1406
_GL_PIXEL_PACK_BUFFER, _GL_PIXEL_PACK_BUFFER_BINDING = 0x88EB, 0x88ED
# swap bytes, row length, skip rows, skip pixels, alignment
_GL_PACK_STATE = (0x0D00, 0x0D02, 0x0D03, 0x0D04, 0x0D05)
_PACK_DEFAULTS = (0, 0, 0, 0, 4)


class Context:
    """An antumbra context on the GL context current on this thread. [gl]

    get_proc_address: where the library loads GL from: None or "egl" (eglGetProcAddress,
        right for moderngl's EGL contexts), "glx", a callable ``name -> address or None``,
        or a ctypes function of the C type antumbra_get_proc_address_fn.
    log: optional ``callback(level, message)``, called with every message the library
        logs. Without one, messages go to the Python logger "antumbra", except those of a
        failing call, which is raised as the exception instead (each error is printed
        once), and the stencil-budget warning, which is a StencilBitsWarning. Every message is also kept in ``log_messages`` (a list, the last
        LOG_MESSAGES_KEPT).
    capture_gl_debug: route the library's KHR_debug messages to the log (debug contexts).

    The binding keeps both callbacks alive as long as the context. Use ``with`` or
    close(); closing destroys every scene and technique made from it (GL must be current).
    """

    def __init__(self, get_proc_address: gl_loader.ProcAddressSource = None, *,
                 log: Optional[LogCallback] = None, capture_gl_debug: bool = False):
        self._library = library()
        self._lib = self._library.cdll
        self._pointer = _abi.ContextPtr()
        self._callback_errors: List[BaseException] = []
        self._deferred: List[Tuple[Callable[[Any], None], Any]] = []
        self._children: "weakref.WeakSet[Any]" = weakref.WeakSet()
        self._plugins: Dict[Optional[int], Plugin] = {}
        self._gl: Optional[gl_loader.GLFunctions] = None
        self._depth_pass: Any = None  # targets._DepthPass, made by Targets.render_depth
        self.log_messages: List[Tuple[LogLevel, str]] = []
        self._held: List[Tuple[LogLevel, str]] = []  # warnings and errors of the call in progress
        self._stencil_warnings: List[str] = []  # for Technique.render to warn with
        self._user_log = log
        # The library keeps both function pointers: so must we, for the context's lifetime.
        self._lookup = (None if isinstance(get_proc_address, _abi.get_proc_address_fn)
                        else gl_loader.lookup_for(get_proc_address))
        self._get_proc_address = gl_loader.c_callback(get_proc_address,
                                                      self._callback_errors.append)
        self._log_callback = _abi.log_fn(self._on_log)
        desc = _abi.new(_abi.antumbra_context_desc)
        desc.flags = _abi.CONTEXT_CAPTURE_GL_DEBUG if capture_gl_debug else 0
        desc.get_proc_address = self._get_proc_address
        desc.log = self._log_callback
        pointer = _abi.ContextPtr()
        try:
            self._call_with_callbacks(self._lib.antumbra_context_create, ctypes.byref(desc),
                                      ctypes.byref(pointer))
        except AntumbraError as error:
            self._settle_log(error.message)
            raise
        self._settle_log(None)
        self._pointer = pointer

    # -- plumbing --------------------------------------------------------------------
    @property
    def _as_parameter_(self) -> Any:
        return self._pointer

    @property
    def closed(self) -> bool:
        return not self._pointer

    def _require_open(self) -> None:
        if not self._pointer:
            raise ClosedError("the antumbra context is closed")

    def _on_log(self, _user: Any, level: int, message: bytes) -> None:
        try:
            text = message.decode("utf-8", "replace") if message else ""
            lvl = LogLevel(level) if level in LogLevel._value2member_map_ else LogLevel.ERROR
            self.log_messages.append((lvl, text))
            if len(self.log_messages) > LOG_MESSAGES_KEPT + LOG_MESSAGES_KEPT // 4:
                del self.log_messages[:-LOG_MESSAGES_KEPT]
            if self._user_log is not None:
                self._user_log(lvl, text)
                if STENCIL_WARNING_MARK in text:
                    self._stencil_warnings.append(text)
            elif STENCIL_WARNING_MARK in text:
                self._stencil_warnings.append(text)  # a Python warning, not also a log line
            elif lvl >= LogLevel.WARNING:
                # Held until the call returns: logged if it succeeds; if it fails, the
                # exception says what went wrong and these stay in log_messages only.
                self._held.append((lvl, text))
            else:
                _logger.log(_PY_LEVELS[lvl], "%s", text)
        except BaseException as error:  # must not unwind through C
            self._callback_errors.append(error)
            warnings.warn(f"exception in the antumbra log callback: {error!r}", RuntimeWarning)

    def _settle_log(self, failure: Optional[str]) -> None:
        """Called after every library call (by the function table's errcheck): the warnings
        and errors it logged go to the logger when it succeeded; when it failed, the
        exception the caller raises says what was wrong, and they are not printed again."""
        held, self._held = self._held, []
        if failure is None:
            for lvl, text in held:
                _logger.log(_PY_LEVELS[lvl], "%s", text)

    def _take_stencil_warnings(self) -> List[str]:
        taken, self._stencil_warnings = self._stencil_warnings, []
        return taken

    def _call_with_callbacks(self, function: Any, *args: Any) -> Any:
        """Calls a library function that calls get_proc_address; an exception the lookup
        raised becomes the cause of the library's error."""
        del self._callback_errors[:]
        try:
            return function(*args)
        except AntumbraError as error:
            if self._callback_errors:
                raise error from self._callback_errors[0]
            raise

    def _adopt(self, child: Any) -> None:
        self._children.add(child)

    def _defer(self, destroy: Callable[[Any], None], pointer: Any) -> None:
        self._deferred.append((destroy, pointer))

    def _flush_deferred(self) -> None:
        """Destroys what was garbage-collected since the last GL call (GL is current now)."""
        while self._deferred:
            destroy, pointer = self._deferred.pop()
            destroy(pointer)

    def close(self) -> None:
        """Destroys the context and everything made from it, unloading the plugins. [gl]"""
        if not self._pointer:
            return
        self._deferred.clear()  # the context's destroy takes these with it
        if self._depth_pass is not None:
            self._depth_pass.release()
            self._depth_pass = None
        for child in list(self._children):
            child._invalidate()
        self._lib.antumbra_context_destroy(self._pointer)
        self._pointer = _abi.ContextPtr()
        self._plugins.clear()
        self._settle_log(None)

    def __enter__(self) -> "Context":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- the library -----------------------------------------------------------------
    @property
    def library_path(self) -> str:
        return self._library.path

    @property
    def library_version(self) -> Tuple[int, int, int]:
        v = self._library.version
        return (v >> 22, (v >> 12) & 0x3FF, v & 0xFFF)

    # -- plugins ---------------------------------------------------------------------
    def _plugin_object(self, pointer: Any) -> Plugin:
        address = ctypes.cast(pointer, ctypes.c_void_p).value
        plugin = self._plugins.get(address)
        if plugin is None:
            plugin = self._plugins[address] = Plugin(self, pointer)
        return plugin

    def load_plugin(self, path: Union[str, Path]) -> Plugin:
        """Loads one plugin file (NotFoundError, LoadFailedError, IncompatibleError...). [no-gl]"""
        self._require_open()
        pointer = _abi.PluginPtr()
        self._lib.antumbra_plugin_load(self, str(path).encode(), ctypes.byref(pointer))
        return self._plugin_object(pointer)

    def scan_plugins(self, folder: Optional[Union[str, Path]] = None) -> List[Plugin]:
        """Loads every plugin in `folder`; None = $ANTUMBRA_PLUGIN_PATH, else the library's
        default folder. Files that fail are skipped and logged. Returns all loaded plugins."""
        self._require_open()
        if folder is not None and not Path(folder).is_dir():
            raise NotFoundError(f"plugin folder '{folder}' does not exist")
        count = ctypes.c_uint32()
        self._lib.antumbra_plugin_scan(self, None if folder is None else str(folder).encode(),
                                       ctypes.byref(count))
        return self.plugins

    @property
    def plugins(self) -> List[Plugin]:
        """Every loaded plugin, in load order."""
        self._require_open()
        count = self._lib.antumbra_plugin_count(self)
        return [self._plugin_object(self._lib.antumbra_plugin_get(self, i)) for i in range(count)]

    def plugin(self, name: str) -> Plugin:
        """The loaded plugin whose technique is `name` (NotFoundError if none)."""
        self._require_open()
        if self._lib.antumbra_plugin_count(self) == 0:
            raise NotFoundError(f"no plugin named '{name}': no plugins loaded: call "
                                f"Context.scan_plugins() (or load_plugin(path)) first")
        pointer = _abi.PluginPtr()
        self._lib.antumbra_plugin_find(self, name.encode("utf-8"), ctypes.byref(pointer))
        return self._plugin_object(pointer)

    # -- scenes and techniques -------------------------------------------------------
    def create_scene(self) -> Scene:
        """An empty scene. [gl]"""
        self._require_open()
        return Scene(self)

    def create_technique(self, plugin: Union[Plugin, str]) -> Technique:
        """An instance of a plugin's technique (by Plugin or technique name), every
        parameter at its default. [gl]"""
        self._require_open()
        if isinstance(plugin, str):
            plugin = self.plugin(plugin)
        elif plugin.context is not self:
            raise ValueError("the plugin was loaded by another antumbra context")
        return Technique(self, plugin)

    def create_planner(self, calibration: Optional[Union[str, Path]] = None) -> Planner:
        """A planner over the loaded plugins, with the cost/accuracy model of a calibration
        file (None: $ANTUMBRA_CALIBRATION, else the documented defaults). [no-gl]"""
        self._require_open()
        return Planner(self, calibration)

    # -- reading results back --------------------------------------------------------
    def read_red(self, texture: GLName,
                 viewport: Optional[Sequence[int]] = None) -> npt.NDArray[np.float32]:
        """Level 0 of a 2D texture's red channel as float32, shape (height, width), row 0
        at the bottom as GL stores it (np.flipud for an image); `viewport` (x, y, w, h)
        crops. Works for any colour format (glGetTextureImage converts). [gl] The GL pack
        state it needs is set and restored."""
        return self._read_level0(texture, _GL_RED, viewport)

    def read_depth(self, texture: GLName,
                   viewport: Optional[Sequence[int]] = None) -> npt.NDArray[np.float32]:
        """Level 0 of a depth (or depth-stencil) texture's depth in 0..1, as read_red."""
        return self._read_level0(texture, _GL_DEPTH_COMPONENT, viewport)

    def _read_level0(self, texture: GLName, gl_format: int,
                     viewport: Optional[Sequence[int]]) -> npt.NDArray[np.float32]:
        self._require_open()
        gl = self._gl_functions()
        name = gl_name(texture, "texture")
        if not gl.glIsTexture(name):
            raise GLError(f"{name} is not a texture name of the current GL context")
        size = [ctypes.c_int(), ctypes.c_int()]
        gl.glGetTextureLevelParameteriv(name, 0, _GL_TEXTURE_WIDTH, ctypes.byref(size[0]))
        gl.glGetTextureLevelParameteriv(name, 0, _GL_TEXTURE_HEIGHT, ctypes.byref(size[1]))
        width, height = size[0].value, size[1].value
        pixels = np.zeros((height, width), dtype=np.float32)
        saved = [ctypes.c_int() for _ in range(len(_GL_PACK_STATE) + 1)]
        gl.glGetIntegerv(_GL_PIXEL_PACK_BUFFER_BINDING, ctypes.byref(saved[0]))
        for value, pname in zip(saved[1:], _GL_PACK_STATE):
            gl.glGetIntegerv(pname, ctypes.byref(value))
        try:
            gl.glBindBuffer(_GL_PIXEL_PACK_BUFFER, 0)
            for pname, default in zip(_GL_PACK_STATE, _PACK_DEFAULTS):
                gl.glPixelStorei(pname, default)
            gl.glGetTextureImage(name, 0, gl_format, _GL_FLOAT, pixels.nbytes, pixels.ctypes.data)
        finally:
            gl.glBindBuffer(_GL_PIXEL_PACK_BUFFER, saved[0].value)
            for pname, value in zip(_GL_PACK_STATE, saved[1:]):
                gl.glPixelStorei(pname, value.value)
        if viewport is not None:
            x, y, w, h = (int(v) for v in viewport)
            pixels = pixels[y:y + h, x:x + w].copy()
        return pixels

    def _gl_functions(self) -> gl_loader.GLFunctions:
        if self._gl is None:
            if self._lookup is None:
                raise AntumbraError("read_red and Targets need a get_proc_address given as "
                                    "'egl', 'glx' or a Python callable")
            functions = gl_loader.GLFunctions(self._lookup)
            if functions.missing:
                raise AntumbraError(f"the GL context lacks {', '.join(functions.missing)}")
            self._gl = functions
        return self._gl

    def __repr__(self) -> str:
        state = "closed" if self.closed else f"{len(self._plugins)} plugin(s) seen"
        return f"<antumbra.Context on {self._library.path} ({state})>"


def library_path() -> str:
    """Where the loaded libantumbra is (loading it if needed)."""
    return library().path


def default_plugin_folder() -> str:
    raw = library().cdll.antumbra_default_plugin_folder()
    return str(raw.decode()) if raw else ""


def status_name(status: int) -> str:
    return str(library().cdll.antumbra_status_name(status).decode())
