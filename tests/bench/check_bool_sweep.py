#!/usr/bin/env python3
"""antumbra-bench sweeps the bool switches a plugin does not declare swept (reach_bound,
caster_culling, face_culling): each off-default value is a configuration of its own, measured
against the reference like any other, so its accuracy is in results.json (and from there in
a calibration). Named by --sweep, they are swept alone; with --full-sweep every combination.

Shown failing: with the bench's sweep ignoring bools (session 4), --sweep reach_bound gives
only the defaults and both checks fail."""
import json
import subprocess
import sys
from pathlib import Path

bench, plugins, out = sys.argv[1], sys.argv[2], Path(sys.argv[3])
failures = []


def run(name, extra):
    d = out / name
    cmd = [bench, "--technique", "shadowmap", "--light", "spot", "--resolution", "64x36", "--views", "1",
           "--frames", "1", "--warmup", "0", "--plugins", plugins, "--no-report", "--report", str(d)] + extra
    print(" ".join(cmd), flush=True)
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        failures.append(f"{name}: exit {p.returncode}: {p.stderr[-1000:]}")
        return []
    return [r for r in json.loads((d / "results.json").read_text())["records"] if r["technique"] == "shadowmap"]


def switches(records):
    return sorted((int(r["params"]["reach_bound"]), int(r["params"]["caster_culling"])) for r in records)


alone = run("alone", ["--sweep", "reach_bound", "--sweep", "caster_culling"])
if switches(alone) != [(0, 1), (1, 0), (1, 1)]:
    failures.append(f"--sweep reach_bound --sweep caster_culling measured {switches(alone)}, "
                    "expected the defaults and each switch off alone")
for r in alone:
    if r["error"].get("misclassified") is None:
        failures.append(f"{r['label']}: no misclassified fraction against the reference")
combined = run("combined", ["--full-sweep", "--sweep", "reach_bound", "--sweep", "caster_culling"])
if switches(combined) != [(0, 0), (0, 1), (1, 0), (1, 1)]:
    failures.append(f"--full-sweep over both switches measured {switches(combined)}, expected all four")

if failures:
    print("bool sweep FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("bool sweep: ok", [r["label"] for r in alone + combined])
