"""What the objects a Context makes have in common: the context they belong to and, for
those the binding destroys (Scene, Technique), the pointer's lifetime: close() or a
``with`` block destroys it now; garbage collection leaves it to the context's next GL
call (GL may not be current in __del__); closing the context invalidates it."""
from __future__ import annotations

from typing import TYPE_CHECKING, Any, Callable, TypeVar

from .errors import ClosedError

if TYPE_CHECKING:
    from .context import Context

_Self = TypeVar("_Self", bound="OwnedHandle")


class ContextChild:
    """Made by a Context; usable while it is open."""
    _context: "Context"

    @property
    def _antumbra_context(self) -> "Context":
        return self._context

    @property
    def context(self) -> "Context":
        return self._context


class OwnedHandle(ContextChild):
    """A library object this binding destroys. Subclasses name the library's destroy
    function, the null pointer of their type, and what a closed one is called."""
    _lib: Any
    _pointer: Any
    _destroy_function: str      # e.g. "antumbra_scene_destroy"
    _null_pointer: Callable[[], Any]  # e.g. _abi.ScenePtr

    def _closed_message(self) -> str:
        raise NotImplementedError

    @property
    def _as_parameter_(self) -> Any:
        return self._pointer

    @property
    def closed(self) -> bool:
        return not self._pointer

    def _require_open(self) -> None:
        if not self._pointer:
            raise ClosedError(self._closed_message())
        self._context._require_open()

    def close(self) -> None:
        """Destroys it and its GL objects. [gl]"""
        if self._pointer:
            self._context._flush_deferred()
            getattr(self._lib, self._destroy_function)(self._pointer)
            self._invalidate()

    def _invalidate(self) -> None:
        self._pointer = type(self)._null_pointer()

    def __del__(self) -> None:
        # Destroying touches GL, which may not be current here: the context does it at its
        # next GL call instead.
        try:
            if self._pointer and not self._context.closed:
                self._context._defer(getattr(self._lib, self._destroy_function), self._pointer)
        except Exception:
            pass

    def __enter__(self: _Self) -> _Self:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
