"""The planner through the binding: per-light decisions with their reasons, a calibration
file that changes them, execution into per-light outputs equal to what each light's
technique writes alone, reuse on the next frame, and errors with messages."""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

import antumbra
from antumbra import Light, matrices
from antumbra.shapes import box, plane

SIZE = 96


def build(ctx: antumbra.Context):
    ctx.scan_plugins()
    scene = ctx.create_scene()
    ground = scene.add_mesh(*plane(6.0))
    cube = scene.add_mesh(*box(0.5, 0.5, 0.5))
    scene.add_instance(ground)
    scene.add_instance(cube, matrices.translation(0.0, 0.5, 0.0))
    lights = {
        "sun": scene.add_light(Light.directional((-0.3, -1.0, -0.2))),
        "spot": scene.add_light(Light.spot((0.0, 4.0, 0.5), (0.0, -1.0, -0.1), 0.6, range=10.0)),
        "behind": scene.add_light(Light.point((0.0, 3.0, 9.0), range=2.0)),
        "dark": scene.add_light(Light.point((1.0, 2.0, 1.0), range=5.0, cast_shadows=False)),
        "tiny": scene.add_light(Light.sphere((0.0, 6.0, 0.0), 0.0005, range=12.0)),
    }
    view = matrices.look_at((0.0, 3.0, 6.0), (0.0, 0.0, 0.0))
    projection = matrices.perspective(0.8, 1.0, 0.1, 50.0)
    return scene, lights, view, projection


def test_plan_decides_per_light_with_reasons(ctx: antumbra.Context) -> None:
    scene, lights, view, projection = build(ctx)
    with antumbra.Targets(ctx, SIZE, SIZE) as targets:
        frame = targets.frame(view, projection)
        planner = ctx.create_planner()
        entries = {e.light_id: e for e in planner.plan(scene, frame, "exact")}
        assert entries[lights["behind"].id].action == "skip"
        assert entries[lights["behind"].id].skip_reason == "out_of_view"
        assert entries[lights["dark"].id].skip_reason == "no_shadows"
        sun = entries[lights["sun"].id]
        assert sun.action == "run" and sun.technique in ("volumes", "hybrid")  # the exact ones
        tiny = entries[lights["tiny"].id]
        assert tiny.hard_by_penumbra and 0.0 <= tiny.penumbra_pixels < 1.0
        assert len(entries) == len(lights)  # no AO entry unless asked
        report = planner.report
        assert report["model"] == "defaults" and report["policy"]["kind"] == "exact"
        assert {l["light"] for l in report["lights"]} == {l.id for l in lights.values()}
        with_ao = planner.plan(scene, frame, "exact", ambient_occlusion=True)
        assert with_ao[-1].light_id == 0 and with_ao[-1].technique == "ssao"


def test_max_error_picks_the_cheapest_within_target(ctx: antumbra.Context, tmp_path: Path) -> None:
    scene, lights, view, projection = build(ctx)
    calibration = {
        "format": "antumbra-calibration/1", "unshadowed_ms": 2.0,
        "techniques": [
            {"technique": "shadowmap", "light": "spot", "params": {"resolution": 512},
             "cost_ratio": 1.2, "misclassified": 0.004},
            {"technique": "shadowmap", "light": "spot", "params": {"resolution": 2048},
             "cost_ratio": 1.6, "misclassified": 0.0004},
            {"technique": "volumes", "light": "spot", "cost_ratio": 5.0, "misclassified": 0.0},
        ],
    }
    path = tmp_path / "calibration.json"
    path.write_text(json.dumps(calibration))
    with antumbra.Targets(ctx, SIZE, SIZE) as targets:
        frame = targets.frame(view, projection)
        planner = ctx.create_planner(path)
        spot = lights["spot"]
        [loose] = planner.plan(scene, frame, "max_error", lights=[spot], max_misclassified=0.01)
        assert (loose.technique, loose.params.get("resolution")) == ("shadowmap", 512.0)
        assert loose.predicted_ms == pytest.approx(0.4)
        [tight] = planner.plan(scene, frame, "max_error", lights=[spot], max_misclassified=0.001)
        assert (tight.technique, tight.params.get("resolution")) == ("shadowmap", 2048.0)
        [exact] = planner.plan(scene, frame, "max_error", lights=[spot], max_misclassified=0.0001)
        assert exact.technique == "volumes"
        [budget] = planner.plan(scene, frame, "budget_ms", lights=[spot], budget_ms=1.5)
        assert budget.params.get("resolution") == 2048.0  # 1.2 ms fits, 8 ms does not
        [small] = planner.plan(scene, frame, "budget_ms", lights=[spot], budget_ms=1.0)
        assert small.params.get("resolution") == 512.0    # 1.2 ms does not fit
        assert planner.report["model"] == str(path)

    path.write_text(json.dumps({"format": "antumbra-calibration/1", "unshadowed_ms": 1.0,
                                "techniques": [{"technique": "shadowmap", "light": "spot"}]}))
    with pytest.raises(antumbra.OutOfRangeError, match=r"techniques\[0\]\.cost_ratio"):
        ctx.create_planner(path)
    with pytest.raises(antumbra.NotFoundError):
        ctx.create_planner(tmp_path / "missing.json")


