"""GL objects by name: what the binding accepts wherever the ABI takes a GL name.

A GL name is an ``int`` or any object with an integer ``glo`` attribute (moderngl's
textures, renderbuffers, buffers and framebuffers; the binding's own Targets). Anything
else is refused with a TypeError naming the field, also by a type checker (GLName is a
Protocol, not Any).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, Union, runtime_checkable

from . import _abi


@runtime_checkable
class HasGLO(Protocol):
    """An object that wraps a GL object: moderngl's Texture, Renderbuffer, Buffer..."""

    @property
    def glo(self) -> int: ...


GLName = Union[int, HasGLO]


def gl_name(obj: object, what: str = "GL object") -> int:
    """The GL name of an int or of an object with a ``glo`` attribute; 0 for None.
    `what` names the field in the TypeError (e.g. "Frame.depth_texture")."""
    if obj is None:
        return 0
    if isinstance(obj, bool):
        raise TypeError(f"{what} must be a GL name (int) or an object with .glo, not a bool")
    if isinstance(obj, int):
        if obj < 0 or obj > 0xFFFFFFFF:
            raise ValueError(f"{what} must be a GL name in 0 .. 2**32 - 1, not {obj}")
        return obj
    glo = getattr(obj, "glo", None)
    if isinstance(glo, int) and not isinstance(glo, bool):
        return gl_name(glo, what)
    raise TypeError(f"{what} must be a GL name (int) or an object with .glo "
                    f"(e.g. a moderngl texture), not {type(obj).__name__}")


@dataclass(frozen=True)
class GLImage:
    """A GL image by name and target: a 2D texture (the default) or a renderbuffer."""
    name: int
    target: int = _abi.GL_TEXTURE_2D

    @classmethod
    def renderbuffer(cls, name: GLName) -> "GLImage":
        return cls(gl_name(name, "renderbuffer"), _abi.GL_RENDERBUFFER)


def gl_image(obj: Union[GLName, GLImage, None], what: str) -> GLImage:
    """A GLImage of a GLImage, a name, or a wrapper; moderngl renderbuffers keep their
    target (they are the one kind of wrapper that is not a texture)."""
    if isinstance(obj, GLImage):
        return obj
    if type(obj).__name__ == "Renderbuffer" and hasattr(obj, "glo"):
        return GLImage(gl_name(obj, what), _abi.GL_RENDERBUFFER)
    return GLImage(gl_name(obj, what))
