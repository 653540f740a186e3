#!/usr/bin/env python3
"""Turns an antumbra-bench results.json into the tables of docs/benchmarks.md.

    benchmark_tables.py RESULTS.json [MODEL1_SCENE MODEL2_SCENE]

Prints, in Markdown: the thesis's Table 3.1 as cost ratios beside ours for the two scenes
named (default: spot and bunny_closed_144k, the counterparts of the thesis's 8,793- and
157,740-triangle models), then every configuration per scene and light. Ratios are frame
time / the `none` frame time of the same view and light in the same run, averaged over
the views measured (the spread over views in brackets); errors are averaged the same way.
"""
import json
import sys
from collections import OrderedDict

# Thesis Table 3.1, frames per second (model 1, model 2).
THESIS_FPS = OrderedDict([
    ("no shadow (control)", (1381.9, 345.6)),
    ("shadow map 256", (825.7, 175.3)),
    ("shadow map 1024", (810.9, 173.2)),
    ("shadow map 2048", (756.8, 170.0)),
    ("shadow map 8192", (276.3, 124.5)),
    ("shadow map 1024 + PCF 5x5", (200.9, 96.1)),
    ("shadow map 1024 + PCF 9x9", (76.1, 37.9)),
    ("shadow volumes, depth-fail", (53.7, 4.6)),
    ("shadow volumes, depth-pass", (101.1, 6.8)),
])

# Our configuration for each thesis row: (technique, settings label). The shadow-map rows
# keep our default 3x3 PCF (the sweep varies one parameter at a time); PCF rows are at our
# default 2048 resolution.
OURS = {
    "no shadow (control)": ("none", "defaults", "none"),
    "shadow map 256": ("shadowmap", "resolution=256", "256, PCF 3x3"),
    "shadow map 1024": ("shadowmap", "resolution=1024", "1024, PCF 3x3"),
    "shadow map 2048": ("shadowmap", "defaults", "2048, PCF 3x3"),
    "shadow map 8192": ("shadowmap", "resolution=8192", "8192, PCF 3x3"),
    "shadow map 1024 + PCF 5x5": ("shadowmap", "filter=pcf5", "2048, PCF 5x5"),
    "shadow map 1024 + PCF 9x9": ("shadowmap", "filter=pcf9", "2048, PCF 9x9"),
    "shadow volumes, depth-fail": ("volumes", "counting=z_fail", "silhouette, z-fail"),
    "shadow volumes, depth-pass": ("volumes", "counting=z_pass", "silhouette, z-pass"),
}


def mean(v):
    return sum(v) / len(v) if v else None


def group(records):
    g = OrderedDict()
    for r in records:
        g.setdefault((r["scene"], r["light"], r["technique"], r["label"]), []).append(r)
    return g


def figure(rs):
    ratios = [r["ratio_to_none"] for r in rs]
    mis = [r["error"]["misclassified"] for r in rs if r["error"]["misclassified"] is not None]
    mae = [r["error"]["mae"] for r in rs if r["error"]["mae"] is not None]
    return {
        "ratio": mean(ratios), "lo": min(ratios), "hi": max(ratios),
        "mis": None if not mis else 100.0 * mean(mis),
        "mae": mean(mae),
        "samples": mean([r["samples_passed"] for r in rs]),
        "memory": max(r["gpu_memory_bytes"] for r in rs),
        "passes": rs[0]["passes"], "draws": rs[0]["draw_calls"], "views": len(rs),
    }


def cell(f):
    if f is None:
        return "-"
    return f"{f['ratio']:.2f} ({f['lo']:.2f}-{f['hi']:.2f})"


def err(f):
    if f is None or f["mis"] is None:
        return "-"
    return f"{f['mis']:.3f} %"


def main():
    path = sys.argv[1]
    model1 = sys.argv[2] if len(sys.argv) > 2 else "spot"
    model2 = sys.argv[3] if len(sys.argv) > 3 else "bunny_closed_144k"
    with open(path) as f:
        data = json.load(f)
    g = group(data["records"])
    lights = []
    for (scene, light, _, _) in g:
        if light not in lights:
            lights.append(light)
    print(f"Renderer: `{data['renderer']}`\n")
    has_models = any(k[0] in (model1, model2) for k in g)
    for light in [l for l in lights if l in ("directional", "spot") and has_models]:
        print(f"#### Thesis Table 3.1 beside ours: {light} light\n")
        print(f"| thesis configuration | ours | thesis, model 1 (8,793 tris) | ours, {model1} | misclassified | "
              f"thesis, model 2 (157,740 tris) | ours, {model2} | misclassified |")
        print("|---|---|---|---|---|---|---|---|")
        for row, (fps1, fps2) in THESIS_FPS.items():
            tech, label, ours = OURS[row]
            f1 = g.get((model1, light, tech, label))
            f2 = g.get((model2, light, tech, label))
            f1 = figure(f1) if f1 else None
            f2 = figure(f2) if f2 else None
            t1 = THESIS_FPS["no shadow (control)"][0] / fps1
            t2 = THESIS_FPS["no shadow (control)"][1] / fps2
            print(f"| {row} | {ours} | {t1:.2f} | {cell(f1)} | {err(f1)} | {t2:.2f} | {cell(f2)} | {err(f2)} |")
        print()
    for scene in OrderedDict.fromkeys(k[0] for k in g):
        for light in lights:
            keys = [k for k in g if k[0] == scene and k[1] == light]
            if not keys:
                continue
            print(f"#### {scene}, {light} light\n")
            print("| technique | settings | x none (views) | misclassified | MAE | fragments | passes | draws | GPU memory |")
            print("|---|---|---|---|---|---|---|---|---|")
            for k in keys:
                f = figure(g[k])
                mae = "-" if f["mae"] is None else f"{f['mae']:.4f}"
                print(f"| {k[2]} | {k[3]} | {cell(f)} | {err(f)} | {mae} | {f['samples']:.0f} | {f['passes']} | "
                      f"{f['draws']} | {f['memory'] / 1048576:.1f} MB |")
            print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
