#!/usr/bin/env python3
"""Markdown tables of hybrid against volumes from antumbra-bench JSON files (docs/hybrid.md).

usage: hybrid_tables.py results.json [results.json ...]

Per scene, view, light and resolution: the frame time of each technique's best counting
mode over `none` (one run, so one load), their ratio, the volume pass's fragments
(`volume_fill`: every fragment the volumes cost; `volumes`: the count's writes), the
unsure pixels (the `mark` pass's samples) as a fraction of the screen, and the error.
"own ms" is each technique's frame minus `none`'s: what the technique itself costs, the
figure the frame ratio dilutes when the host's own frame dominates (llvmpipe)."""
import json
import sys


def best(records, technique):
    rs = [r for r in records if r["technique"] == technique]
    return min(rs, key=lambda r: r["frame_ms"]["median"]) if rs else None


def main(paths):
    print("| scene | view | light | size | hybrid | volumes | hybrid / volumes | own ms hybrid / volumes | volume_fill hybrid / volumes | count writes hybrid / volumes | unsure | misclassified hybrid / volumes |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for path in paths:
        groups = {}
        for r in json.load(open(path))["records"]:
            groups.setdefault((r["scene"], r["view"], r["light"], r["resolution"]), []).append(r)
        for (scene, view, light, size), rs in sorted(groups.items()):
            none = best(rs, "none")
            h, v = best(rs, "hybrid"), best(rs, "volumes")
            if not (none and h and v):
                continue
            n = none["frame_ms"]["median"]
            w, hh = map(int, size.split("x"))
            hs, vs = h.get("samples_by_pass", {}), v.get("samples_by_pass", {})
            # Without a map (point lights) the hybrid marks nothing: every surface pixel is unsure.
            unsure = "all (no map)" if "mark" not in hs else f"{100.0 * hs['mark'] / (w * hh):.1f} %"
            print(f"| {scene[:5]} | {view} | {light} | {size} | {h['frame_ms']['median'] / n:.2f}x ({h['label']}) "
                  f"| {v['frame_ms']['median'] / n:.2f}x ({v['label']}) | **{h['frame_ms']['median'] / v['frame_ms']['median']:.2f}** "
                  f"| {h['frame_ms']['median'] - n:.0f} / {v['frame_ms']['median'] - n:.0f} "
                  f"| {hs.get('volume_fill', 0) / 1e3:.0f}k / {vs.get('volume_fill', 0) / 1e3:.0f}k "
                  f"| {hs.get('volumes', 0) / 1e3:.1f}k / {vs.get('volumes', 0) / 1e3:.1f}k | {unsure} "
                  f"| {100 * h['error']['misclassified']:.3f} % / {100 * v['error']['misclassified']:.3f} % |")


if __name__ == "__main__":
    main(sys.argv[1:])
