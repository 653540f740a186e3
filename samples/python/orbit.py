"""An interactive antumbra host: a pyglet window (OpenGL 4.5 core) orbiting a scene, with
the shadow technique switched live.

Keys: 1..9 pick a loaded technique that handles the light, Tab the next one, L the light
type (directional / spot / point), Space pauses the orbit, Escape quits.

Each frame: antumbra.Targets draws the scene's depth and normals (the binding's depth
pass), the technique writes its visibility mask, and a moderngl full-screen pass shades
with it: colour = albedo * (ambient + visibility * n.l). No raw GL in this file.

  PYTHONPATH=bindings/python /usr/bin/python3 samples/python/orbit.py
  # headless, a few frames, cycling techniques (what the test runs under Xvfb):
  xvfb-run -a -s "-screen 0 640x480x24" /usr/bin/python3 samples/python/orbit.py --frames 6 --cycle
"""
from __future__ import annotations

import argparse
import math
import sys
from typing import Any, List, Optional, Sequence

import moderngl
import numpy as np
import pyglet

import antumbra
from antumbra import matrices, shapes

_VERTEX = """
#version 450 core
out vec2 v_uv;
void main() {
    vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);  // one full-screen triangle
    v_uv = p;
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
"""
_FRAGMENT = """
#version 450 core
uniform sampler2D u_normals;
uniform sampler2D u_visibility;
uniform vec3 u_to_light;   // directional; for spot/point the shading stays a sketch
in vec2 v_uv;
out vec4 o_color;
void main() {
    vec4 n = texture(u_normals, v_uv);
    if (n.a == 0.0) { o_color = vec4(0.12, 0.13, 0.16, 1.0); return; }  // background
    float visibility = texture(u_visibility, v_uv).r;
    float lambert = max(dot(normalize(n.xyz), u_to_light), 0.0);
    vec3 albedo = vec3(0.82, 0.78, 0.70);
    o_color = vec4(albedo * (0.22 + 0.78 * visibility * lambert), 1.0);
}
"""

LIGHTS = {
    "directional": antumbra.Light.directional((-0.45, -1.0, -0.35)),
    "spot": antumbra.Light.spot((2.0, 4.5, 1.5), (-0.4, -1.0, -0.3), 0.75, range=30.0),
    "point": antumbra.Light.point((0.6, 2.8, 0.9), range=30.0),
}


def build_scene(ctx: antumbra.Context) -> antumbra.Scene:
    scene = ctx.create_scene()
    scene.add_instance(scene.add_mesh(*shapes.plane(5.0), label="ground"))
    scene.add_instance(scene.add_mesh(*shapes.box(0.6, 0.6, 0.6), label="box"),
                       matrices.translation(-1.0, 0.6, 0.2) @ matrices.rotation((0, 1, 0), 0.6))
    scene.add_instance(scene.add_mesh(*shapes.uv_sphere(0.65, 16, 24), label="ball"),
                       matrices.translation(1.1, 1.0, -0.5))
    scene.add_instance(scene.add_mesh(*shapes.uv_sphere(0.5, 12, 18, open_rings=3), label="bowl"),
                       matrices.translation(0.2, 0.9, 1.4))
    return scene


