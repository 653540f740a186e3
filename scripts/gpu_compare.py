#!/usr/bin/env python3
"""llvmpipe's figures beside a GPU's: the same configurations' cost ratios side by side, and
the error-against-cost plot with one panel per renderer.

    gpu_compare.py CPU_RESULTS.json GPU_RESULTS.json [--phase table31] [--out DIR]

CPU_RESULTS is an antumbra-bench results.json measured here (e.g. the docs' Table 3.1 run);
GPU_RESULTS is either another bench results.json or scripts/gpu-benchmark's combined one,
whose records are filtered to --phase. Only configurations both runs measured are compared
(same scene, light, technique and settings; ratios averaged over the views each measured).
Writes DIR/compare.md (printed too) and DIR/error_vs_cost_cpu_gpu.png.
"""
import argparse
import json
import os
import sys
from collections import OrderedDict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HARD = ("directional", "spot", "point")


def load(path, phase):
    with open(path) as f:
        data = json.load(f)
    records = [r for r in data["records"] if r.get("phase", phase) == phase]
    renderer = records[0]["renderer"] if records else data.get("renderer", "?")
    timing = data.get("timing") or "wall"
    return records, renderer, timing


def error_of(r):
    e = r["error"]
    if r["light"] in HARD and e.get("misclassified") is not None:
        return 100.0 * e["misclassified"]
    return e.get("mae")


def averaged(records):
    groups = OrderedDict()
    for r in records:
        groups.setdefault((r["scene"], r["light"], r["technique"], r["label"]), []).append(r)
    out = OrderedDict()
    for key, rs in groups.items():
        errors = [error_of(r) for r in rs if error_of(r) is not None]
        out[key] = {"ratio": sum(r["ratio_to_none"] for r in rs) / len(rs),
                    "ms": sum(r["frame_ms"]["median"] for r in rs) / len(rs),
                    "error": sum(errors) / len(errors) if errors else None, "views": len(rs)}
    return out


def table(cpu, gpu, cpu_name, gpu_name):
    lines = [f"CPU: `{cpu_name}`; GPU: `{gpu_name}`. Ratios are frame time / `none` frame time of the same "
             "scene, view and light in the same run, averaged over views.", "",
             "| scene | light | technique | settings | llvmpipe x none | GPU x none | GPU ms | misclassified (GPU) |",
             "|---|---|---|---|---|---|---|---|"]
    for key in cpu:
        if key not in gpu:
            continue
        c, g = cpu[key], gpu[key]
        err = "-" if g["error"] is None else (f"{g['error']:.3f} %" if key[1] in HARD else f"{g['error']:.4f} MAE")
        lines.append(f"| {key[0]} | {key[1]} | {key[2]} | {key[3]} | {c['ratio']:.2f} | {g['ratio']:.2f} | "
                     f"{g['ms']:.3f} | {err} |")
    return lines


def plot(cpu, gpu, cpu_name, gpu_name, path):
    panels = sorted({(k[0], k[1]) for k in cpu if k in gpu})
    if not panels:
        return False
    techniques = sorted({k[2] for k in cpu})
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    fig, axes = plt.subplots(len(panels), 2, figsize=(10.5, 3.6 * len(panels)), squeeze=False)
    for i, (scene, light) in enumerate(panels):
        for j, (rows, name) in enumerate(((cpu, cpu_name), (gpu, gpu_name))):
            ax = axes[i][j]
            for k, tech in enumerate(techniques):
                pts = [(v["ratio"], max(v["error"], 1e-3)) for key, v in rows.items()
                       if key[:3] == (scene, light, tech) and key in cpu and key in gpu and v["error"] is not None]
                if pts:
                    ax.scatter([p[0] for p in pts], [p[1] for p in pts], s=20, color=colours[k % len(colours)],
                               label=tech)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_title(f"{scene}, {light}: {name.split(' / ')[0][:40]}", fontsize=9)
            ax.set_xlabel("frame time / none frame time (same run)")
            ax.set_ylabel("error (misclassified % or MAE; 0 drawn at 1e-3)")
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize=7)
    fig.suptitle("What accuracy costs, llvmpipe (left) and GPU (right)")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return True


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("cpu")
    ap.add_argument("gpu")
    ap.add_argument("--phase", default="table31", help="gpu-benchmark phase to compare (default table31)")
    ap.add_argument("--out", default=".")
    args = ap.parse_args()
    cpu_records, cpu_name, _ = load(args.cpu, args.phase)
    gpu_records, gpu_name, gpu_timing = load(args.gpu, args.phase)
    cpu, gpu = averaged(cpu_records), averaged(gpu_records)
    shared = [k for k in cpu if k in gpu]
    if not shared:
        print("gpu_compare: the two runs share no configuration", file=sys.stderr)
        return 1
    os.makedirs(args.out, exist_ok=True)
    lines = table(cpu, gpu, cpu_name, gpu_name) + ["", f"GPU timing: {gpu_timing}."]
    if plot(cpu, gpu, cpu_name, gpu_name, os.path.join(args.out, "error_vs_cost_cpu_gpu.png")):
        lines += ["", "![llvmpipe and GPU](error_vs_cost_cpu_gpu.png)"]
    text = "\n".join(lines) + "\n"
    with open(os.path.join(args.out, "compare.md"), "w") as f:
        f.write(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
