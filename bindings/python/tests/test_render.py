"""Every plugin of the build, driven from Python with moderngl's own targets, writes the
same visibility as the same plugin driven by a C++ host (tests/python/crosscheck_host.cpp)
given the same depth, normals, scene, light, camera and parameters: bit for bit. Around
each call, the GL state moderngl relies on is unchanged and moderngl still renders right."""
from __future__ import annotations

import json
import subprocess
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple

import moderngl
import numpy as np
import pytest

import antumbra
from antumbra import LightType, ParamType, matrices
from conftest import artefact, helper_plugin, plugin_files
from gl_raw import differences, snapshot
from moderngl_host import ModernglHost
from scenes import default_scene, light_for

WIDTH, HEIGHT = 96, 80
VIEWPORT = (8, 4, 80, 64)     # inside larger targets: pixel (x, y) of every target corresponds
OUTPUT_CLEAR = 0.25           # what the output holds before the call (kept outside the viewport)
LIGHT_PREFERENCE = [LightType.DIRECTIONAL, LightType.SPOT, LightType.POINT, LightType.AREA_RECT,
                    LightType.AREA_DISC, LightType.AREA_SPHERE, LightType.NONE]


def pick_light(plugin: antumbra.Plugin) -> LightType:
    return next(t for t in LIGHT_PREFERENCE if plugin.supports(t))


def parameter_variants(plugin: antumbra.Plugin) -> List[Tuple[str, Dict[str, Any]]]:
    """Defaults, and one non-default value of the first parameter that has one (a sweep
    value if it sweeps), so parameters provably reach both hosts."""
    variants: List[Tuple[str, Dict[str, Any]]] = [("defaults", {})]
    for p in plugin.parameters:
        candidates = list(p.sweep_values) or [p.max, p.min]
        if p.type == ParamType.ENUM:
            candidates = list(range(len(p.enum_labels)))
        if p.type == ParamType.BOOL:
            candidates = [1.0 - p.default]
        for value in candidates:
            if value != p.default and p.min <= value <= p.max:
                variants.append((f"{p.name}={p.from_abi(value)}", {p.name: p.from_abi(value)}))
                return variants
    return variants


# The known picture moderngl draws before and after each call: depth test, blending,
# culling, a viewport and a scissor, all set through moderngl and assumed by it afterwards.
_TRIANGLE_VS = """
#version 450
in vec3 a_position;
in vec4 a_color;
out vec4 v_color;
void main() { v_color = a_color; gl_Position = vec4(a_position, 1.0); }
"""
_TRIANGLE_FS = """
#version 450
in vec4 v_color;
out vec4 o_color;
void main() { o_color = v_color; }
"""
_TRIANGLES = np.array([
    # front-facing red, half transparent, near
    [-0.8, -0.8, 0.0, 1, 0, 0, 0.5], [0.8, -0.8, 0.0, 1, 0, 0, 0.5], [0.0, 0.8, 0.0, 1, 0, 0, 0.5],
    # green behind it: hidden where the red one is in front
    [-1.0, -0.2, 0.5, 0, 1, 0, 1], [1.0, -0.2, 0.5, 0, 1, 0, 1], [0.0, 1.0, 0.5, 0, 1, 0, 1],
    # back-facing white: culled
    [-1.0, -1.0, -0.5, 1, 1, 1, 1], [0.0, 1.0, -0.5, 1, 1, 1, 1], [1.0, -1.0, -0.5, 1, 1, 1, 1],
], np.float32)