class Orbit:
    """The window's state: scene, techniques, targets, and what is shown."""

    def __init__(self, window: Any, size: Sequence[int], cycle: bool):
        self.window = window
        self.width, self.height = int(size[0]), int(size[1])
        self.gl = moderngl.create_context(require=450)
        self.ctx = antumbra.Context("glx")
        self.ctx.scan_plugins()
        self.scene = build_scene(self.ctx)
        self.light_name = "directional"
        self.light = self.scene.add_light(LIGHTS[self.light_name])
        self.techniques: List[antumbra.Technique] = []
        self.current = 0
        self.angle = 0.6
        self.paused = False
        self.cycle = cycle
        self.targets = antumbra.Targets(self.ctx, self.width, self.height, normals=True)
        self.normals = self.gl.external_texture(self.targets.normals.glo if self.targets.normals else 0,
                                                self.targets.size, 4, 0, "f2")
        self.visibility = self.gl.external_texture(self.targets.output.glo, self.targets.size, 1, 0, "f4")
        self.program = self.gl.program(vertex_shader=_VERTEX, fragment_shader=_FRAGMENT)
        self.program["u_normals"].value = 0
        self.program["u_visibility"].value = 1
        self.quad = self.gl.vertex_array(self.program, [])
        # Shaded into a texture, then copied to the window: the picture stays readable
        # (moderngl 5.7 cannot read a GLX window's back buffer without a GL error).
        self.picture = self.gl.texture((self.width, self.height), 4)
        self.picture_fbo = self.gl.framebuffer([self.picture])
        self.pick_techniques()
        self.last_fraction = 0.0

    def pick_techniques(self) -> None:
        """The loaded techniques that handle the current light, made once each."""
        for technique in self.techniques:
            technique.close()
        light_type = LIGHTS[self.light_name].type
        self.techniques = [self.ctx.create_technique(p) for p in self.ctx.plugins
                           if light_type in p.info.light_types]
        self.current = min(self.current, max(0, len(self.techniques) - 1))

    @property
    def technique(self) -> Optional[antumbra.Technique]:
        return self.techniques[self.current] if self.techniques else None

    def camera(self) -> Any:
        eye = (6.0 * math.cos(self.angle), 3.8, 6.0 * math.sin(self.angle))
        view = matrices.look_at(eye, (0.0, 0.5, 0.0))
        projection = matrices.perspective(0.85, self.width / self.height, 0.3, 60.0)
        return view, projection

    def draw(self) -> None:
        view, projection = self.camera()
        self.targets.render_depth(self.scene, view, projection)
        technique = self.technique
        if technique is not None:
            technique.render(self.scene, self.light, self.targets.frame(view, projection))
            self.last_fraction = float((self.targets.read_output() < 0.5).mean())
        self.picture_fbo.use()
        self.gl.viewport = (0, 0, self.width, self.height)
        self.gl.disable(moderngl.DEPTH_TEST)
        light = LIGHTS[self.light_name]
        to_light = (np.asarray(light.position) - (0.0, 0.5, 0.0)
                    if light.type == antumbra.LightType.POINT else -np.asarray(light.direction))
        self.program["u_to_light"].value = tuple(to_light / np.linalg.norm(to_light))
        self.normals.use(0)
        self.visibility.use(1)
        self.quad.render(moderngl.TRIANGLES, vertices=3)
        self.gl.copy_framebuffer(self.gl.screen, self.picture_fbo)

    def tick(self, dt: float) -> None:
        if not self.paused:
            self.angle += 0.5 * dt

    def on_key(self, symbol: int) -> None:
        key = pyglet.window.key
        if key._1 <= symbol <= key._9 and symbol - key._1 < len(self.techniques):
            self.current = symbol - key._1
        elif symbol == key.TAB and self.techniques:
            self.current = (self.current + 1) % len(self.techniques)
        elif symbol == key.L:
            names = list(LIGHTS)
            self.light_name = names[(names.index(self.light_name) + 1) % len(names)]
            self.light.update(LIGHTS[self.light_name])
            self.pick_techniques()
        elif symbol == key.SPACE:
            self.paused = not self.paused
        elif symbol == key.ESCAPE:
            self.window.close()
        self.window.set_caption(self.caption())

    def caption(self) -> str:
        name = self.technique.name if self.technique else "no technique"
        return f"antumbra: {name} under a {self.light_name} light (1-9, Tab, L, Space)"

    def screen_mean(self) -> float:
        pixels = np.frombuffer(self.picture.read(), np.uint8).reshape(-1, 4)[:, :3]
        return float(pixels.mean())

    def close(self) -> None:
        for technique in self.techniques:
            technique.close()
        self.targets.close()
        self.ctx.close()


def main(argv: Optional[Sequence[str]] = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0] if __doc__ else None)
    parser.add_argument("--size", nargs=2, type=int, default=(640, 400), metavar=("W", "H"))
    parser.add_argument("--frames", type=int, default=0,
                        help="draw this many frames, print what each showed, then quit")
    parser.add_argument("--cycle", action="store_true",
                        help="switch to the next technique (and light, after each round) every frame")
    args = parser.parse_args(argv)

    config = pyglet.gl.Config(major_version=4, minor_version=5, forward_compatible=True,
                              depth_size=24, double_buffer=True)
    window = pyglet.window.Window(args.size[0], args.size[1], config=config,
                                  caption="antumbra", visible=True)
    orbit = Orbit(window, window.get_framebuffer_size(), args.cycle)
    window.set_caption(orbit.caption())
    frames = [0]

    def on_draw() -> None:
        orbit.draw()

    def on_key_press(symbol: int, _modifiers: int) -> None:
        orbit.on_key(symbol)

    def on_resize(_width: int, _height: int) -> bool:
        # pyglet 1.5's own resize handler sets a legacy projection matrix, which a core
        # profile refuses; this sample keeps its size, so the event ends here.
        return True

    window.push_handlers(on_draw=on_draw, on_key_press=on_key_press, on_resize=on_resize)

    if args.frames:
        for frame in range(args.frames):
            window.switch_to()
            window.dispatch_events()
            orbit.tick(1 / 30)
            orbit.draw()
            name = orbit.technique.name if orbit.technique else "-"
            print(f"frame {frame}: {name} under a {orbit.light_name} light, "
                  f"{orbit.last_fraction:.1%} shadowed, screen mean {orbit.screen_mean():.1f}")
            window.flip()
            if args.cycle:
                if orbit.current + 1 < len(orbit.techniques):
                    orbit.current += 1
                else:
                    orbit.on_key(pyglet.window.key.L)
                    orbit.current = 0
        orbit.close()
        window.close()
        return 0

    pyglet.clock.schedule_interval(orbit.tick, 1 / 60)
    pyglet.app.run()
    orbit.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
