#!/usr/bin/env python3
"""Renders one scene with two shadow techniques from Python and writes the images.

A moderngl host: its own standalone EGL context, its own depth pass and shading into a
G-buffer (depth-stencil and world normals) that antumbra.Targets made. antumbra writes each technique's visibility mask into a
texture of that context; the host shades with it. For each technique it writes
OUT/<technique>_mask.png (the visibility) and OUT/<technique>_shaded.png.

    python3 samples/python/two_techniques.py [--out DIR] [--size W H] [TECHNIQUE ...]

Techniques default to `shadowmap` and `none`; one that is not built is skipped with a
message naming those that are. From a checkout, with the library built into build/:
    PYTHONPATH=bindings/python python3 samples/python/two_techniques.py
(or pip install ./bindings/python; set ANTUMBRA_LIBRARY when the library is elsewhere).
"""
from __future__ import annotations

import argparse
import struct
import sys
import zlib
from pathlib import Path
from typing import Any, Callable, Optional

import moderngl
import numpy as np
import numpy.typing as npt

import antumbra
from antumbra import matrices, shapes

GEOMETRY_VS = """
#version 450
in vec3 a_position;
uniform mat4 u_model;
uniform mat4 u_view_projection;
out vec3 v_world;
void main() {
    v_world = (u_model * vec4(a_position, 1.0)).xyz;
    gl_Position = u_view_projection * vec4(v_world, 1.0);
}
"""
NORMALS_FS = """
#version 450
in vec3 v_world;
out vec4 o_normal;
void main() { o_normal = vec4(normalize(cross(dFdx(v_world), dFdy(v_world))), 1.0); }
"""
SHADE_FS = """
#version 450
in vec3 v_world;
uniform sampler2D u_visibility;
uniform vec3 u_albedo;
uniform vec3 u_to_light;
out vec4 o_color;
void main() {
    vec3 n = normalize(cross(dFdx(v_world), dFdy(v_world)));
    float lit = texelFetch(u_visibility, ivec2(gl_FragCoord.xy), 0).r;
    float diffuse = max(dot(n, normalize(u_to_light)), 0.0);
    o_color = vec4(u_albedo * (0.2 + 0.8 * lit * diffuse), 1.0);
}
"""


def box(h: float) -> shapes.MeshArrays:
    p = np.array([[x, y, z] for x in (-h, h) for y in (-h, h) for z in (-h, h)], np.float32)
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    return p, np.array([t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))], np.uint32)


def sphere(radius: float, rings: int = 16, segments: int = 24) -> shapes.MeshArrays:
    theta, phi = np.meshgrid(np.linspace(0, np.pi, rings + 1), np.linspace(0, 2 * np.pi, segments + 1),
                             indexing="ij")
    p = np.stack([np.sin(theta) * np.cos(phi), np.cos(theta), np.sin(theta) * np.sin(phi)], -1) * radius
    i = np.arange((rings + 1) * (segments + 1)).reshape(rings + 1, segments + 1)
    a, b, c, d = i[:-1, :-1], i[:-1, 1:], i[1:, 1:], i[1:, :-1]
    tris = np.stack([np.stack([a, b, c], -1), np.stack([a, c, d], -1)], 2).reshape(-1, 3)
    return p.reshape(-1, 3).astype(np.float32), tris.astype(np.uint32)


def plane(h: float) -> shapes.MeshArrays:
    p = np.array([[-h, 0, -h], [-h, 0, h], [h, 0, h], [h, 0, -h]], np.float32)
    return p, np.array([[0, 1, 2], [0, 2, 3]], np.uint32)


# (mesh, model matrix as m[row, col], albedo)
OBJECTS = [
    (plane(5.0), np.identity(4), (0.8, 0.8, 0.75)),
    (box(0.7), matrices.translation(-1.0, 0.7, 0.2) @ matrices.rotation((0, 1, 0), 0.6), (0.9, 0.4, 0.3)),
    (sphere(0.8), matrices.translation(1.2, 1.3, -0.5), (0.3, 0.5, 0.9)),
]
LIGHT_DIRECTION = (-0.5, -1.0, -0.35)  # the direction the light travels