def test_a_measured_control_is_never_planned_and_relative_targets(ctx: antumbra.Context, tmp_path: Path) -> None:
    """With a calibration the control `none` has a known error and costs nothing: it must
    still never be the technique of a skipped light (it writes 1 beyond the reach) nor of
    a hard-by-penumbra lamp (it draws no shadow). Relative targets are added to the most
    accurate configuration's error."""
    scene, lights, view, projection = build(ctx)
    lights["panel"] = scene.add_light(Light.sphere((0.0, 3.0, 0.0), 0.8, range=12.0))
    calibration = {"format": "antumbra-calibration/1", "unshadowed_ms": 1.0, "techniques": [
        {"technique": "none", "light": t, "cost_ratio": 1.0, "misclassified": 0.1, "mae": 0.1}
        for t in ("directional", "spot", "point", "sphere")] + [
        {"technique": "arealight", "light": "sphere", "params": {"samples": 64}, "cost_ratio": 40.0, "mae": 0.030},
        {"technique": "arealight", "light": "sphere", "params": {"samples": 16}, "cost_ratio": 12.0, "mae": 0.034},
        {"technique": "pcss", "light": "sphere", "cost_ratio": 3.0, "mae": 0.045},
    ]}
    path = tmp_path / "calibration.json"
    path.write_text(json.dumps(calibration))
    with antumbra.Targets(ctx, SIZE, SIZE) as targets:
        frame = targets.frame(view, projection)
        planner = ctx.create_planner(path)
        entries = {e.light_id: e for e in planner.plan(scene, frame, "max_error", max_mae=0.01)}
        assert entries[lights["behind"].id].action == "skip"
        assert entries[lights["behind"].id].technique != "none"
        tiny = entries[lights["tiny"].id]
        assert tiny.hard_by_penumbra and tiny.technique == "pcss"  # the cheapest that draws a shadow
        panel = entries[lights["panel"].id]
        assert not panel.hard_by_penumbra
        # Absolute: nothing is within 0.01, so the most accurate.
        assert (panel.technique, panel.params.get("samples")) == ("arealight", 64.0)
        by_id = {e.light_id: e for e in planner.plan(scene, frame, "max_error", max_mae=0.005,
                                                      relative_targets=True)}
        # Relative: within 0.030 + 0.005, so 16 samples at 12x, not 64 at 40x.
        panel = by_id[lights["panel"].id]
        assert (panel.technique, panel.params.get("samples")) == ("arealight", 16.0)
        by_id = {e.light_id: e for e in planner.plan(scene, frame, "max_error", max_mae=0.02, max_misclassified=0.0005,
                                                      relative_targets=True)}
        assert by_id[lights["panel"].id].technique == "pcss"  # 0.045 <= 0.030 + 0.02
        assert by_id[lights["spot"].id].technique in ("volumes", "hybrid")  # exact: + 0 stays absolute


