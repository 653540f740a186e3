#!/usr/bin/env python3
"""Markdown tables of hybrid against volumes from antumbra-bench JSON files (docs/hybrid.md).

usage: hybrid_tables.py [--passes | --frame] results.json [results.json ...]

Per scene, view, light and resolution: the frame time over `none` (one run, so one load)
of the hybrid in its automatic mode (`defaults`: classify=auto), of the hybrid forced to
classify (`classify=always_classify`; its best counting mode when counting was swept too)
and of the volumes at their best counting mode; the ratios of both hybrids to the
volumes; which path auto ran in the statistics frame (the `classify` pass is there or
not); the volume pass's fragments (`volume_fill`: every fragment the volumes cost;
`volumes`: the count's writes) of the forced hybrid and the volumes; the unsure pixels
(the forced hybrid's `mark` samples) as a fraction of the screen; the error; and whether
auto's statistics frame did the volumes plugin's work ("= volumes": the same draw calls and
the same samples in every pass the two share, against the volumes at the same counting
mode, automatic) or not.
"own ms" is each technique's frame minus `none`'s: what the technique itself costs, the
figure the frame ratio dilutes when the host's own frame dominates (llvmpipe).

With --passes: a second table, per pass, of the statistics frame's timer queries (glFlush
at both ends of each pass, which llvmpipe needs; one frame, so noisy under load) for the
forced hybrid (map: the 2D map and edge map, or the cube faces and edge map; classify;
mark + volumes: the count; resolve) and the volumes (volumes: the count; resolve).

With --frame: what the volumes' frame is made of, per row: the unshadowed frame (`none`) as
a share of the volumes' frame, which no hybrid frame can go below (it draws the same host
frame, then at least its light and resolve passes), so a share above 0.7 puts the 0.7x
target out of reach even with a free map, classification and count; and, over the rows
where auto did the volumes' work exactly ("= volumes" above), the median and range of
auto / volumes: the noise of a frame ratio between identical work in that run."""
import json
import sys


def best(records, keep):
    rs = [r for r in records if keep(r)]
    return min(rs, key=lambda r: r["frame_ms"]["median"]) if rs else None


def param(r, name):
    return r.get("params_text", {}).get(name)


def configurations(paths):
    """Each file's records grouped by scene, view, light and resolution, in order."""
    for path in paths:
        groups = {}
        for r in json.load(open(path))["records"]:
            groups.setdefault((r["scene"], r["view"], r["light"], r["resolution"]), []).append(r)
        yield from sorted(groups.items())


def map_ms(gpu):
    return sum(ms for name, ms in gpu.items()
               if name in ("shadow_map", "edge_map", "cell_bounds") or name.startswith("cube_face"))


def passes_table(paths):
    print("| scene | view | light | size | always: map / classify / mark+count / resolve ms | volumes: count / resolve ms "
          "| always: map + classify vs volumes' count |")
    print("|---|---|---|---|---|---|---|")
    for (scene, view, light, size), rs in configurations(paths):
        always = best(rs, lambda r: r["technique"] == "hybrid" and param(r, "classify") == "always_classify")
        v = best(rs, lambda r: r["technique"] == "volumes")
        if not (always and v):
            continue
        g, vg = always.get("gpu_ms", {}), v.get("gpu_ms", {})
        m, c = map_ms(g), g.get("classify", 0.0)
        print(f"| {scene[:5]} | {view} | {light} | {size} | {m:.1f} / {c:.1f} / "
              f"{g.get('mark', 0.0) + g.get('volumes', 0.0):.1f} / {g.get('resolve', 0.0):.1f} "
              f"| {vg.get('volumes', 0.0):.1f} / {vg.get('resolve', 0.0):.1f} "
              f"| {m + c:.1f} vs {vg.get('volumes', 0.0):.1f} |")


def same_work_as_volumes(rs, auto):
    """Whether auto's statistics frame issued the volumes' draw calls and samples (automatic counting)."""
    same_mode = best(rs, lambda r: r["technique"] == "volumes" and param(r, "counting") in (None, "automatic"))
    if not same_mode:
        return False
    a_s, v_s = auto.get("samples_by_pass", {}), same_mode.get("samples_by_pass", {})
    return auto.get("draw_calls") == same_mode.get("draw_calls") and all(a_s[k] == v_s[k] for k in set(a_s) & set(v_s))


