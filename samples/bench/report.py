#!/usr/bin/env python3
"""The benchmark's report: error against cost, a contact sheet, and report.md.

    report.py --json results.json --out DIR     # the sweep's report
    report.py --scaling scaling.json --out DIR  # the --scaling plot

Records are averaged over camera views (as the thesis averaged its frame rates) before
they are plotted or tabulated; results.json keeps every view.
"""
import argparse
import json
import math
import os
import sys
import textwrap
from collections import OrderedDict, defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.ticker  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

HARD_LIGHTS = ("directional", "spot", "point")


def error_of(record):
    """The figure a configuration is judged by: misclassified fraction for hard lights,
    mean absolute error for area lights and ambient occlusion."""
    e = record["error"]
    if record["light"] in HARD_LIGHTS and e.get("misclassified") is not None:
        return 100.0 * e["misclassified"], "misclassified %"
    if e.get("mae") is not None:
        return e["mae"], "mean absolute error"
    return None, None


def averaged(records):
    groups = OrderedDict()
    for r in records:
        key = (r["scene"], r["light"], r["technique"], r["label"])
        groups.setdefault(key, []).append(r)
    out = []
    for (scene, light, technique, label), rs in groups.items():
        errors = [error_of(r)[0] for r in rs if error_of(r)[0] is not None]
        out.append({
            "scene": scene, "light": light, "technique": technique, "label": label,
            "is_default": rs[0]["is_default"],
            "views": len(rs),
            "frame_ms": sum(r["frame_ms"]["median"] for r in rs) / len(rs),
            "ratio": sum(r["ratio_to_none"] for r in rs) / len(rs),
            "error": sum(errors) / len(errors) if errors else None,
            "error_kind": error_of(rs[0])[1],
            "halo": mean_of([r["error"].get("halo_mae") for r in rs]),
            "samples": sum(r["samples_passed"] for r in rs) / len(rs),
            "memory": max(r["gpu_memory_bytes"] for r in rs),
            "passes": rs[0]["passes"], "draw_calls": rs[0]["draw_calls"],
        })
    return out


def mean_of(values):
    """The mean of the values that are there (None when none is)."""
    present = [v for v in values if v is not None]
    return sum(present) / len(present) if present else None


def pareto(points):
    """Points not beaten on both cost and error, by increasing cost."""
    front, best = [], math.inf
    for x, y in sorted(points):
        if y < best:
            front.append((x, y))
            best = y
    return front


ERROR_FLOOR = {"misclassified %": 1e-3, "mean absolute error": 1e-5}


