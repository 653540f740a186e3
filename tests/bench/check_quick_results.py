#!/usr/bin/env python3
"""Runs `antumbra-bench --quick` and checks its results.json: every record has the keys
other tools read and finite figures, every plugin found appears, and the control is
wired the right way round (the `none` technique's misclassified fraction equals the
reference's shadowed fraction of the same pixels)."""
import json
import math
import os
import subprocess
import sys

REQUIRED = ["scene", "view", "light", "technique", "params", "frame_ms", "gpu_ms", "ratio_to_none", "error",
            "samples_passed", "passes", "draw_calls", "gpu_memory_bytes", "renderer"]
ERROR_KEYS = ["misclassified", "silhouette_pixels", "mae", "rmse", "max"]


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


def finite(v):
    return isinstance(v, (int, float)) and math.isfinite(v)


def main():
    bench, plugins, out = sys.argv[1], sys.argv[2], sys.argv[3]
    os.makedirs(out, exist_ok=True)
    results = os.path.join(out, "results.json")
    cmd = [bench, "--quick", "--plugins", plugins, "--json", results, "--csv", os.path.join(out, "results.csv"),
           "--report", out]
    print("running:", " ".join(cmd), flush=True)
    run = subprocess.run(cmd, capture_output=True, text=True)
    print(run.stdout[-4000:])
    if run.returncode != 0:
        fail(f"antumbra-bench exited with {run.returncode}:\n{run.stderr[-4000:]}")
    with open(results) as f:
        data = json.load(f)
    records = data["records"]
    if not records:
        fail("no records")
    for i, r in enumerate(records):
        for k in REQUIRED:
            if k not in r:
                fail(f"record {i} lacks '{k}'")
        for k in ("median", "min", "max"):
            if not finite(r["frame_ms"][k]) or r["frame_ms"][k] <= 0:
                fail(f"record {i} ({r['technique']}): frame_ms.{k} = {r['frame_ms'][k]}")
        if not finite(r["ratio_to_none"]) or r["ratio_to_none"] <= 0:
            fail(f"record {i} ({r['technique']}): ratio_to_none = {r['ratio_to_none']}")
        # Every ratio is against `none` frames timed beside the configuration's own
        # (docs/benchmarks.md), not against one `none` measurement per view.
        if r["technique"] != "none" and not (finite(r.get("none_ms_beside")) and r["none_ms_beside"] > 0):
            fail(f"record {i} ({r['technique']}): no `none` frames timed beside it (none_ms_beside)")
        for name, ms in r["gpu_ms"].items():
            if not finite(ms) or ms < 0:
                fail(f"record {i}: gpu_ms[{name}] = {ms}")
        for k in ERROR_KEYS:
            if k not in r["error"]:
                fail(f"record {i} lacks error.{k}")
            v = r["error"][k]
            if v is not None and not finite(v):
                fail(f"record {i} ({r['technique']}): error.{k} = {v}")
        hard = r["light"] in ("directional", "spot", "point")
        if hard and r["error"]["misclassified"] is None:
            fail(f"record {i} ({r['technique']}, {r['light']}): no misclassified fraction for a hard light")
        if r["error"]["mae"] is None:
            fail(f"record {i} ({r['technique']}): no MAE")
    # Every plugin the bench found (it lists them first) appears in the records.
    names = {r["technique"] for r in records}
    listed = set()
    for line in run.stdout.splitlines():
        parts = line.split()
        if len(parts) >= 3 and parts[1].isdigit() and parts[2].startswith("configuration"):
            listed.add(parts[0])
    if not listed:
        fail("the bench did not list the plugins it found")
    missing = listed - names
    if missing:
        fail(f"plugins found but absent from results.json: {sorted(missing)}")
    # The control: `none` lights everything, so every reference shadow is a miss.
    checked = 0
    for r in records:
        if r["technique"] == "none" and r["error"]["misclassified"] is not None:
            mis, ref = r["error"]["misclassified"], r["error"]["reference_shadowed"]
            if abs(mis - ref) > 1e-12:
                fail(f"none on {r['scene']}/{r['view']}/{r['light']}: misclassified {mis} != reference shadowed {ref}")
            if ref <= 0.0:
                fail(f"none on {r['scene']}/{r['view']}/{r['light']}: the scene shows no shadow to miss")
            checked += 1
    if checked == 0:
        fail("no `none` record with a hard light")
    for f in ("report.md", "error_vs_cost.png", "contact_sheet.png"):
        if not os.path.exists(os.path.join(out, f)):
            fail(f"the report lacks {f}")
    print(f"OK: {len(records)} records, techniques {sorted(names)}, none control checked on {checked} record(s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