def frame_table(paths):
    print("| scene | view | light | size | none ms | volumes ms | none / volumes (the floor) | always / volumes |")
    print("|---|---|---|---|---|---|---|---|")
    floors, same_work = [], []
    for (scene, view, light, size), rs in configurations(paths):
        none = best(rs, lambda r: r["technique"] == "none")
        auto = best(rs, lambda r: r["technique"] == "hybrid" and param(r, "classify") in (None, "auto"))
        always = best(rs, lambda r: r["technique"] == "hybrid" and param(r, "classify") == "always_classify")
        v = best(rs, lambda r: r["technique"] == "volumes")
        if not (none and auto and always and v):
            continue
        n, vm = none["frame_ms"]["median"], v["frame_ms"]["median"]
        floors.append(n / vm)
        if same_work_as_volumes(rs, auto):
            same_work.append(auto["frame_ms"]["median"] / vm)
        print(f"| {scene[:5]} | {view} | {light} | {size} | {n:.0f} | {vm:.0f} | {n / vm:.2f} "
              f"| {always['frame_ms']['median'] / vm:.2f} |")
    if floors:
        print(f"\nnone / volumes: {min(floors):.2f}-{max(floors):.2f} over {len(floors)} rows, "
              f"{sum(f > 0.7 for f in floors)} above 0.7")
    if same_work:
        same_work.sort()
        mid = same_work[len(same_work) // 2] if len(same_work) % 2 else \
            0.5 * (same_work[len(same_work) // 2 - 1] + same_work[len(same_work) // 2])
        print(f"auto / volumes where auto did the volumes' work: median {mid:.2f}, range "
              f"{same_work[0]:.2f}-{same_work[-1]:.2f} over {len(same_work)} rows")


def main(paths):
    if paths and paths[0] == "--passes":
        passes_table(paths[1:])
        return
    if paths and paths[0] == "--frame":
        frame_table(paths[1:])
        return
    print("| scene | view | light | size | auto / volumes | auto ran | always / volumes | own ms auto / always / volumes "
          "| volume_fill always / volumes | count writes always / volumes | unsure | misclassified auto / always / volumes "
          "| auto's work |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for (scene, view, light, size), rs in configurations(paths):
        none = best(rs, lambda r: r["technique"] == "none")
        auto = best(rs, lambda r: r["technique"] == "hybrid" and param(r, "classify") in (None, "auto")
                    and param(r, "counting") in (None, "automatic"))
        always = best(rs, lambda r: r["technique"] == "hybrid" and param(r, "classify") == "always_classify")
        v = best(rs, lambda r: r["technique"] == "volumes")
        if not (none and auto and always and v):
            continue
        n, vm = none["frame_ms"]["median"], v["frame_ms"]["median"]
        am, cm = auto["frame_ms"]["median"], always["frame_ms"]["median"]
        w, hh = map(int, size.split("x"))
        hs, vs = always.get("samples_by_pass", {}), v.get("samples_by_pass", {})
        ran = "classify" if "classify" in auto.get("samples_by_pass", {}) else "volumes"
        # Without a map the hybrid marks nothing: every surface pixel is unsure.
        unsure = "all (no map)" if "classify" not in hs else f"{100.0 * hs.get('mark', 0) / (w * hh):.1f} %"
        err = lambda r: f"{100 * r['error']['misclassified']:.3f}"
        work = "= volumes" if same_work_as_volumes(rs, auto) else "other"
        print(f"| {scene[:5]} | {view} | {light} | {size} | **{am / vm:.2f}** | {ran} | {cm / vm:.2f} "
              f"| {am - n:.0f} / {cm - n:.0f} / {vm - n:.0f} "
              f"| {hs.get('volume_fill', 0) / 1e3:.0f}k / {vs.get('volume_fill', 0) / 1e3:.0f}k "
              f"| {hs.get('volumes', 0) / 1e3:.1f}k / {vs.get('volumes', 0) / 1e3:.1f}k | {unsure} "
              f"| {err(auto)} / {err(always)} / {err(v)} % | {work} |")


if __name__ == "__main__":
    main(sys.argv[1:])
