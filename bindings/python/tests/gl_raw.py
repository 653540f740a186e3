"""The few raw GL calls the tests make beside moderngl (which has no depth-stencil
textures in 5.7 and no glGet): loaded with ctypes through eglGetProcAddress."""
from __future__ import annotations

import ctypes
from ctypes import POINTER, c_float, c_int, c_ubyte, c_uint, c_void_p
from typing import Any, Dict, List, Tuple

from antumbra import gl_loader

GL_TEXTURE_2D = 0x0DE1
GL_TEXTURE0 = 0x84C0
GL_DEPTH24_STENCIL8 = 0x88F0
GL_DEPTH_STENCIL = 0x84F9
GL_UNSIGNED_INT_24_8 = 0x84FA
GL_DEPTH_STENCIL_ATTACHMENT = 0x821A
GL_COLOR_ATTACHMENT0 = 0x8CE0
GL_FRAMEBUFFER = 0x8D40
GL_FRAMEBUFFER_COMPLETE = 0x8CD5
GL_STENCIL = 0x1802
GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER = 0x2801, 0x2800
GL_NEAREST = 0x2600
GL_RED, GL_FLOAT = 0x1903, 0x1406
GL_ACTIVE_TEXTURE = 0x84E0
GL_TEXTURE_BINDING_2D = 0x8069
GL_SAMPLER_BINDING = 0x8919
GL_PIXEL_PACK_BUFFER = 0x88EB

_SIGNATURES: Dict[str, Tuple[Any, List[Any]]] = {
    "glCreateTextures": (None, [c_uint, c_int, POINTER(c_uint)]),
    "glDeleteTextures": (None, [c_int, POINTER(c_uint)]),
    "glTextureStorage2D": (None, [c_uint, c_int, c_uint, c_int, c_int]),
    "glTextureParameteri": (None, [c_uint, c_uint, c_int]),
    "glCreateFramebuffers": (None, [c_int, POINTER(c_uint)]),
    "glDeleteFramebuffers": (None, [c_int, POINTER(c_uint)]),
    "glNamedFramebufferTexture": (None, [c_uint, c_uint, c_uint, c_int]),
    "glCheckNamedFramebufferStatus": (c_uint, [c_uint, c_uint]),
    "glClearNamedFramebufferfi": (None, [c_uint, c_uint, c_int, c_float, c_int]),
    "glGetTextureImage": (None, [c_uint, c_int, c_uint, c_uint, c_int, c_void_p]),
    "glGetIntegerv": (None, [c_uint, POINTER(c_int)]),
    "glGetFloatv": (None, [c_uint, POINTER(c_float)]),
    "glIsEnabled": (c_ubyte, [c_uint]),
    "glActiveTexture": (None, [c_uint]),
    "glBindTexture": (None, [c_uint, c_uint]),
    "glBindBuffer": (None, [c_uint, c_uint]),
    "glPixelStorei": (None, [c_uint, c_int]),
    "glFinish": (None, []),
    "glGetError": (c_uint, []),
}