class KnownPicture:
    SIZE = 32

    def __init__(self, gl: moderngl.Context):
        self.gl = gl
        self.color = gl.texture((self.SIZE, self.SIZE), 4)
        self.depth = gl.depth_texture((self.SIZE, self.SIZE))
        self.fbo = gl.framebuffer([self.color], self.depth)
        self.program = gl.program(vertex_shader=_TRIANGLE_VS, fragment_shader=_TRIANGLE_FS)
        self.vbo = gl.buffer(_TRIANGLES.tobytes())
        self.vao = gl.vertex_array(self.program, [(self.vbo, "3f 4f", "a_position", "a_color")])
        self.sampled = gl.texture((4, 4), 4)

    def set_host_state(self) -> None:
        """Non-default state set once, as a moderngl application would."""
        gl = self.gl
        self.fbo.use()
        gl.enable_only(moderngl.DEPTH_TEST | moderngl.BLEND | moderngl.CULL_FACE)
        gl.blend_func = moderngl.SRC_ALPHA, moderngl.ONE_MINUS_SRC_ALPHA
        gl.depth_func = "<"
        gl.front_face = "ccw"
        gl.viewport = (2, 2, self.SIZE - 4, self.SIZE - 4)
        self.sampled.use(location=3)

    def draw(self) -> np.ndarray:
        """Draws into the framebuffer bound by set_host_state, relying on the state set there."""
        self.fbo.clear(0.0, 0.0, 1.0, 1.0, depth=1.0, viewport=(0, 0, self.SIZE, self.SIZE))
        self.vao.render(moderngl.TRIANGLES)
        return np.frombuffer(self.color.read(), np.uint8).reshape(self.SIZE, self.SIZE, 4).copy()

    def release(self) -> None:
        for obj in (self.vao, self.vbo, self.program, self.fbo, self.depth, self.color, self.sampled):
            obj.release()


