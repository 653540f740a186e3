"""The GL targets a frame needs, made for you on the current GL context.

``Targets(ctx, width, height)`` creates, through the binding's own GL calls (core 4.5,
direct state access, no binding changed):

* ``depth``: a 2D depth texture, D24S8 with ``stencil=True`` (the default, what counting
  techniques such as ``volumes`` need; moderngl cannot make one), else DEPTH_COMPONENT24;
* ``framebuffer``: a framebuffer with ``depth`` attached (and ``normals`` as colour 0 when
  asked for), for the host's own depth pass;
* ``output``: the mask texture a technique writes visibility into (R32F by default);
* ``normals`` (``normals=True``): an RGBA16F colour target for world normals.

Every member is a GL name (an ``int``) and also has a ``.glo`` twin on the object itself,
so moderngl can use them: ``gl.external_texture(t.output, t.size, 1, 0, "f4")``,
``t.moderngl_framebuffer(gl)`` (with its viewport set, which detect_framebuffer leaves at
zero for a framebuffer without colour). ``with Targets(...) as t:`` or ``close()`` deletes
them (GL current). ``frame(view, projection)`` fills a Frame with all of them;
``render_depth(scene, view, projection)`` draws a scene's depth (and normals) for hosts
with no renderer of their own.
"""
from __future__ import annotations

import ctypes
import weakref
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, List, Optional, Tuple

import numpy as np
import numpy.typing as npt

from . import _abi
from .enums import DepthRange, NormalEncoding
from .errors import ClosedError, GLError
from .frame import Frame
from .matrices import MatrixLike, to_column_major

if TYPE_CHECKING:
    from .context import Context
    from .scene import Mesh, Scene

# GL enums used here.
_GL_TEXTURE_2D = 0x0DE1
_GL_DEPTH24_STENCIL8 = 0x88F0
_GL_DEPTH_COMPONENT24 = 0x81A6
_GL_R32F, _GL_R16F, _GL_R8, _GL_RGBA16F = 0x822E, 0x822D, 0x8229, 0x881A
_GL_TEXTURE_MIN_FILTER, _GL_TEXTURE_MAG_FILTER = 0x2801, 0x2800
_GL_TEXTURE_WRAP_S, _GL_TEXTURE_WRAP_T = 0x2802, 0x2803
_GL_NEAREST, _GL_CLAMP_TO_EDGE = 0x2600, 0x812F
_GL_FRAMEBUFFER, _GL_DRAW_FRAMEBUFFER = 0x8D40, 0x8CA9
_GL_DEPTH_ATTACHMENT, _GL_DEPTH_STENCIL_ATTACHMENT = 0x8D00, 0x821A
_GL_COLOR_ATTACHMENT0, _GL_NONE = 0x8CE0, 0
_GL_FRAMEBUFFER_COMPLETE = 0x8CD5
_GL_DEPTH, _GL_DEPTH_STENCIL, _GL_COLOR = 0x1801, 0x84F9, 0x1800
_GL_VERTEX_SHADER, _GL_FRAGMENT_SHADER = 0x8B31, 0x8B30
_GL_COMPILE_STATUS, _GL_LINK_STATUS = 0x8B81, 0x8B82
_GL_ARRAY_BUFFER_USAGE_STATIC = 0x88E4
_GL_FLOAT, _GL_UNSIGNED_INT, _GL_TRIANGLES = 0x1406, 0x1405, 0x0004
_GL_LESS = 0x0201
# state the depth pass sets and restores
_GL_DRAW_FRAMEBUFFER_BINDING, _GL_CURRENT_PROGRAM = 0x8CA6, 0x8B8D
_GL_VERTEX_ARRAY_BINDING, _GL_VIEWPORT = 0x85B5, 0x0BA2
_GL_DEPTH_FUNC, _GL_DEPTH_WRITEMASK, _GL_COLOR_WRITEMASK = 0x0B74, 0x0B72, 0x0C23
_GL_STENCIL_WRITEMASK, _GL_STENCIL_BACK_WRITEMASK = 0x0B98, 0x8CA5
_CAPS = {"depth_test": 0x0B71, "cull_face": 0x0B44, "stencil_test": 0x0B90, "blend": 0x0BE2,
         "scissor_test": 0x0C11, "rasterizer_discard": 0x8C89, "polygon_offset_fill": 0x8037}

