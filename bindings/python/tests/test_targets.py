"""antumbra.Targets: what a frame needs, made on the current context, used from moderngl
with no raw GL in the test; the depth pass; the stencil budget warning."""
from __future__ import annotations

import warnings
from typing import Any, Tuple

import moderngl
import numpy as np
import pytest

import antumbra
from antumbra import matrices, shapes
from conftest import artefact

W, H = 96, 64
SUN = (0.9, -1.0, 0.7)  # the shadow falls towards the camera
BOX_AT = (0.0, 0.6, 0.0)
BOX_HALF = 0.6


def camera() -> Tuple[np.ndarray, np.ndarray]:
    view = matrices.look_at((3.0, 4.0, 5.0), (0.0, 0.3, 0.0))
    return view, matrices.perspective(0.9, W / H, 0.5, 30.0)


@pytest.fixture
def loaded(ctx: antumbra.Context) -> antumbra.Context:
    plugins = artefact("ANTUMBRA_PLUGIN_DIR", "the build's plugins")
    ctx.scan_plugins(plugins)
    return ctx


def plane_and_box(ctx: antumbra.Context) -> antumbra.Scene:
    scene = ctx.create_scene()
    scene.add_instance(scene.add_mesh(*shapes.plane(4.0), label="ground"))
    scene.add_instance(scene.add_mesh(*shapes.box(BOX_HALF, BOX_HALF, BOX_HALF), label="box"),
                       matrices.translation(*BOX_AT))
    return scene


def world_points(depth: np.ndarray, view: np.ndarray, projection: np.ndarray) -> np.ndarray:
    """World position of every pixel's depth (NaN where nothing was drawn)."""
    ys, xs = np.mgrid[0:H, 0:W]
    ndc = np.stack([(xs + 0.5) / W * 2 - 1, (ys + 0.5) / H * 2 - 1, depth * 2 - 1,
                    np.ones_like(depth)], axis=-1)
    world = ndc @ np.linalg.inv(projection @ view).T
    points = world[..., :3] / world[..., 3:]
    points[depth >= 1.0] = np.nan
    return points


def in_box_shadow(points: np.ndarray) -> np.ndarray:
    """Whether the segment from each point towards the sun crosses the box (slab test)."""
    to_light = -np.asarray(SUN) / np.linalg.norm(SUN)
    lo = np.asarray(BOX_AT) - BOX_HALF
    hi = np.asarray(BOX_AT) + BOX_HALF
    with np.errstate(divide="ignore", invalid="ignore"):
        t0, t1 = (lo - points) / to_light, (hi - points) / to_light
    near = np.max(np.minimum(t0, t1), axis=-1)
    far = np.min(np.maximum(t0, t1), axis=-1)
    return (far >= np.maximum(near, 1e-4)) & ~np.isnan(points[..., 0])


def test_targets_render_volumes_from_moderngl_with_no_raw_gl(gl: moderngl.Context,
                                                              loaded: antumbra.Context) -> None:
    scene = plane_and_box(loaded)
    sun = scene.add_light(antumbra.Light.directional(SUN))
    view, projection = camera()
    with antumbra.Targets(loaded, W, H) as targets, loaded.create_technique("volumes") as tech:
        targets.render_depth(scene, view, projection)
        depth = targets.read_depth()
        # The depth pass drew the scene: every covered pixel lies on the ground or the box.
        points = world_points(depth, view, projection)
        covered = ~np.isnan(points[..., 0])
        assert covered.mean() > 0.5
        on_ground = np.abs(points[..., 1]) < 2e-3
        local = np.abs(points - np.asarray(BOX_AT))
        on_box = np.abs(local.max(axis=-1) - BOX_HALF) < 2e-3
        assert np.all((on_ground | on_box)[covered])
        assert on_box.sum() > 200 and on_ground.sum() > 1000

        # moderngl sees the output by GL name, like any of its own textures.
        mask = gl.external_texture(targets.output.glo, targets.size, 1, 0, "f4")
        mask.write(np.full((H, W), 0.25, np.float32).tobytes())
        tech.render(scene, sun, targets.frame(view, projection))
        visibility = np.frombuffer(mask.read(), np.float32).reshape(H, W)
        assert np.array_equal(visibility, targets.read_output())

        # Against the exact answer for this scene: shadowed where the ray to the sun hits
        # the box (the box's own sunlit faces excepted by the tie rule: compare the ground).
        truth = in_box_shadow(points)
        compared = covered & on_ground
        wrong = (visibility[compared] < 0.5) != truth[compared]
        assert truth[compared].mean() > 0.05, "the test scene must have a shadow"
        assert wrong.mean() < 0.01, f"{wrong.sum()} of {compared.sum()} ground pixels differ"

        # The framebuffer serves a moderngl depth pass too, with its viewport set.
        framebuffer = targets.moderngl_framebuffer(gl)
        assert framebuffer.viewport == (0, 0, W, H)