def write_png(path: Path, rgb: "npt.NDArray[Any]") -> None:
    """An 8-bit RGB (or grey) PNG with numpy and zlib; rows given bottom-up, as GL reads."""
    image = np.flipud(np.clip(rgb, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)
    if image.ndim == 2:
        image = np.repeat(image[:, :, None], 3, axis=2)
    h, w, _ = image.shape
    raw = b"".join(b"\x00" + image[y].tobytes() for y in range(h))

    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    path.write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
                     + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def pick_light(plugin: antumbra.Plugin) -> antumbra.Light:
    if plugin.supports(antumbra.LightType.DIRECTIONAL):
        return antumbra.Light.directional(LIGHT_DIRECTION)
    if plugin.supports(antumbra.LightType.SPOT):
        return antumbra.Light.spot(np.multiply(LIGHT_DIRECTION, -6.0), LIGHT_DIRECTION, 0.6)
    return antumbra.Light.point(np.multiply(LIGHT_DIRECTION, -6.0))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("techniques", nargs="*", default=["shadowmap", "none"])
    parser.add_argument("--out", type=Path, default=Path("python-sample"))
    parser.add_argument("--size", type=int, nargs=2, default=(320, 240), metavar=("W", "H"))
    args = parser.parse_args()
    width, height = args.size
    args.out.mkdir(parents=True, exist_ok=True)

    gl = moderngl.create_standalone_context(backend="egl", require=450)
    ctx = antumbra.Context()
    # The frame's targets, made by the binding (moderngl 5.7 cannot make the D24S8 depth
    # that volumes count in); moderngl draws into their framebuffer and samples the mask.
    targets = antumbra.Targets(ctx, width, height, normals=True)
    gbuffer = targets.moderngl_framebuffer(gl)
    mask = gl.external_texture(targets.output.glo, targets.size, 1, 0, "f4")
    color = gl.texture((width, height), 4)
    shaded = gl.framebuffer([color], gl.depth_renderbuffer((width, height)))
    normal_program = gl.program(vertex_shader=GEOMETRY_VS, fragment_shader=NORMALS_FS)
    shade_program = gl.program(vertex_shader=GEOMETRY_VS, fragment_shader=SHADE_FS)
    meshes = []
    for (positions, indices), _, _ in OBJECTS:
        vbo, ibo = gl.buffer(positions.tobytes()), gl.buffer(indices.tobytes())
        meshes.append((gl.vertex_array(normal_program, [(vbo, "3f", "a_position")], ibo),
                       gl.vertex_array(shade_program, [(vbo, "3f", "a_position")], ibo)))

    view = matrices.look_at((4.5, 4.0, 6.0), (0.0, 0.6, 0.0))
    projection = matrices.perspective(0.8, width / height, 0.5, 40.0)
    view_projection = (projection @ view).T.astype("f4").tobytes()  # GL wants column-major

    def draw(framebuffer: Any, program: Any, which: int,
             per_object: Optional[Callable[[Any, Any], None]] = None) -> None:
        framebuffer.use()
        gl.enable_only(moderngl.DEPTH_TEST)
        framebuffer.clear(0.0, 0.0, 0.0, 1.0, depth=1.0)
        program["u_view_projection"].write(view_projection)
        for (vaos, (_, model, albedo)) in zip(meshes, OBJECTS):
            program["u_model"].write(model.T.astype("f4").tobytes())
            if per_object:
                per_object(program, albedo)
            vaos[which].render()

    targets.clear()  # depth 1, stencil 0 (moderngl's clear leaves the stencil alone)
    draw(gbuffer, normal_program, 0)  # the host's own depth pass: depth and normals

    rendered = []
    with ctx, targets:
        found = [p.name for p in ctx.scan_plugins()]
        scene = ctx.create_scene()
        for (positions, indices), model, _ in OBJECTS:
            scene.add_instance(scene.add_mesh(positions, indices), model)
        for name in args.techniques:
            if name not in found:
                print(f"{name}: not built; skipping (plugins found: {', '.join(found) or 'none'})")
                continue
            technique = ctx.create_technique(name)
            light_desc = pick_light(technique.plugin)
            light = scene.add_light(light_desc)
            stats = technique.render(scene, light, targets.frame(view, projection), stats=True)
            visibility = ctx.read_red(mask)
            write_png(args.out / f"{name}_mask.png", visibility)

            to_light = tuple(-c for c in light_desc.direction) if light_desc.type == antumbra.LightType.DIRECTIONAL \
                else tuple(light_desc.position)
            mask.use(location=0)
            shade_program["u_visibility"].value = 0
            shade_program["u_to_light"].value = to_light

            def set_albedo(program: Any, albedo: Any) -> None:
                program["u_albedo"].value = albedo

            draw(shaded, shade_program, 1, set_albedo)
            image = np.frombuffer(color.read(), np.uint8).reshape(height, width, 4)[:, :, :3] / 255.0
            write_png(args.out / f"{name}_shaded.png", image)
            lit = float(np.mean(visibility))
            print(f"{name}: {stats['pass_count']} pass(es), {stats['draw_calls']} draw call(s), "
                  f"mean visibility {lit:.3f} -> {args.out / (name + '_shaded.png')}")
            light.remove()
            technique.close()
            rendered.append(name)
    if len(rendered) < 2:
        print(f"rendered {len(rendered)} of the {len(args.techniques)} techniques asked for; "
              "build the others to compare them")
    return 0 if rendered else 1


if __name__ == "__main__":
    sys.exit(main())