def test_the_defaults_move_along_a_declared_sample_count(ctx: antumbra.Context) -> None:
    """Without a calibration a technique's declared defaults are one configuration; where
    they are predicted over the target, the planner tries the values a parameter flagged
    SAMPLE_COUNT declares (arealight's samples), scaled as docs/planner.md documents: the
    error falls like (n / 16)^-0.044, never below 0.91 of the default's, the cost grows with n.
    So the most accurate is 256 samples (the floor's first value; 1024 costs more for the
    same error), a target the defaults meet keeps them, and a hard-by-penumbra lamp never
    gets an extrapolated count."""
    scene, lights, view, projection = build(ctx)
    panel = scene.add_light(Light.sphere((0.0, 3.0, 0.0), 0.8, range=12.0))
    samples = ctx.plugin("arealight").parameter("samples")
    assert samples.sample_count and not ctx.plugin("pcss").parameter("filter_samples").sample_count
    with antumbra.Targets(ctx, SIZE, SIZE) as targets:
        frame = targets.frame(view, projection)
        planner = ctx.create_planner()
        [best] = planner.plan(scene, frame, "exact", lights=[panel])
        assert (best.technique, best.params["samples"]) == ("arealight", 256.0)
        # The declared defaults' prediction is the floor's over 0.91: a target just above it
        # is met by the cheapest configuration at the defaults' own error.
        declared = best.predicted_error / 0.91
        [met] = planner.plan(scene, frame, "max_error", lights=[panel], max_mae=declared * 1.001)
        assert met.params.get("samples", 16.0) == 16.0 and met.predicted_error == pytest.approx(declared)
        assert met.predicted_ms < best.predicted_ms
        # Between the floor and the defaults: 64 samples, (64 / 16)^-0.044 = 0.941 of the defaults.
        [more] = planner.plan(scene, frame, "max_error", lights=[panel], max_mae=declared * 0.95)
        assert (more.technique, more.params["samples"]) == ("arealight", 64.0)
        assert more.predicted_error == pytest.approx(declared * 4.0 ** -0.044)
        # Below the floor nothing is predicted within: the most accurate, reported unmet.
        [over] = planner.plan(scene, frame, "max_error", lights=[panel], max_mae=best.predicted_error * 0.99)
        assert (over.technique, over.params["samples"]) == ("arealight", 256.0)
        assert "no configuration within the target" in planner.report["lights"][0]["why"]
        [tiny] = planner.plan(scene, frame, "max_error", lights=[lights["tiny"]], max_mae=0.001)
        assert tiny.hard_by_penumbra and tiny.params.get("samples", 16.0) == 16.0


def test_penumbrae_that_fall_on_the_same_screen_count_once(ctx: antumbra.Context) -> None:
    """penumbra_screen unites the bands of all casters on a coarse screen grid: a second
    caster in the same place as the first (its penumbra on the same pixels) adds far less
    than its own coverage. The per-caster sum counted it twice (2 x, or the cap)."""
    scene, lights, view, projection = build(ctx)
    wide = scene.add_light(Light.sphere((0.0, 3.0, 0.0), 0.8, range=12.0))
    with antumbra.Targets(ctx, SIZE, SIZE) as targets:
        frame = targets.frame(view, projection)
        planner = ctx.create_planner()

        def coverage() -> float:
            planner.plan(scene, frame, "exact", lights=[wide])
            return planner.report["lights"][0]["penumbra_screen"]

        one = coverage()
        scene.add_instance(scene.add_mesh(*box(0.5, 0.5, 0.5)), matrices.translation(0.0, 0.5, 0.0))
        two = coverage()
        assert 0.01 < one < 0.5
        assert one <= two < 1.5 * one  # 1.30 measured; the sum: 2.0