def test_render_depth_restores_the_gl_state(gl: moderngl.Context, loaded: antumbra.Context) -> None:
    scene = plane_and_box(loaded)
    view, projection = camera()
    own = gl.simple_framebuffer((8, 8))
    own.use()
    own.viewport = (1, 2, 5, 6)
    gl.enable_only(moderngl.BLEND | moderngl.CULL_FACE)
    with antumbra.Targets(loaded, W, H, stencil=False, normals=True) as targets:
        targets.render_depth(scene, view, projection)
        normals = loaded.read_red(targets.normals)  # x of the world normal
        assert np.any(np.abs(normals) > 0.5), "the normals target was written"
    assert gl.fbo.glo == own.glo and gl.fbo.viewport == (1, 2, 5, 6)
    assert gl.viewport == (1, 2, 5, 6)
    own.release()


def open_bowl_scene(ctx: antumbra.Context) -> antumbra.Scene:
    """An open sphere (a bowl with its bottom cut away) over the ground: a light ray
    through it crosses two of its surfaces."""
    scene = ctx.create_scene()
    scene.add_instance(scene.add_mesh(*shapes.plane(4.0), label="ground"))
    bowl = scene.add_mesh(*shapes.uv_sphere(0.7, 10, 16, open_rings=2), label="bowl")
    assert not bowl.info.closed
    scene.add_instance(bowl, matrices.translation(0.0, 1.2, 0.0))
    return scene


def shadowed_fraction(ctx: antumbra.Context, stencil_mask: int) -> Tuple[float, Any]:
    scene = open_bowl_scene(ctx)
    sun = scene.add_light(antumbra.Light.directional((0.0, -1.0, 0.0)))
    view, projection = camera()
    with antumbra.Targets(ctx, W, H) as targets, ctx.create_technique("volumes") as tech:
        targets.render_depth(scene, view, projection)
        frame = targets.frame(view, projection)
        frame.stencil_mask = stencil_mask
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            tech.render(scene, sun, frame)
        mask = targets.read_output()
    return float((mask < 0.5).mean()), caught


def test_the_stencil_warning_fires_for_one_bit_on_an_open_mesh_and_not_for_eight(
        loaded: antumbra.Context) -> None:
    loaded.log_messages.clear()
    fraction_8, caught_8 = shadowed_fraction(loaded, 0xFF)
    assert [w for w in caught_8 if issubclass(w.category, antumbra.StencilBitsWarning)] == []
    assert not any("stencil bit" in text for _, text in loaded.log_messages)

    fraction_1, caught_1 = shadowed_fraction(loaded, 0x01)
    stencil = [w for w in caught_1 if issubclass(w.category, antumbra.StencilBitsWarning)]
    assert len(stencil) == 1
    text = str(stencil[0].message)
    # The bowl stacks 2 deep (its near and far walls), the ground 1: 3 in all.
    assert text == ("antumbra_technique_render: technique 'volumes' counts in 1 stencil bit "
                    "(frame->stencil_mask 0x1), too few for this scene: its casters may stack "
                    "3 deep along a light ray, and a count that reaches 2 reads as lit; grant "
                    "at least 2 bits (0x3)")
    # The library logged the same text, once, as a warning; it points at the caller's line.
    assert [(lvl, t) for lvl, t in loaded.log_messages if t == text] == \
        [(antumbra.LogLevel.WARNING, text)]
    assert stencil[0].filename.endswith("test_targets.py")
    # And the warning is deserved: with one bit the bowl's shadow is lost.
    assert fraction_8 > 0.01
    assert fraction_1 < fraction_8 / 2


def test_targets_refuse_bad_sizes_and_close_twice(loaded: antumbra.Context) -> None:
    with pytest.raises(ValueError, match=r"^Targets size must be positive, not 0x4$"):
        antumbra.Targets(loaded, 0, 4)
    with pytest.raises(ValueError, match="output_format must be one of r32f, r16f, r8"):
        antumbra.Targets(loaded, 4, 4, output_format="rgba8")
    targets = antumbra.Targets(loaded, 4, 4)
    targets.close()
    targets.close()
    with pytest.raises(antumbra.ClosedError):
        targets.frame(np.identity(4), np.identity(4))


def test_a_closed_mesh_counts_half_its_layers_unless_the_light_is_inside(
        loaded: antumbra.Context) -> None:
    """One closed box, one granted bit: from outside, a ray to the light crosses one
    light-facing face (1 < 2: no warning); from inside (a room), every face casts and a
    ray may cross two (warns)."""
    scene = loaded.create_scene()
    scene.add_instance(scene.add_mesh(*shapes.box(2.0, 2.0, 2.0), label="room"))
    outside = scene.add_light(antumbra.Light.point((0.5, 6.0, 0.3)))
    inside = scene.add_light(antumbra.Light.point((0.5, 1.0, 0.3)))
    view = matrices.look_at((1.0, 0.5, 1.5), (0.0, -1.0, 0.0))  # inside the room
    projection = matrices.perspective(1.2, W / H, 0.1, 30.0)
    with antumbra.Targets(loaded, W, H) as targets, loaded.create_technique("volumes") as tech:
        targets.render_depth(scene, view, projection)
        frame = targets.frame(view, projection)
        frame.stencil_mask = 0x01
        for light, warns in ((outside, False), (inside, True)):
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                tech.render(scene, light, frame)
            stencil = [w for w in caught if issubclass(w.category, antumbra.StencilBitsWarning)]
            assert len(stencil) == (1 if warns else 0), [str(w.message) for w in caught]
            if warns:
                assert "may stack 2 deep" in str(stencil[0].message)
