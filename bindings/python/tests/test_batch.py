"""Technique.render_lights, the per-light cache and its budget, from Python: a batch
writes each light's single-render mask, lights A, A, B, A report cached 0, 1, 0, 1, a
budget below one map evicts and still renders the same mask, and bad batches raise the
library's error with its message."""
from __future__ import annotations

from typing import List, Tuple

import moderngl
import numpy as np
import pytest

import antumbra
from antumbra import matrices, shapes
from conftest import artefact

W, H = 96, 64


@pytest.fixture
def loaded(ctx: antumbra.Context) -> antumbra.Context:
    ctx.scan_plugins(artefact("ANTUMBRA_PLUGIN_DIR", "the build's plugins"))
    return ctx


def camera() -> Tuple[np.ndarray, np.ndarray]:
    return matrices.look_at((0.0, 5.0, 4.0), (0.0, 0.0, 0.0)), matrices.perspective(0.9, W / H, 0.5, 30.0)


def two_spots(ctx: antumbra.Context) -> Tuple[antumbra.Scene, List[antumbra.SceneLight]]:
    scene = ctx.create_scene()
    scene.add_instance(scene.add_mesh(*shapes.plane(4.0), label="ground"))
    box = scene.add_mesh(*shapes.box(0.3, 0.3, 0.3), label="box")
    scene.add_instance(box, matrices.translation(-1.2, 0.6, 0.0))
    scene.add_instance(box, matrices.translation(1.2, 0.6, 0.0))
    a = scene.add_light(antumbra.Light.spot((-1.2, 2.5, 0.0), (0.0, -1.0, 0.0), 0.4))
    b = scene.add_light(antumbra.Light.spot((1.2, 2.5, 0.0), (0.0, -1.0, 0.0), 0.4))
    sun = scene.add_light(antumbra.Light.directional((0.3, -1.0, 0.2)))
    return scene, [a, b, sun]


def test_a_batch_writes_the_single_render_masks(gl: moderngl.Context, loaded: antumbra.Context) -> None:
    scene, lights = two_spots(loaded)
    view, projection = camera()
    with antumbra.Targets(loaded, W, H) as targets, loaded.create_technique("shadowmap") as single, \
            loaded.create_technique("shadowmap") as batched:
        targets.render_depth(scene, view, projection)
        frame = targets.frame(view, projection)
        expected = []
        for light in lights:
            single.render(scene, light, frame)
            expected.append(targets.read_output().copy())
        assert not np.array_equal(expected[0], expected[1]), "the two spots light different places"
        outputs = [gl.texture((W, H), 1, dtype="f4") for _ in lights]
        for t in outputs:
            t.write(np.full((H, W), -3.0, np.float32).tobytes())
        report = batched.render_lights(scene, lights, frame, outputs=[t.glo for t in outputs])
        for i, t in enumerate(outputs):
            got = np.frombuffer(t.read(), np.float32).reshape(H, W)
            assert np.array_equal(got, expected[i]), f"light {i}"
        assert [r["light_id"] for r in report] == [light.id for light in lights]
        assert [r["result"] for r in report] == ["ran", "ran", "ran"]
        again = batched.render_lights(scene, lights, frame, outputs=[t.glo for t in outputs])
        assert [r["result"] for r in again] == ["cached", "cached", "cached"]

        # A moderngl texture array has mutable storage: refused, naming the fix.
        array = gl.texture_array((W, H, 3), 1, dtype="f4")
        with pytest.raises(antumbra.MissingTargetError, match="glTextureStorage3D"):
            batched.render_lights(scene, lights, frame, array_texture=array.glo)
        with pytest.raises(antumbra.InvalidArgumentError, match=r"lights\[1\] repeats lights\[0\]"):
            batched.render_lights(scene, [lights[0], lights[0]], frame, outputs=[outputs[0].glo, outputs[1].glo])
        with pytest.raises(ValueError, match="one per light"):
            batched.render_lights(scene, lights, frame, outputs=[outputs[0].glo])
        for t in outputs:
            t.release()
        array.release()


def test_cache_per_light_budget_and_invalidation(loaded: antumbra.Context) -> None:
    scene, (a, b, sun) = two_spots(loaded)
    view, projection = camera()
    with antumbra.Targets(loaded, W, H) as targets, loaded.create_technique("shadowmap") as tech, \
            loaded.create_technique("shadowmap") as tight:
        targets.render_depth(scene, view, projection)
        frame = targets.frame(view, projection)
        cached = [tech.render(scene, light, frame, stats=True)["cached"] for light in (a, a, b, a)]
        assert cached == [False, True, False, True]
        info = tech.cache_info()
        assert info["per_light"] and info["entries"] == 2 and info["hits"] == 2 and info["misses"] == 2

        tech.invalidate(scene, a)
        assert tech.render(scene, a, frame, stats=True)["cached"] is False
        assert tech.render(scene, b, frame, stats=True)["cached"] is True

        tight.set_cache_budget(1)  # below one map: made, used, evicted after each call
        for light in (a, b, a):
            tech.render(scene, light, frame)
            expected = targets.read_output().copy()
            assert tight.render(scene, light, frame, stats=True)["cached"] is False
            assert np.array_equal(targets.read_output(), expected)
        assert tight.cache_info()["evictions"] == 3 and tight.cache_info()["entries"] == 0
        with pytest.raises(ValueError):
            tight.set_cache_budget(-1)