class RawGL:
    def __init__(self) -> None:
        lookup = gl_loader.egl()
        for name, (restype, argtypes) in _SIGNATURES.items():
            address = lookup(name)
            assert address, f"no {name}"
            setattr(self, name[2:], ctypes.CFUNCTYPE(restype, *argtypes)(address))

    def __getattr__(self, name: str) -> Any:  # for type checkers: the GL functions set above
        raise AttributeError(name)

    def integers(self, pname: int, count: int = 1) -> Tuple[int, ...]:
        values = (c_int * max(count, 4))()
        self.GetIntegerv(pname, values)
        return tuple(values[:count])

    def floats(self, pname: int, count: int = 1) -> Tuple[float, ...]:
        values = (c_float * max(count, 4))()
        self.GetFloatv(pname, values)
        return tuple(values[:count])

    def depth_stencil_texture(self, width: int, height: int) -> int:
        name = c_uint()
        self.CreateTextures(GL_TEXTURE_2D, 1, ctypes.byref(name))
        self.TextureStorage2D(name.value, 1, GL_DEPTH24_STENCIL8, width, height)
        self.TextureParameteri(name.value, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
        self.TextureParameteri(name.value, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
        return name.value

    def delete_texture(self, name: int) -> None:
        self.DeleteTextures(1, ctypes.byref(c_uint(name)))

    def framebuffer(self, colors: List[int], depth_stencil: int) -> int:
        name = c_uint()
        self.CreateFramebuffers(1, ctypes.byref(name))
        for i, color in enumerate(colors):
            self.NamedFramebufferTexture(name.value, GL_COLOR_ATTACHMENT0 + i, color, 0)
        self.NamedFramebufferTexture(name.value, GL_DEPTH_STENCIL_ATTACHMENT, depth_stencil, 0)
        status = self.CheckNamedFramebufferStatus(name.value, GL_FRAMEBUFFER)
        assert status == GL_FRAMEBUFFER_COMPLETE, hex(status)
        return name.value

    def delete_framebuffer(self, name: int) -> None:
        self.DeleteFramebuffers(1, ctypes.byref(c_uint(name)))

    def read_depth_stencil(self, texture: int, width: int, height: int) -> bytes:
        """The packed 24_8 words of a D24S8 texture, bottom row first."""
        out = (ctypes.c_uint32 * (width * height))()
        self.BindBuffer(GL_PIXEL_PACK_BUFFER, 0)
        self.GetTextureImage(texture, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8,
                             ctypes.sizeof(out), out)
        return bytes(out)


# The GL state a moderngl host relies on between its own calls: bindings, enables and
# the fixed-function values moderngl sets once and then assumes.
_INTEGER_STATE = {
    "GL_DRAW_FRAMEBUFFER_BINDING": (0x8CA6, 1), "GL_READ_FRAMEBUFFER_BINDING": (0x8CAA, 1),
    "GL_RENDERBUFFER_BINDING": (0x8CA7, 1), "GL_CURRENT_PROGRAM": (0x8B8D, 1),
    "GL_VERTEX_ARRAY_BINDING": (0x85B5, 1), "GL_ARRAY_BUFFER_BINDING": (0x8894, 1),
    "GL_ELEMENT_ARRAY_BUFFER_BINDING": (0x8895, 1), "GL_UNIFORM_BUFFER_BINDING": (0x8A28, 1),
    "GL_SHADER_STORAGE_BUFFER_BINDING": (0x90D3, 1), "GL_PIXEL_PACK_BUFFER_BINDING": (0x88ED, 1),
    "GL_PIXEL_UNPACK_BUFFER_BINDING": (0x88EF, 1), "GL_ACTIVE_TEXTURE": (0x84E0, 1),
    "GL_VIEWPORT": (0x0BA2, 4), "GL_SCISSOR_BOX": (0x0C10, 4), "GL_DEPTH_FUNC": (0x0B74, 1),
    "GL_DEPTH_WRITEMASK": (0x0B72, 1), "GL_COLOR_WRITEMASK": (0x0C23, 4),
    "GL_STENCIL_WRITEMASK": (0x0B98, 1), "GL_STENCIL_FUNC": (0x0B92, 1),
    "GL_STENCIL_REF": (0x0B97, 1), "GL_STENCIL_VALUE_MASK": (0x0B93, 1),
    "GL_STENCIL_FAIL": (0x0B94, 1), "GL_STENCIL_PASS_DEPTH_FAIL": (0x0B95, 1),
    "GL_STENCIL_PASS_DEPTH_PASS": (0x0B96, 1), "GL_BLEND_SRC_RGB": (0x80C9, 1),
    "GL_BLEND_DST_RGB": (0x80C8, 1), "GL_BLEND_SRC_ALPHA": (0x80CB, 1),
    "GL_BLEND_DST_ALPHA": (0x80CA, 1), "GL_BLEND_EQUATION_RGB": (0x8009, 1),
    "GL_CULL_FACE_MODE": (0x0B45, 1), "GL_FRONT_FACE": (0x0B46, 1), "GL_POLYGON_MODE": (0x0B40, 2),
    "GL_UNPACK_ALIGNMENT": (0x0CF5, 1), "GL_PACK_ALIGNMENT": (0x0D05, 1),
    "GL_CLIP_ORIGIN": (0x935C, 1), "GL_CLIP_DEPTH_MODE": (0x935D, 1),
    "GL_DRAW_BUFFER0": (0x8825, 1), "GL_READ_BUFFER": (0x0C02, 1),
}
_FLOAT_STATE = {
    "GL_COLOR_CLEAR_VALUE": (0x0C22, 4), "GL_DEPTH_CLEAR_VALUE": (0x0B73, 1),
    "GL_BLEND_COLOR": (0x8005, 4), "GL_POLYGON_OFFSET_FACTOR": (0x8038, 1),
    "GL_POLYGON_OFFSET_UNITS": (0x2A00, 1), "GL_DEPTH_RANGE": (0x0B70, 2), "GL_LINE_WIDTH": (0x0B21, 1),
}
_ENABLES = {
    "GL_DEPTH_TEST": 0x0B71, "GL_STENCIL_TEST": 0x0B90, "GL_BLEND": 0x0BE2,
    "GL_CULL_FACE": 0x0B44, "GL_SCISSOR_TEST": 0x0C11, "GL_POLYGON_OFFSET_FILL": 0x8037,
    "GL_DEPTH_CLAMP": 0x864F, "GL_FRAMEBUFFER_SRGB": 0x8DB9, "GL_RASTERIZER_DISCARD": 0x8C89,
    "GL_PROGRAM_POINT_SIZE": 0x8642, "GL_MULTISAMPLE": 0x809D, "GL_PRIMITIVE_RESTART": 0x8F9D,
    "GL_SAMPLE_ALPHA_TO_COVERAGE": 0x809E, "GL_COLOR_LOGIC_OP": 0x0BF2,
}


def snapshot(gl: RawGL, texture_units: int = 8) -> Dict[str, Any]:
    state: Dict[str, Any] = {}
    for name, (pname, count) in _INTEGER_STATE.items():
        state[name] = gl.integers(pname, count)
    for name, (pname, count) in _FLOAT_STATE.items():
        state[name] = gl.floats(pname, count)
    for name, cap in _ENABLES.items():
        state[name] = bool(gl.IsEnabled(cap))
    active = gl.integers(GL_ACTIVE_TEXTURE)[0]
    for unit in range(texture_units):
        gl.ActiveTexture(GL_TEXTURE0 + unit)
        state[f"GL_TEXTURE_BINDING_2D[{unit}]"] = gl.integers(GL_TEXTURE_BINDING_2D)
        state[f"GL_SAMPLER_BINDING[{unit}]"] = gl.integers(GL_SAMPLER_BINDING)
    gl.ActiveTexture(active)
    return state


def differences(before: Dict[str, Any], after: Dict[str, Any]) -> Dict[str, Tuple[Any, Any]]:
    return {k: (before[k], after[k]) for k in before if before[k] != after[k]}