def plot_error_vs_cost(rows, path):
    """Log-log: the interesting configurations are orders of magnitude apart in error.
    An error of exactly zero is drawn on the axis floor (a hollow marker)."""
    panels = sorted({(r["scene"], r["light"]) for r in rows if r["error"] is not None})
    if not panels:
        return False
    cols = min(3, len(panels))
    nrows = (len(panels) + cols - 1) // cols
    fig, axes = plt.subplots(nrows, cols, figsize=(5.2 * cols, 4.0 * nrows), squeeze=False)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    techniques = sorted({r["technique"] for r in rows})
    for i, (scene, light) in enumerate(panels):
        ax = axes[i // cols][i % cols]
        kind = None
        for k, tech in enumerate(techniques):
            pts = [(r["ratio"], r["error"]) for r in rows
                   if r["scene"] == scene and r["light"] == light and r["technique"] == tech and r["error"] is not None]
            if not pts:
                continue
            kind = next(r["error_kind"] for r in rows if r["scene"] == scene and r["light"] == light)
            floor = ERROR_FLOOR.get(kind, 1e-6)
            c = colours[k % len(colours)]
            shown = [(x, max(y, floor)) for x, y in pts]
            exact = [p for p, (_, y) in zip(shown, pts) if y <= 0.0]
            ax.scatter([p[0] for p in shown], [p[1] for p in shown], color=c, s=22, label=tech, zorder=3)
            if exact:
                ax.scatter([p[0] for p in exact], [p[1] for p in exact], facecolors="white", edgecolors=c, s=40,
                           zorder=4)
            front = pareto(shown)
            ax.plot([p[0] for p in front], [p[1] for p in front], color=c, linewidth=1.2, zorder=2)
        ax.set_title(f"{scene}, {light} light")
        ax.set_xlabel("frame time / none frame time (same run)")
        ax.set_ylabel(kind or "error")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.xaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%gx"))
        # Under a decade there is no major tick to label: label the minor ones then.
        low, high = ax.get_xlim()
        minor = matplotlib.ticker.FormatStrFormatter("%gx") if high < 10 * low else matplotlib.ticker.NullFormatter()
        ax.xaxis.set_minor_formatter(minor)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    for j in range(len(panels), nrows * cols):
        axes[j // cols][j % cols].axis("off")
    # Wrapped to the figure's width: a one-panel figure is too narrow for the title on two lines.
    title = ("What accuracy costs: error against cost, one point per configuration (Pareto front drawn; "
             "hollow markers: no error at all, drawn on the axis floor)")
    fig.suptitle(textwrap.fill(title, width=int(52 * cols)), fontsize=11 if cols == 1 else 12)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def contact_sheet(records, out_dir, path):
    """Each technique's shaded image beside its error image, for the first view of each
    scene and light."""
    firsts = OrderedDict()
    for r in records:
        if not r.get("image"):
            continue
        key = (r["scene"], r["light"], r["technique"])
        firsts.setdefault(key, r)
    rows = list(firsts.values())
    if not rows:
        return False
    fig, axes = plt.subplots(len(rows), 2, figsize=(8, 2.6 * len(rows)), squeeze=False)
    for i, r in enumerate(rows):
        for j, key in enumerate(("image", "error_image")):
            ax = axes[i][j]
            ax.axis("off")
            file = os.path.join(out_dir, r[key])
            if os.path.exists(file):
                ax.imshow(mpimg.imread(file))
            title = f"{r['technique']} ({r['scene']}, {r['view']}, {r['light']})" if j == 0 else "error vs reference"
            ax.set_title(title, fontsize=9)
    fig.text(0.5, 0.003, "error images: grey = agrees (light/dark = lit/shadowed), red = missed shadow,\n"
             "blue = false shadow, amber = raster/ray see different surfaces, green = light behind surface",
             ha="center", fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return True


def fmt(v, spec):
    return "-" if v is None else format(v, spec)


def write_report(data, out_dir):
    records = data["records"]
    rows = averaged(records)
    has_plot = plot_error_vs_cost(rows, os.path.join(out_dir, "error_vs_cost.png"))
    has_sheet = contact_sheet(records, out_dir, os.path.join(out_dir, "contact_sheet.png"))
    lines = ["# antumbra benchmark report", "",
             f"Renderer: `{data['renderer']}`. Mode: {data['mode']}. "
             f"{len(records)} measurements ({len(rows)} configurations averaged over views).", "",
             "Cost is the frame time (G-buffer, technique, shading; median of the timed frames) divided by the "
             "`none` frame time of the same scene, view and light, measured in the same run. Error is measured "
             "against the ray-traced reference: misclassified fraction of compared pixels for hard lights, mean "
             "absolute error for area lights and ambient occlusion (definitions: docs/accuracy.md). CPU-rendered "
             "(llvmpipe) times say nothing about a GPU; their ratios are what compares.", ""]
    if has_plot:
        lines += ["![error against cost](error_vs_cost.png)", ""]
    if has_sheet:
        lines += ["![contact sheet](contact_sheet.png)", ""]
    lines += ["## Configurations (averaged over views)", "",
              "| scene | light | technique | settings | x none | frame ms | error | fragments | GPU memory |",
              "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        err = "-" if r["error"] is None else (f"{r['error']:.3f} %" if r["error_kind"] == "misclassified %"
                                              else f"{r['error']:.4f} MAE")
        if r.get("halo") is not None:  # ambient occlusion: the halo metric (docs/accuracy.md)
            err += f", halo {r['halo']:.4f}"
        lines.append(f"| {r['scene']} | {r['light']} | {r['technique']} | {r['label']} | {r['ratio']:.2f} | "
                     f"{r['frame_ms']:.2f} | {err} | {r['samples']:.0f} | {r['memory'] / 1048576:.1f} MB |")
    lines += ["", "Every view separately: `results.json` / `results.csv` beside this file.", ""]
    with open(os.path.join(out_dir, "report.md"), "w") as f:
        f.write("\n".join(lines))


def write_scaling(data, out_dir):
    points = data["points"]
    axes_names = [("triangles", "triangles in the scene", True), ("lights", "lights (point; spot where a technique has no point lights)", False),
                  ("resolution", "pixels per frame", True)]
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
    for ax, (axis, label, log) in zip(axes, axes_names):
        by_tech = defaultdict(list)
        for p in points:
            if p["axis"] == axis:
                by_tech[p["technique"]].append((p["x"], p["frame_ms"]))
        for tech, pts in sorted(by_tech.items()):
            pts.sort()
            ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", label=tech)
        ax.set_xlabel(label)
        ax.set_ylabel("frame ms")
        if log:
            ax.set_xscale("log")
        ax.set_yscale("log")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(f"How cost grows with the work ({data['renderer']})")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "scaling.png"), dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--json", help="results.json of a sweep")
    ap.add_argument("--scaling", help="scaling.json of a --scaling run")
    ap.add_argument("--out", required=True, help="report folder")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    if args.json:
        with open(args.json) as f:
            write_report(json.load(f), args.out)
    if args.scaling:
        with open(args.scaling) as f:
            write_scaling(json.load(f), args.out)
    if not args.json and not args.scaling:
        ap.error("give --json or --scaling")
    return 0


if __name__ == "__main__":
    sys.exit(main())