def run_c_host(case_dir: Path) -> Tuple[bytes, Dict[str, Any]]:
    host = artefact("ANTUMBRA_CROSSCHECK_HOST", "the C++ cross-check host")
    result = subprocess.run([str(host), str(case_dir)], capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, f"C++ host failed: {result.stderr}"
    stats = json.loads((case_dir / "c_stats.json").read_text())
    return (case_dir / "c_visibility.bin").read_bytes(), stats


def light_json(light: Optional[antumbra.Light]) -> Optional[Dict[str, Any]]:
    if light is None:
        return None
    d = light.to_abi()
    return {"type": d.type, "flags": d.flags, "position": list(d.position),
            "direction": list(d.direction), "up": list(d.up), "range": d.range,
            "spot_angle": d.spot_angle, "size": list(d.size)}


def cases() -> List[Any]:
    """Every plugin of the build, plus two test plugins whose output depends on what the
    host hands over: probe (a parameter) and scene_echo (every depth and normal bit)."""
    built = [pytest.param(("build", path.name), id=path.stem) for path in plugin_files()]
    helpers = [pytest.param(("test", f"{name}.so"), id=f"test-plugin-{name}")
               for name in ("probe", "scene_echo")]
    return built + helpers


def test_the_build_has_plugins() -> None:
    if not plugin_files():
        artefact("ANTUMBRA_PLUGIN_DIR", "the build's plugin folder")
        pytest.fail("no plugin in $ANTUMBRA_PLUGIN_DIR")


@pytest.mark.parametrize("where", cases())
def test_python_host_matches_c_host_bit_for_bit(gl: moderngl.Context, raw: Any,
                                                 ctx: antumbra.Context, where: Tuple[str, str],
                                                 tmp_path: Path) -> None:
    kind, file_name = where
    plugin_path = (artefact("ANTUMBRA_PLUGIN_DIR", "the build's plugins") / file_name
                   if kind == "build" else helper_plugin(Path(file_name).stem))
    plugin = ctx.load_plugin(plugin_path)
    light_type = pick_light(plugin)
    test_scene = default_scene(WIDTH, HEIGHT)
    host = ModernglHost(gl, raw, WIDTH, HEIGHT)
    picture = KnownPicture(gl)
    try:
        host.draw(test_scene)
        scene = ctx.create_scene()
        meshes = [scene.add_mesh(p, i, label=f"mesh{k}") for k, (p, i) in enumerate(test_scene.meshes)]
        for mesh, model in test_scene.instances:
            scene.add_instance(meshes[mesh], model)
        light_desc = light_for(light_type)
        light = scene.add_light(light_desc) if light_desc is not None else None
        frame = antumbra.Frame(
            view=test_scene.view, projection=test_scene.projection, viewport=VIEWPORT,
            depth_texture=host.depth_stencil, output_texture=host.output,
            normal_texture=host.normals, depth_stencil=host.depth_stencil, stencil_mask=0xFF)

        for variant, values in parameter_variants(plugin):
            case_dir = tmp_path / variant.replace("=", "_")
            case_dir.mkdir()
            technique = ctx.create_technique(plugin)
            for name, value in values.items():
                technique.params[name] = value
            host.clear_output(OUTPUT_CLEAR)

            picture.set_host_state()
            expected_picture = picture.draw()
            before = snapshot(raw)
            stats = technique.render(scene, light, frame, stats=True)
            after = snapshot(raw)
            assert differences(before, after) == {}, f"{plugin.name}: GL state changed"
            assert np.array_equal(picture.draw(), expected_picture), \
                f"{plugin.name} [{variant}]: moderngl draws differently after the call"

            python_bytes = host.output_bytes()
            (case_dir / "depth.bin").write_bytes(host.depth_bytes())
            (case_dir / "normals.bin").write_bytes(host.normal_bytes())
            (case_dir / "py_visibility.bin").write_bytes(python_bytes)
            (case_dir / "case.json").write_text(json.dumps({
                "plugin": plugin.info.path, "width": WIDTH, "height": HEIGHT,
                "params": [[p.id, p.to_abi(technique.params[p.name])] for p in plugin.parameters],
                "meshes": [{"positions": p.reshape(-1).tolist(), "indices": i.reshape(-1).tolist()}
                           for p, i in test_scene.meshes],
                "instances": [{"mesh": m, "flags": 0, "model": matrices.to_column_major(model).tolist()}
                              for m, model in test_scene.instances],
                "light": light_json(light_desc),
                "view": matrices.to_column_major(test_scene.view).tolist(),
                "projection": matrices.to_column_major(test_scene.projection).tolist(),
                "viewport": list(VIEWPORT), "depth_range": 0, "depth_format": "D24S8",
                "depth_filter": "nearest", "normals": True, "normal_filter": "nearest",
                "stencil_mask": 0xFF, "output_clear": OUTPUT_CLEAR,
            }, indent=1))
            c_bytes, c_stats = run_c_host(case_dir)

            visibility = np.frombuffer(python_bytes, np.float32).reshape(HEIGHT, WIDTH)
            c_visibility = np.frombuffer(c_bytes, np.float32).reshape(HEIGHT, WIDTH)
            mismatched = int(np.count_nonzero(visibility.view(np.uint32) != c_visibility.view(np.uint32)))
            assert python_bytes == c_bytes, \
                f"{plugin.name} [{variant}]: {mismatched} of {WIDTH * HEIGHT} pixels differ from the C++ host"
            # The ABI's promises, seen from Python: nothing written outside the viewport,
            # values in [0, 1] inside it.
            x, y, w, h = VIEWPORT
            outside = np.ones_like(visibility, bool)
            outside[y:y + h, x:x + w] = False
            assert np.all(visibility[outside] == np.float32(OUTPUT_CLEAR))
            inside = visibility[y:y + h, x:x + w]
            assert np.all((inside >= 0.0) & (inside <= 1.0))
            assert stats is not None
            assert stats["pass_count"] == c_stats["pass_count"]
            assert stats["draw_calls"] == c_stats["draw_calls"]
            assert [(p["name"], p["draw_calls"], p["primitives"]) for p in stats["passes"]] == \
                [(p["name"], p["draw_calls"], p["primitives"]) for p in c_stats["passes"]]
            technique.close()
    finally:
        picture.release()
        host.release()


def test_probe_level_reaches_the_plugin(gl: moderngl.Context, raw: Any, ctx: antumbra.Context,
                                        probe: antumbra.Plugin) -> None:
    """A parameter set from Python is what the plugin renders with (probe writes `level`)."""
    host = ModernglHost(gl, raw, 32, 24)
    try:
        scene = ctx.create_scene()
        p, i = default_scene(32, 24).meshes[1]
        scene.add_instance(scene.add_mesh(p, i))
        light = scene.add_light(antumbra.Light.directional((0, -1, 0)))
        technique = ctx.create_technique(probe)
        frame = antumbra.Frame(np.identity(4), np.identity(4), (0, 0, 32, 24),
                               depth_texture=host.depth_stencil, output_texture=host.output)
        for level in (0.0, 0.375, 1.0):
            technique.params["level"] = level
            technique.render(scene, light, frame)
            assert np.all(ctx.read_red(host.output) == np.float32(level))
    finally:
        host.release()