OUTPUT_FORMATS = {"r32f": _GL_R32F, "r16f": _GL_R16F, "r8": _GL_R8}


class Target:
    """One GL object of a Targets: an int-like GL name with ``.glo`` (for moderngl)."""

    def __init__(self, name: int, kind: str):
        self.glo = name
        self.kind = kind

    def __int__(self) -> int:
        return self.glo

    def __index__(self) -> int:
        return self.glo

    def __repr__(self) -> str:
        return f"<antumbra.Target {self.kind} {self.glo}>"


class Targets:
    """Depth(-stencil), framebuffer, output mask (and optional normals) of one size, made
    on the GL context current now (the antumbra Context's). [gl]

    ctx: the antumbra Context (its GL loader is used for the binding's own GL calls).
    width, height: in pixels, > 0.
    stencil: D24S8 depth with 8 stencil bits (stencil_mask 0xFF in frame()); False gives
        a depth-only texture, enough for shadow-map techniques.
    normals: also an RGBA16F world-normal texture, colour attachment 0 of the framebuffer.
    output_format: "r32f" (default), "r16f" or "r8".
    """

    def __init__(self, ctx: "Context", width: int, height: int, *, stencil: bool = True,
                 normals: bool = False, output_format: str = "r32f"):
        if isinstance(width, bool) or isinstance(height, bool) or \
                not isinstance(width, (int, np.integer)) or not isinstance(height, (int, np.integer)):
            raise TypeError(f"Targets size must be two ints, not ({width!r}, {height!r})")
        if width <= 0 or height <= 0:
            raise ValueError(f"Targets size must be positive, not {width}x{height}")
        if output_format not in OUTPUT_FORMATS:
            raise ValueError(f"output_format must be one of {', '.join(OUTPUT_FORMATS)}, "
                             f"not {output_format!r}")
        ctx._require_open()
        self._ctx = ctx
        self._gl = ctx._gl_functions()
        self.width, self.height = int(width), int(height)
        self.has_stencil = stencil
        self._textures: List[int] = []
        self._framebuffer = 0
        try:
            depth_format = _GL_DEPTH24_STENCIL8 if stencil else _GL_DEPTH_COMPONENT24
            self.depth = Target(self._texture(depth_format), "depth_stencil" if stencil else "depth")
            self.output = Target(self._texture(OUTPUT_FORMATS[output_format]), "output")
            self.normals: Optional[Target] = (Target(self._texture(_GL_RGBA16F), "normals")
                                              if normals else None)
            self.framebuffer = Target(self._make_framebuffer(), "framebuffer")
        except BaseException:
            self.close()
            raise

    # -- making and deleting ---------------------------------------------------------
    def _texture(self, internal_format: int) -> int:
        gl = self._gl
        name = ctypes.c_uint()
        gl.glCreateTextures(_GL_TEXTURE_2D, 1, ctypes.byref(name))
        self._textures.append(name.value)
        gl.glTextureStorage2D(name.value, 1, internal_format, self.width, self.height)
        for pname, value in ((_GL_TEXTURE_MIN_FILTER, _GL_NEAREST), (_GL_TEXTURE_MAG_FILTER, _GL_NEAREST),
                             (_GL_TEXTURE_WRAP_S, _GL_CLAMP_TO_EDGE), (_GL_TEXTURE_WRAP_T, _GL_CLAMP_TO_EDGE)):
            gl.glTextureParameteri(name.value, pname, value)
        made = ctypes.c_int()  # read back rather than glGetError, which is the host's
        gl.glGetTextureLevelParameteriv(name.value, 0, 0x1000, ctypes.byref(made))  # WIDTH
        if made.value != self.width:
            raise GLError(f"could not make a {self.width}x{self.height} texture of format "
                          f"{internal_format:#x} (is an OpenGL 4.5 context current?)")
        return name.value

    def _make_framebuffer(self) -> int:
        gl = self._gl
        name = ctypes.c_uint()
        gl.glCreateFramebuffers(1, ctypes.byref(name))
        self._framebuffer = name.value
        attachment = _GL_DEPTH_STENCIL_ATTACHMENT if self.has_stencil else _GL_DEPTH_ATTACHMENT
        gl.glNamedFramebufferTexture(name.value, attachment, self.depth.glo, 0)
        draw = (ctypes.c_uint * 1)(_GL_NONE)
        if self.normals is not None:
            gl.glNamedFramebufferTexture(name.value, _GL_COLOR_ATTACHMENT0, self.normals.glo, 0)
            draw[0] = _GL_COLOR_ATTACHMENT0
        gl.glNamedFramebufferDrawBuffers(name.value, 1, draw)
        status = gl.glCheckNamedFramebufferStatus(name.value, _GL_FRAMEBUFFER)
        if status != _GL_FRAMEBUFFER_COMPLETE:
            raise GLError(f"the targets' framebuffer is incomplete (status {status:#x})")
        return name.value

    @property
    def closed(self) -> bool:
        return not self._textures and not self._framebuffer

    def close(self) -> None:
        """Deletes the textures and the framebuffer. [gl] Safe to call twice."""
        gl = self._gl
        if self._framebuffer:
            gl.glDeleteFramebuffers(1, ctypes.byref(ctypes.c_uint(self._framebuffer)))
            self._framebuffer = 0
        if self._textures:
            names = (ctypes.c_uint * len(self._textures))(*self._textures)
            gl.glDeleteTextures(len(self._textures), names)
            self._textures = []

    def __enter__(self) -> "Targets":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def _require_open(self) -> None:
        if self.closed:
            raise ClosedError("the targets are closed")

    # -- using them ------------------------------------------------------------------
    @property
    def size(self) -> Tuple[int, int]:
        return (self.width, self.height)

    @property
    def viewport(self) -> Tuple[int, int, int, int]:
        return (0, 0, self.width, self.height)

    @property
    def stencil_mask(self) -> int:
        """The stencil bits frame() grants: all 8 with stencil, else none."""
        return 0xFF if self.has_stencil else 0

    def frame(self, view: MatrixLike, projection: MatrixLike, *,
              depth_range: DepthRange = DepthRange.NEGATIVE_ONE_TO_ONE) -> Frame:
        """A Frame over the whole size with every target filled in: depth, output,
        normals (when made), depth_stencil and all 8 stencil bits (with stencil)."""
        self._require_open()
        return Frame(view, projection, self.viewport, depth_texture=self.depth.glo,
                     output_texture=self.output.glo,
                     normal_texture=self.normals.glo if self.normals is not None else 0,
                     normal_encoding=NormalEncoding.SIGNED,
                     depth_stencil=self.depth.glo if self.has_stencil else 0,
                     stencil_mask=self.stencil_mask, depth_range=depth_range)

    def clear(self, depth: float = 1.0, stencil: int = 0) -> None:
        """Clears depth (and stencil, normals) of the framebuffer; GL state unchanged."""
        self._require_open()
        with _SavedState(self._gl):
            self._clear(depth, stencil)

    def _clear(self, depth: float, stencil: int) -> None:
        gl = self._gl
        gl.glDepthMask(1)
        gl.glStencilMask(0xFF)
        gl.glColorMask(1, 1, 1, 1)
        gl.glDisable(_CAPS["scissor_test"])
        gl.glDisable(_CAPS["rasterizer_discard"])
        if self.has_stencil:
            gl.glClearNamedFramebufferfi(self._framebuffer, _GL_DEPTH_STENCIL, 0, depth, stencil)
        else:
            gl.glClearNamedFramebufferfv(self._framebuffer, _GL_DEPTH, 0,
                                         ctypes.byref(ctypes.c_float(depth)))
        if self.normals is not None:
            zero = (ctypes.c_float * 4)(0.0, 0.0, 0.0, 0.0)
            gl.glClearNamedFramebufferfv(self._framebuffer, _GL_COLOR, 0, zero)

    def read_output(self) -> "npt.NDArray[Any]":
        """The output mask as float32 (height, width), row 0 at the bottom."""
        self._require_open()
        return self._ctx.read_red(self.output.glo)

    def read_depth(self) -> "npt.NDArray[Any]":
        """The depth in 0..1 as float32 (height, width), row 0 at the bottom."""
        self._require_open()
        return self._ctx.read_depth(self.depth.glo)

    def moderngl_framebuffer(self, gl: Any) -> Any:
        """The framebuffer as a moderngl Framebuffer (``gl`` is the moderngl context), with
        its viewport set to the full size."""
        self._require_open()
        framebuffer = gl.detect_framebuffer(self.framebuffer.glo)
        framebuffer.viewport = self.viewport
        return framebuffer

    def render_depth(self, scene: "Scene", view: MatrixLike, projection: MatrixLike) -> None:
        """Draws every visible instance of `scene` into the framebuffer: clears it (depth
        1, stencil 0), writes depth with GL_LESS and, when the targets have normals, the
        world normals of the triangles (facing the camera). For hosts with no renderer of
        their own; the meshes are the ones given to Scene.add_mesh or add_mesh_from_buffers.
        Uses the GL's current clip control. [gl] The GL state it touches is restored."""
        self._require_open()
        scene._require_open()
        if scene.context is not self._ctx:
            raise ValueError("the scene belongs to another antumbra context")
        view_projection = (np.asarray(to_column_major(projection, "projection")).reshape(4, 4).T
                           @ np.asarray(to_column_major(view, "view")).reshape(4, 4).T)
        depth_pass = _depth_pass(self._ctx)
        with _SavedState(self._gl):
            self._clear(1.0, 0)
            depth_pass.draw(self, scene, view_projection)


