"""Exceptions: one class per antumbra status code, all AntumbraError.

A failing library call raises the class of its status with the library's own message
(antumbra_get_error_message), the status code, its name and the C function that failed.
Where a status has an obvious built-in counterpart the class derives from it too, so
``except ValueError`` catches an out-of-range parameter as Python code expects.
"""
from __future__ import annotations

from typing import Dict, List, Optional, Type

from . import _abi


class AntumbraError(Exception):
    """Base of every error the binding raises."""

    def __init__(self, message: str, status: Optional[int] = None,
                 status_name: Optional[str] = None, function: Optional[str] = None):
        # The library's messages often start with the function's name already.
        named = function if function and not message.startswith(f"{function}:") else None
        super().__init__(": ".join(part for part in (named, status_name, message) if part))
        self.message = message          # the library's message (or the binding's own)
        self.status = status            # the antumbra_status code; None for binding errors
        self.status_name = status_name  # e.g. "ANTUMBRA_ERROR_OUT_OF_RANGE"
        self.function = function        # the C function that failed


class InvalidArgumentError(AntumbraError, ValueError):
    """NULL pointer, NaN/Inf number, bad enum value, non-integer for an integer parameter."""


class StructSizeError(AntumbraError):
    """struct_size not one the library knows (a binding built for another ABI)."""


class OutOfRangeError(AntumbraError, ValueError):
    """A value outside its documented range."""


class InvalidHandleError(AntumbraError):
    """A mesh, instance or light handle not (or no longer) valid."""


class NotFoundError(AntumbraError, LookupError):
    """No plugin, parameter or file of that name."""


class LoadFailedError(AntumbraError, OSError):
    """A plugin could not be opened or has no entry point."""


class IncompatibleError(AntumbraError):
    """Plugin and library (or binding and library) share no interface version."""


class UnsupportedError(AntumbraError):
    """E.g. a light type the technique does not handle, a GL feature the context lacks."""


class MissingTargetError(AntumbraError):
    """A required GL target is 0, of an unusable format, too small, or stencil not granted."""


class GLError(AntumbraError):
    """A GL call failed (shader compile, incomplete framebuffer)."""


class OutOfMemoryError(AntumbraError, MemoryError):
    """The library or the GL ran out of memory."""


class PluginError(AntumbraError):
    """A plugin broke the contract."""


class InvalidStateError(AntumbraError):
    """A call out of order, e.g. objects from another context."""


class ClosedError(AntumbraError, ValueError):
    """An object used after close() (or after its context was closed)."""


class LibraryNotFoundError(AntumbraError, OSError):
    """libantumbra could not be found or loaded; `searched` lists every place tried."""

    def __init__(self, message: str, searched: List[str]):
        super().__init__(message)
        self.searched = searched


_BY_STATUS: Dict[int, Type[AntumbraError]] = {
    _abi.ERROR_INVALID_ARGUMENT: InvalidArgumentError,
    _abi.ERROR_STRUCT_SIZE: StructSizeError,
    _abi.ERROR_OUT_OF_RANGE: OutOfRangeError,
    _abi.ERROR_INVALID_HANDLE: InvalidHandleError,
    _abi.ERROR_NOT_FOUND: NotFoundError,
    _abi.ERROR_LOAD_FAILED: LoadFailedError,
    _abi.ERROR_INCOMPATIBLE: IncompatibleError,
    _abi.ERROR_UNSUPPORTED: UnsupportedError,
    _abi.ERROR_MISSING_TARGET: MissingTargetError,
    _abi.ERROR_GL: GLError,
    _abi.ERROR_OUT_OF_MEMORY: OutOfMemoryError,
    _abi.ERROR_PLUGIN: PluginError,
    _abi.ERROR_INVALID_STATE: InvalidStateError,
}


def error_class(status: int) -> Type[AntumbraError]:
    """The exception class for a status code (AntumbraError for codes this binding does
    not know, e.g. from a newer library)."""
    return _BY_STATUS.get(status, AntumbraError)


def raise_status(status: int, status_name: str, message: str, function: str) -> None:
    raise error_class(status)(message, status=status, status_name=status_name, function=function)