def test_soft_error_follows_the_penumbra_on_screen(ctx: antumbra.Context, tmp_path: Path) -> None:
    """A calibration measured at some penumbra coverages (penumbra_screen) predicts a soft
    light's error from its own coverage: interpolated between the coverages measured (on
    log-log axes), no less than the narrowest's, in proportion beyond the widest. So under one MAE target a light
    with narrow penumbrae gets few samples and one with wide penumbrae many."""
    scene, lights, view, projection = build(ctx)
    narrow = scene.add_light(Light.sphere((0.0, 3.0, 0.0), 0.05, range=12.0))
    wide = scene.add_light(Light.sphere((0.0, 3.0, 0.0), 0.8, range=12.0))
    points = {4: [(0.01, 0.004), (0.1, 0.03)], 64: [(0.01, 0.001), (0.1, 0.008)]}
    cost = {4: 3.0, 64: 40.0}
    calibration = {"format": "antumbra-calibration/1", "unshadowed_ms": 1.0, "techniques": [
        {"technique": "arealight", "light": "sphere", "params": {"samples": n}, "cost_ratio": cost[n], "mae": e,
         "penumbra_screen": w} for n, pts in points.items() for w, e in pts]}
    path = tmp_path / "calibration.json"
    path.write_text(json.dumps(calibration))

    def predicted(samples: int, width: float) -> float:
        # The worst error at each measured coverage, log-log interpolated between them; the
        # narrowest's below them, in proportion beyond the widest (plan_decide.hpp).
        (w0, e0), (w1, e1) = sorted(points[samples])
        e1 = max(e0, e1)
        if width <= w0:
            return e0
        if width >= w1:
            return e1 * width / w1
        return e0 * (e1 / e0) ** (math.log(width / w0) / math.log(w1 / w0))

    with antumbra.Targets(ctx, SIZE, SIZE) as targets:
        frame = targets.frame(view, projection)
        planner = ctx.create_planner(path)
        planner.plan(scene, frame, "max_error", lights=[narrow, wide], max_mae=0.01)
        entries = planner.entries
        report = {l["light"]: l for l in planner.report["lights"]}
        widths = [report[narrow.id]["penumbra_screen"], report[wide.id]["penumbra_screen"]]
        assert 0.0 < widths[0] < widths[1]
        for entry, width in zip(entries, widths):
            chosen = int(entry.params["samples"])
            assert entry.predicted_error == pytest.approx(predicted(chosen, width))
            # The cheapest within the target, or the most accurate when none is.
            within = [n for n in (4, 64) if predicted(n, width) <= 0.01]
            assert chosen == (min(within, key=cost.get) if within else 64)
        # The fixture's lights straddle the point where 4 samples stop being enough.
        assert predicted(4, widths[0]) <= 0.01 < predicted(4, widths[1])
        assert [int(e.params["samples"]) for e in entries] == [4, 64]


def test_execute_writes_what_each_technique_writes_and_reuses(ctx: antumbra.Context) -> None:
    scene, lights, view, projection = build(ctx)
    order = [lights["sun"], lights["spot"], lights["behind"]]
    with antumbra.Targets(ctx, SIZE, SIZE) as targets:
        targets.render_depth(scene, view, projection)
        frame = targets.frame(view, projection)
        outputs = [antumbra.Targets(ctx, SIZE, SIZE, stencil=False) for _ in order]
        planner = ctx.create_planner()
        planner.plan(scene, frame, "exact", lights=order)
        entries = planner.execute(scene, frame, [o.output for o in outputs])
        assert all(e.executed for e in entries)
        assert entries[2].action == "skip" and entries[2].pass_count <= 1
        # Each output equals a fresh technique of the planned kind rendering that light.
        for light, entry, out in zip(order, entries, outputs):
            alone = ctx.create_technique(entry.technique)
            alone.render(scene, light, frame)
            expected = ctx.read_red(targets.output)
            got = ctx.read_red(out.output)
            assert np.array_equal(expected, got), entry
        # Nothing moved: the next frame's plan reuses the two lights that ran; with the
        # outputs kept, nothing is rendered and the outputs keep their masks.
        before = [ctx.read_red(o.output) for o in outputs]
        again = planner.plan(scene, frame, "exact", lights=order, keep_outputs=True)
        assert [e.action for e in again] == ["reuse", "reuse", "skip"]
        planner.execute(scene, frame, [o.output for o in outputs])  # records what each output holds
        executed = planner.execute(scene, frame, [o.output for o in outputs])
        assert all(e.cached and e.pass_count == 0 for e in executed)
        assert all(np.array_equal(b, ctx.read_red(o.output)) for b, o in zip(before, outputs))
        # Moving the light invalidates it: it renders again.
        lights["spot"].update(Light.spot((0.5, 4.0, 0.5), (0.0, -1.0, -0.1), 0.6, range=10.0))
        moved = planner.plan(scene, frame, "exact", lights=order, keep_outputs=True)
        assert [e.action for e in moved] == ["reuse", "run", "skip"]
        executed = planner.execute(scene, frame, [o.output for o in outputs])
        assert executed[1].pass_count > 0 and executed[0].pass_count == 0
        for o in outputs:
            o.close()