class _SavedState:
    """Saves and restores the GL state the targets helper changes."""

    def __init__(self, gl: Any):
        self._gl = gl

    def __enter__(self) -> "_SavedState":
        gl = self._gl

        def integers(pname: int, count: int = 1) -> List[int]:
            values = (ctypes.c_int * count)()
            gl.glGetIntegerv(pname, values)
            return list(values)

        def booleans(pname: int, count: int) -> List[int]:
            values = (ctypes.c_ubyte * count)()
            gl.glGetBooleanv(pname, values)
            return list(values)

        self.framebuffer = integers(_GL_DRAW_FRAMEBUFFER_BINDING)[0]
        self.program = integers(_GL_CURRENT_PROGRAM)[0]
        self.vertex_array = integers(_GL_VERTEX_ARRAY_BINDING)[0]
        self.viewport = integers(_GL_VIEWPORT, 4)
        self.depth_func = integers(_GL_DEPTH_FUNC)[0]
        self.depth_mask = booleans(_GL_DEPTH_WRITEMASK, 1)[0]
        self.color_mask = booleans(_GL_COLOR_WRITEMASK, 4)
        self.stencil_masks = (integers(_GL_STENCIL_WRITEMASK)[0], integers(_GL_STENCIL_BACK_WRITEMASK)[0])
        self.caps = {cap: bool(gl.glIsEnabled(cap)) for cap in _CAPS.values()}
        return self

    def __exit__(self, *exc: object) -> None:
        gl = self._gl
        gl.glBindFramebuffer(_GL_DRAW_FRAMEBUFFER, self.framebuffer)
        gl.glUseProgram(self.program)
        gl.glBindVertexArray(self.vertex_array)
        gl.glViewport(*self.viewport)
        gl.glDepthFunc(self.depth_func)
        gl.glDepthMask(self.depth_mask)
        gl.glColorMask(*self.color_mask)
        gl.glStencilMaskSeparate(0x0404, self.stencil_masks[0] & 0xFFFFFFFF)  # GL_FRONT
        gl.glStencilMaskSeparate(0x0405, self.stencil_masks[1] & 0xFFFFFFFF)  # GL_BACK
        for cap, on in self.caps.items():
            (gl.glEnable if on else gl.glDisable)(cap)


