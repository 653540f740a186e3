#!/usr/bin/env python3
"""The GPU benchmark's whole path, here on llvmpipe: scripts/gpu-bundle --short packs the
build (and the references of the short sweep) the way it would for the GPU machine, then
scripts/gpu-benchmark --local --short runs from that bundle alone and must write every
output, with a record per technique the plugins declare, both clocks in every record, every
reference from the bundle's cache (nothing traced on the 'GPU' side), and the size limit
checked. Also: without --local, a software renderer is refused with a message naming it.

    check_gpu_benchmark.py BUILD_DIR WORK_DIR
"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import tarfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPTS = os.path.join(ROOT, "scripts")
OUTPUTS = ["results.json", "results.csv", "report.md", "report.tar.gz", "gpu-benchmark.log", "error_vs_cost.png",
           "scaling.png"]


def fail(message):
    print("FAIL:", message, flush=True)
    sys.exit(1)


def run(cmd, **kw):
    print("running:", " ".join(cmd), flush=True)
    return subprocess.run(cmd, capture_output=True, text=True, **kw)


def main():
    build, work = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    bundle, out = os.path.join(work, "bundle"), os.path.join(work, "out")
    py = sys.executable

    r = run([py, os.path.join(SCRIPTS, "gpu-bundle"), "--short", "--no-loaders", "--build", build, "--out", bundle])
    print(r.stdout[-3000:])
    if r.returncode != 0:
        fail(f"gpu-bundle exited with {r.returncode}:\n{r.stderr[-3000:]}")
    if "MiB of the 64 MiB" not in r.stdout:
        fail("gpu-bundle did not print the bundle's size against the carry limit")
    with open(os.path.join(bundle, "manifest.json")) as f:
        manifest = json.load(f)
    with tarfile.open(os.path.join(bundle, "bundle.tar.gz")) as tar:
        names = set(tar.getnames())
    for need in ("bin/antumbra-bench", "lib/libantumbra.so.0", "plugins/none.so"):
        if need not in names:
            fail(f"the bundle lacks {need}")
    if not manifest["references"] or not all(f"reference-cache/{n}" in names for n in manifest["references"]):
        fail(f"the bundle's reference cache is empty or incomplete: {manifest['references']}")
    if any(n.startswith("lib/libEGL") or n.startswith("lib/libc.so") for n in names):
        fail("the bundle carries the GL loader or glibc, which must be the machine's")

    # Without --local the script must refuse llvmpipe, naming what it found.
    r = run([py, os.path.join(SCRIPTS, "gpu-benchmark"), "--short", "--bundle", bundle, "--out",
             os.path.join(work, "refused")])
    if r.returncode == 0:
        fail("gpu-benchmark without --local accepted a software renderer")
    if "llvmpipe" not in r.stdout + r.stderr or "--local" not in r.stdout + r.stderr:
        fail(f"the refusal does not name llvmpipe and --local:\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}")

    r = run([py, os.path.join(SCRIPTS, "gpu-benchmark"), "--local", "--short", "--bundle", bundle, "--out", out,
             "--budget", "400"])
    print(r.stdout[-4000:])
    if r.returncode != 0:
        fail(f"gpu-benchmark --local --short exited with {r.returncode}:\n{r.stderr[-3000:]}")
    files = sorted(os.listdir(out))
    if not set(OUTPUTS) <= set(files) or len(files) > 8:
        fail(f"outputs {files}: want {OUTPUTS} and at most 8 files (the device tool returns no more)")
    for f in files:
        if os.path.getsize(os.path.join(out, f)) > 16 * 1024 * 1024:
            fail(f"{f} is over the 16 MiB the device tool returns")

    with open(os.path.join(out, "results.json")) as f:
        data = json.load(f)
    phases = {p["name"]: p for p in data["phases"]}
    for name in ("table31", "hd", "scaling"):
        if phases.get(name, {}).get("status") != "ok":
            fail(f"phase {name}: {phases.get(name)}")
        # --local measures its limits on the work clock (CPU time over the cores), so load
        # from other jobs cannot trip them while more work than a limit allows still does.
        if not isinstance(phases[name].get("work_seconds"), (int, float)):
            fail(f"phase {name} has no work_seconds: --local did not run on the work clock")
        if phases[name].get("references_traced_here"):
            fail(f"phase {name} traced references on the benchmark side ({phases[name]['references_traced_here']}): "
                 "the bundle's cache does not match what the phase measures")
    records = data["records"]
    # Every declared technique that handles one of the phase's lights must be measured
    # (area-light techniques are not part of the Table 3.1 comparison's point-like lights).
    phase_lights = {r["light"] for r in records if r["phase"] == "table31"}
    declared = {t["name"] for t in data["techniques"]
                if not t["ambient_occlusion"] and phase_lights & set(t["lights"])}
    measured = {r["technique"] for r in records if r["phase"] == "table31"}
    if declared - measured:
        fail(f"techniques declared but not measured in table31: {sorted(declared - measured)}")
    exact = {t["name"] for t in data["techniques"] if t["exact"]}
    hd = {r["technique"] for r in records if r["phase"] == "hd"}
    if hd != exact | {"none"}:
        fail(f"the hd phase measured {sorted(hd)}, not the exact techniques {sorted(exact)} and none")
    for i, r in enumerate(records):
        if "llvmpipe" not in r["renderer"]:
            fail(f"record {i} does not name its renderer: {r['renderer']!r}")
        for key in ("wall_ms_median", "gpu_ms_median"):
            if not (isinstance(r[key], (int, float)) and math.isfinite(r[key]) and r[key] > 0):
                fail(f"record {i} ({r['phase']} {r['technique']} {r['label']}): {key} = {r[key]}")
        # Hard-shadow records are judged by misclassified pixels; ambient-occlusion and soft
        # records (no hard light) by their mean absolute error against the reference.
        figure = "misclassified" if r["light"] in ("directional", "spot", "point") else "mae"
        if r["error"][figure] is None:
            fail(f"record {i}: no error against the reference ({figure})")
    if not data["scaling"] or not data["scaling"]["points"]:
        fail("no scaling points")
    if any("llvmpipe" not in p.get("renderer", "") for p in data["scaling"]["points"]):
        fail("a scaling point does not name its renderer")
    with open(os.path.join(out, "results.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    if len(rows) != len(records) or rows[0]["phase"] != records[0]["phase"]:
        fail(f"results.csv has {len(rows)} rows for {len(records)} records")
    with open(os.path.join(out, "report.md")) as f:
        report = f.read()
    for heading in ("Thesis Table 3.1 beside ours", "Exact techniques at", "How cost grows"):
        if heading not in report:
            fail(f"report.md lacks '{heading}'")
    with tarfile.open(os.path.join(out, "report.tar.gz")) as tar:
        packed = set(tar.getnames())
    for need in ("table31/error_vs_cost.png", "table31/contact_sheet.png", "scaling/scaling.png"):
        if need not in packed:
            fail(f"report.tar.gz lacks {need}")
    # First-view 640x360 images only: 1920x1080 ones would overflow what the device returns.
    if not any(n.startswith("table31/") and "/images/" in n for n in packed):
        fail("report.tar.gz has no table31 images")
    if any(n.startswith("hd/") and "/images/" in n for n in packed):
        fail("report.tar.gz carries the hd phase's images")
    # The comparison the GPU figures go into the docs with: the run against itself must
    # pair every table31 configuration with equal ratios.
    compare = os.path.join(work, "compare")
    results = os.path.join(out, "results.json")
    r = run([py, os.path.join(SCRIPTS, "gpu_compare.py"), results, results, "--out", compare])
    if r.returncode != 0:
        fail(f"gpu_compare.py exited with {r.returncode}:\n{r.stderr[-2000:]}")
    configurations = {(x["scene"], x["light"], x["technique"], x["label"]) for x in records if x["phase"] == "table31"}
    rows = [line.split("|") for line in r.stdout.splitlines() if line.startswith("| ") and "---" not in line][1:]
    if len(rows) != len(configurations) or any(row[5].strip() != row[6].strip() for row in rows):
        fail(f"gpu_compare.py paired {len(rows)} rows for {len(configurations)} configurations:\n{r.stdout[-2000:]}")
    if not os.path.exists(os.path.join(compare, "error_vs_cost_cpu_gpu.png")):
        fail("gpu_compare.py drew no plot")
    print(f"OK: {len(records)} records in {len(phases)} phases, {len(manifest['references'])} references from the "
          f"bundle, outputs {files}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
