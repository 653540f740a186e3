#!/usr/bin/env python3
"""Turns antumbra-bench results.json files into the tables of docs/shadowmap.md.

    shadowmap_tables.py shadowmap RESULTS.json   # cost ratio and error per resolution x filter
    shadowmap_tables.py cubemap RESULTS.json     # fill methods: cost, passes, draw calls

Ratios are frame time / the `none` frame time of the same view and light in the same run
(what antumbra-bench records as ratio_to_none), averaged over the views measured; errors
are the misclassified fraction against the ray-traced reference, averaged the same way."""
import json
import sys
from collections import defaultdict

FILTERS = ["none", "pcf3", "pcf5", "pcf7", "pcf9", "pcf13", "poisson"]
RESOLUTIONS = [256, 512, 1024, 2048, 4096, 8192]
# Thesis Table 3.1 as frame time / control frame time (model 1: 8,793 triangles,
# model 2: 157,740), for the configurations it measured.
THESIS = {(256, "none"): (1381.9 / 825.7, 345.6 / 175.3), (1024, "none"): (1381.9 / 810.9, 345.6 / 173.2),
          (2048, "none"): (1381.9 / 756.8, 345.6 / 170.0), (8192, "none"): (1381.9 / 276.3, 345.6 / 124.5),
          (1024, "pcf5"): (1381.9 / 200.9, 345.6 / 96.1), (1024, "pcf9"): (1381.9 / 76.1, 345.6 / 37.9)}


def mean(values):
    return sum(values) / len(values) if values else float("nan")


def load(path):
    with open(path) as f:
        return json.load(f)["records"]


def shadowmap(records):
    by_scene = defaultdict(lambda: defaultdict(list))
    for r in records:
        if r["technique"] != "shadowmap":
            continue
        key = (int(r["params"]["resolution"]), r["params_text"]["filter"])
        by_scene[r["scene"]][key].append(r)
    for scene, cells in by_scene.items():
        triangles = next(iter(cells.values()))[0]["triangles"]
        views = sorted({r["view"] for rs in cells.values() for r in rs})
        print(f"\n#### {scene} ({triangles} triangles; views: {', '.join(views)})\n")
        print("Cost: frame time / `none` frame time, same run (misclassified % against the reference)\n")
        print("| resolution | " + " | ".join(FILTERS) + " |")
        print("|---|" + "---|" * len(FILTERS))
        for res in RESOLUTIONS:
            row = []
            for flt in FILTERS:
                rs = cells.get((res, flt), [])
                if not rs:
                    row.append("")
                    continue
                ratio = mean([r["ratio_to_none"] for r in rs])
                err = mean([r["error"]["misclassified"] for r in rs]) * 100
                row.append(f"{ratio:.2f} ({err:.3f} %)")
            print(f"| {res} | " + " | ".join(row) + " |")
        print("\nPCF relative to the unfiltered map (`none` filter) at the same resolution, same run:\n")
        print("| resolution | " + " | ".join(FILTERS[1:]) + " |")
        print("|---|" + "---|" * (len(FILTERS) - 1))
        for res in RESOLUTIONS:
            base = cells.get((res, "none"), [])
            if not base:
                continue
            b = mean([r["frame_ms"]["median"] for r in base])
            row = []
            for flt in FILTERS[1:]:
                rs = cells.get((res, flt), [])
                row.append(f"{mean([r['frame_ms']['median'] for r in rs]) / b:.2f}" if rs else "")
            print(f"| {res} | " + " | ".join(row) + " |")
        print("\nBeside the thesis (Table 3.1, frame time / no-shadow frame time; model 1 / model 2):\n")
        print("| configuration | here | thesis model 1 (8,793 tris) | thesis model 2 (157,740 tris) |")
        print("|---|---|---|---|")
        for (res, flt), (m1, m2) in THESIS.items():
            rs = cells.get((res, flt), [])
            here = f"{mean([r['ratio_to_none'] for r in rs]):.2f}" if rs else ""
            name = f"shadow map {res}" + ("" if flt == "none" else f" + {flt.upper()}")
            print(f"| {name} | {here} | {m1:.2f} | {m2:.2f} |")


def cubemap(records):
    by_scene = defaultdict(list)
    for r in records:
        if r["technique"] == "cubemap":
            by_scene[r["scene"]].append(r)
    for scene, rs in by_scene.items():
        print(f"\n#### {scene} ({rs[0]['triangles']} triangles, point light)\n")
        print("| fill method | resolution | filter | frame / `none` | map passes | map draw calls | map GPU ms | "
              "misclassified |")
        print("|---|---|---|---|---|---|---|---|")
        groups = defaultdict(list)
        for r in rs:
            groups[(r["params_text"]["fill_method"], int(r["params"]["resolution"]), r["params_text"]["filter"])].append(r)
        for (method, res, flt), g in sorted(groups.items()):
            map_passes = [p for p in g[0]["gpu_ms"] if p != "resolve"]
            map_ms = mean([sum(ms for p, ms in r["gpu_ms"].items() if p != "resolve") for r in g])
            print(f"| {method} | {res} | {flt} | {mean([r['ratio_to_none'] for r in g]):.2f} | {len(map_passes)} | "
                  f"{g[0]['draw_calls'] - 1} | {map_ms:.1f} | {mean([r['error']['misclassified'] for r in g]) * 100:.3f} % |")


if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[1] not in ("shadowmap", "cubemap"):
        sys.exit(__doc__)
    {"shadowmap": shadowmap, "cubemap": cubemap}[sys.argv[1]](load(sys.argv[2]))
