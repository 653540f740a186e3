"""A Python host as a moderngl user writes one: its own framebuffer with a depth-stencil
attachment (a D24S8 texture: moderngl 5.7 makes only depth textures, so this one is made
with a raw GL call and the framebuffer wrapped with detect_framebuffer), a world-normal
colour target, and an R32F output texture, all handed to plugins by GL name."""
from __future__ import annotations

from typing import Any, List, Tuple

import moderngl
import numpy as np

from gl_raw import GL_DEPTH_STENCIL, RawGL
from scenes import TestScene

_VERTEX = """
#version 450
in vec3 a_position;
uniform mat4 u_model;
uniform mat4 u_view_projection;
out vec3 v_world;
void main() {
    vec4 world = u_model * vec4(a_position, 1.0);
    v_world = world.xyz;
    gl_Position = u_view_projection * world;
}
"""
# Geometric world normals facing the camera, like a G-buffer pass of flat-shaded geometry.
_FRAGMENT = """
#version 450
in vec3 v_world;
out vec4 o_normal;
void main() {
    vec3 n = normalize(cross(dFdx(v_world), dFdy(v_world)));
    o_normal = vec4(n, 1.0);
}
"""


class ModernglHost:
    def __init__(self, gl: moderngl.Context, raw: RawGL, width: int, height: int):
        self.gl, self.raw, self.width, self.height = gl, raw, width, height
        self.depth_stencil = raw.depth_stencil_texture(width, height)
        self.normals = gl.texture((width, height), 4, dtype="f2")
        self.normals.filter = (moderngl.NEAREST, moderngl.NEAREST)
        self.output = gl.texture((width, height), 1, dtype="f4")
        self.output.filter = (moderngl.NEAREST, moderngl.NEAREST)
        self._fbo_name = raw.framebuffer([self.normals.glo], self.depth_stencil)
        self.framebuffer = gl.detect_framebuffer(self._fbo_name)
        self.program = gl.program(vertex_shader=_VERTEX, fragment_shader=_FRAGMENT)
        self._meshes: List[Tuple[Any, Any]] = []

    def draw(self, scene: TestScene) -> None:
        """Fills depth, stencil (0) and normals for the scene's camera."""
        self._meshes = []
        for positions, indices in scene.meshes:
            vbo = self.gl.buffer(positions.astype("f4").tobytes())
            ibo = self.gl.buffer(indices.astype("u4").tobytes())
            vao = self.gl.vertex_array(self.program, [(vbo, "3f", "a_position")], ibo)
            self._meshes.append((vao, (vbo, ibo)))
        self.framebuffer.use()
        self.gl.enable_only(moderngl.DEPTH_TEST)
        self.gl.depth_func = "<"
        self.framebuffer.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
        self.raw.ClearNamedFramebufferfi(self._fbo_name, GL_DEPTH_STENCIL, 0, 1.0, 0)
        # moderngl uploads column-major float32: the transpose of our m[row, col] matrices.
        view_projection = scene.projection @ scene.view
        self.program["u_view_projection"].write(view_projection.T.astype("f4").tobytes())
        for mesh, model in scene.instances:
            self.program["u_model"].write(np.asarray(model).T.astype("f4").tobytes())
            self._meshes[mesh][0].render(moderngl.TRIANGLES)
        self.gl.finish()

    def clear_output(self, value: float) -> None:
        self.output.write(np.full((self.height, self.width), value, np.float32).tobytes())

    def depth_bytes(self) -> bytes:
        return self.raw.read_depth_stencil(self.depth_stencil, self.width, self.height)

    def normal_bytes(self) -> bytes:
        return bytes(self.normals.read())

    def output_bytes(self) -> bytes:
        return bytes(self.output.read())

    def release(self) -> None:
        for vao, (vbo, ibo) in self._meshes:
            vao.release()
            vbo.release()
            ibo.release()
        self.program.release()
        self.normals.release()
        self.output.release()
        self.raw.delete_framebuffer(self._fbo_name)
        self.raw.delete_texture(self.depth_stencil)