_VERTEX_SHADER = b"""#version 450 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_model;
uniform mat4 u_view_projection;
out vec3 v_world;
void main() {
    vec4 world = u_model * vec4(a_position, 1.0);
    v_world = world.xyz;
    gl_Position = u_view_projection * world;
}
"""
# The triangle's geometric normal, turned to face the camera (what a G-buffer of flat
# geometry holds); written only when the framebuffer has a colour attachment.
_FRAGMENT_SHADER = b"""#version 450 core
in vec3 v_world;
layout(location = 0) out vec4 o_normal;
void main() {
    vec3 n = normalize(cross(dFdx(v_world), dFdy(v_world)));
    o_normal = vec4(n, 1.0);
}
"""


@dataclass
class _MeshDraw:
    """A mesh's vertex array for the depth pass and what drawing it takes."""
    vertex_array: int
    owned_buffers: List[int]
    count: int
    index_type: int
    index_offset: int


class _DepthPass:
    """The program and per-mesh vertex arrays of Targets.render_depth, one per Context."""

    def __init__(self, ctx: "Context"):
        self._gl = ctx._gl_functions()
        self.program = self._link()
        self._model = self._gl.glGetUniformLocation(self.program, b"u_model")
        self._view_projection = self._gl.glGetUniformLocation(self.program, b"u_view_projection")
        self._draws: "weakref.WeakKeyDictionary[Mesh, _MeshDraw]" = weakref.WeakKeyDictionary()

    def _compile(self, kind: int, source: bytes) -> int:
        gl = self._gl
        shader = gl.glCreateShader(kind)
        text = ctypes.c_char_p(source)
        gl.glShaderSource(shader, 1, ctypes.byref(text), None)
        gl.glCompileShader(shader)
        ok = ctypes.c_int()
        gl.glGetShaderiv(shader, _GL_COMPILE_STATUS, ctypes.byref(ok))
        if not ok.value:
            log = ctypes.create_string_buffer(4096)
            gl.glGetShaderInfoLog(shader, 4096, None, log)
            gl.glDeleteShader(shader)
            raise GLError(f"the depth pass's shader did not compile: {log.value.decode(errors='replace')}")
        return int(shader)

    def _link(self) -> int:
        gl = self._gl
        shaders = [self._compile(_GL_VERTEX_SHADER, _VERTEX_SHADER),
                   self._compile(_GL_FRAGMENT_SHADER, _FRAGMENT_SHADER)]
        program = gl.glCreateProgram()
        for shader in shaders:
            gl.glAttachShader(program, shader)
        gl.glLinkProgram(program)
        for shader in shaders:
            gl.glDeleteShader(shader)
        ok = ctypes.c_int()
        gl.glGetProgramiv(program, _GL_LINK_STATUS, ctypes.byref(ok))
        if not ok.value:
            gl.glDeleteProgram(program)
            raise GLError("the depth pass's program did not link")
        return int(program)

    def _buffer(self, array: "npt.NDArray[Any]", owned: List[int]) -> int:
        gl = self._gl
        name = ctypes.c_uint()
        gl.glCreateBuffers(1, ctypes.byref(name))
        owned.append(name.value)
        gl.glNamedBufferData(name.value, array.nbytes, array.ctypes.data, _GL_ARRAY_BUFFER_USAGE_STATIC)
        return name.value

    def _mesh_draw(self, mesh: "Mesh") -> _MeshDraw:
        """The mesh's vertex array (made at its first draw) and its draw parameters."""
        cached = self._draws.get(mesh)
        if cached is not None:
            return cached
        source = mesh._draw_source
        if source is None:
            raise ValueError(f"{mesh!r} has no triangles the depth pass can draw")
        gl = self._gl
        owned: List[int] = []
        vao = ctypes.c_uint()
        gl.glCreateVertexArrays(1, ctypes.byref(vao))
        if source.positions is not None:
            positions = self._buffer(source.positions, owned)
            stride, offset = 12, 0
            indices = source.indices if source.indices is not None and source.indices.size else \
                np.arange(source.positions.shape[0], dtype=np.uint32)
            index_buffer = self._buffer(np.ascontiguousarray(indices, dtype=np.uint32), owned)
            count, index_type, index_offset = int(indices.size), _GL_UNSIGNED_INT, 0
        else:
            positions, stride, offset = source.position_buffer, source.position_stride, source.position_offset
            if source.index_buffer:
                index_buffer, count = source.index_buffer, source.index_count
                index_type, index_offset = source.index_type, source.index_offset
            else:
                indices = np.arange(source.vertex_count, dtype=np.uint32)
                index_buffer = self._buffer(indices, owned)
                count, index_type, index_offset = source.vertex_count, _GL_UNSIGNED_INT, 0
        gl.glVertexArrayVertexBuffer(vao.value, 0, positions, offset, stride)
        gl.glVertexArrayAttribFormat(vao.value, 0, 3, _GL_FLOAT, 0, 0)
        gl.glVertexArrayAttribBinding(vao.value, 0, 0)
        gl.glEnableVertexArrayAttrib(vao.value, 0)
        gl.glVertexArrayElementBuffer(vao.value, index_buffer)
        entry = _MeshDraw(vao.value, owned, int(count), int(index_type), int(index_offset))
        self._draws[mesh] = entry
        return entry

    def draw(self, targets: Targets, scene: "Scene", view_projection: "npt.NDArray[Any]") -> None:
        gl = self._gl
        gl.glBindFramebuffer(_GL_DRAW_FRAMEBUFFER, targets.framebuffer.glo)
        gl.glViewport(0, 0, targets.width, targets.height)
        for name, cap in _CAPS.items():
            (gl.glEnable if name == "depth_test" else gl.glDisable)(cap)
        gl.glDepthFunc(_GL_LESS)
        gl.glUseProgram(self.program)
        matrix = np.ascontiguousarray(view_projection.T, dtype=np.float32)  # column-major
        gl.glProgramUniformMatrix4fv(self.program, self._view_projection, 1, 0,
                                     matrix.ctypes.data_as(ctypes.POINTER(ctypes.c_float)))
        for instance in scene.instances:
            if instance.hidden or instance.removed:
                continue
            draw = self._mesh_draw(instance.mesh)
            model = np.ascontiguousarray(instance.model.T, dtype=np.float32)
            gl.glProgramUniformMatrix4fv(self.program, self._model, 1, 0,
                                         model.ctypes.data_as(ctypes.POINTER(ctypes.c_float)))
            gl.glBindVertexArray(draw.vertex_array)
            gl.glDrawElements(_GL_TRIANGLES, draw.count, draw.index_type,
                              ctypes.c_void_p(draw.index_offset))

    def release(self) -> None:
        gl = self._gl
        for draw in list(self._draws.values()):
            gl.glDeleteVertexArrays(1, ctypes.byref(ctypes.c_uint(draw.vertex_array)))
            owned = draw.owned_buffers
            if owned:
                gl.glDeleteBuffers(len(owned), (ctypes.c_uint * len(owned))(*owned))
        self._draws.clear()
        gl.glDeleteProgram(self.program)


def _depth_pass(ctx: "Context") -> _DepthPass:
    """The context's depth pass, made at first use; Context.close() releases it."""
    if ctx._depth_pass is None:
        ctx._depth_pass = _DepthPass(ctx)
    depth_pass: _DepthPass = ctx._depth_pass
    return depth_pass