def test_bad_input_is_refused_with_a_message(ctx: antumbra.Context) -> None:
    scene, lights, view, projection = build(ctx)
    with antumbra.Targets(ctx, SIZE, SIZE) as targets:
        frame = targets.frame(view, projection)
        planner = ctx.create_planner()
        with pytest.raises(antumbra.InvalidArgumentError, match="budget_ms"):
            planner.plan(scene, frame, "budget_ms")
        with pytest.raises(antumbra.InvalidArgumentError, match=">= 0"):
            planner.plan(scene, frame, "max_error", max_mae=-1.0)
        with pytest.raises(antumbra.InvalidStateError, match="nothing planned"):
            planner.execute(scene, frame, [])


def test_depth_bounds_skip_a_light_behind_every_visible_surface(ctx: antumbra.Context) -> None:
    """A point light inside the camera frustum, behind a wall that fills the view: its reach
    meets the ground's receiver box (in the frustum) and a caster stands in it, so the
    frustum keeps it; the depth buffer's tile bounds show that it reaches no surface the
    camera sees, and with depth_bounds it is skipped and runs no shadow pass, writing the
    mask the unculled technique writes. In front of the wall it runs again.

    Shown failing: with sphere_meets_visible_depth always true the skip assertions fail."""
    ctx.scan_plugins()
    scene = ctx.create_scene()
    scene.add_instance(scene.add_mesh(*plane(10.0)))
    scene.add_instance(scene.add_mesh(*box(3.0, 2.0, 0.1)), matrices.translation(0.0, 2.0, 0.0))  # the wall
    scene.add_instance(scene.add_mesh(*box(0.25, 0.25, 0.25)), matrices.translation(0.0, 0.25, -3.0))
    hidden = scene.add_light(Light.point((0.0, 1.0, -3.0), range=2.0))
    view = matrices.look_at((0.0, 1.5, 4.0), (0.0, 1.5, 0.0))
    projection = matrices.perspective(0.8, 1.0, 0.1, 50.0)
    with antumbra.Targets(ctx, SIZE, SIZE) as targets:
        targets.render_depth(scene, view, projection)
        frame = targets.frame(view, projection)
        with antumbra.Targets(ctx, SIZE, SIZE, stencil=False) as out:
            planner = ctx.create_planner()
            [frustum_only] = planner.plan(scene, frame, "exact", lights=[hidden])
            assert frustum_only.action == "run"  # the frustum alone keeps it
            [unculled] = planner.execute(scene, frame, [out.output])
            assert unculled.pass_count > 1
            kept = ctx.read_red(out.output)

            [entry] = planner.plan(scene, frame, "exact", lights=[hidden], depth_bounds=True)
            assert entry.action == "skip" and entry.skip_reason == "out_of_view"
            assert "depth" in planner.report["lights"][0]["why"]
            [executed] = planner.execute(scene, frame, [out.output])
            assert executed.executed and executed.pass_count <= 1  # the reach-only screen pass at most
            skipped_mask = ctx.read_red(out.output)
            alone = ctx.create_technique(entry.technique)
            alone.set_culling("off")
            alone.render(scene, hidden, frame)
            assert np.array_equal(ctx.read_red(targets.output), skipped_mask)  # culling changes no mask
            assert np.array_equal(kept, skipped_mask)

            # Moved in front of the wall, its reach meets the wall's visible face: it runs.
            hidden.update(Light.point((0.0, 1.0, 1.5), range=2.0))
            [front] = planner.plan(scene, frame, "exact", lights=[hidden], depth_bounds=True)
            assert front.action == "run"
            [ran] = planner.execute(scene, frame, [out.output])
            assert ran.pass_count > 1
