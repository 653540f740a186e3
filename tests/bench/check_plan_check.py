#!/usr/bin/env python3
"""antumbra-bench --plan-check, small: the planner's MAX_ERROR plan on every scene of the
bench (the built-in scene and the many_lights city), each light's error measured against
the ray-traced reference.

1. With the default model every light the planner predicts within its target measures
   within it (exit 0, no MISS line), there is a record per scene, view and light, and every
   light of every scene is within its target (72 of 72): where a technique's declared
   defaults are predicted over it, the defaults move along the sample count the plugin
   declares (ANTUMBRA_PARAM_SAMPLE_COUNT; the city's rect panel gets arealight with more
   samples).
2. With this machine's calibration in the repository (measured on the built-in scene's
   lights, carried over to the city's by the penumbra predictor) the same holds, and every
   light of every scene is within its target (72 of 72).
3. With a calibration that lies (it claims `none`, which draws no shadow, is exact and
   free), the planner takes `none` and the check must catch it: exit 1 with MISS lines.
   This is the check failing on a broken input, run every time."""
import json
import subprocess
import sys
from pathlib import Path

bench, plugins, out = sys.argv[1], sys.argv[2], Path(sys.argv[3])
out.mkdir(parents=True, exist_ok=True)


def run(name, extra):
    d = out / name
    cmd = [bench, "--plan-check", "--resolution", "128x80", "--views", "2", "--area-samples", "64",
           "--plugins", plugins, "--no-report", "--report", str(d), "--json", str(d / "results.json")] + extra
    print(" ".join(cmd), flush=True)
    p = subprocess.run(cmd, capture_output=True, text=True)
    print(p.stdout[-4000:], p.stderr[-2000:], flush=True)
    return p, d


failures = []


def all_within(model, d):
    """Every light of every scene within its target (the record's measured error)."""
    records = json.loads((d / "results.json").read_text())["records"]
    over = [f"{r['scene']}/{r['view']}/{r['light']} {r['technique']} {r['error'].get('mae')}"
            for r in records if not r.get("target_met")]
    if over or len(records) < 2 * 36:
        failures.append(f"{model}: {len(records) - len(over)} of {len(records)} lights within their target; "
                        f"over it: {over}")


p, d = run("default-model", [])
if p.returncode != 0:
    failures.append(f"default model: exit {p.returncode}")
if "\nMISS" in "\n" + p.stdout:
    failures.append("default model: a light the planner predicted within its target measured over it")
records = json.loads((d / "results.json").read_text())["records"]
scenes = {r["scene"] for r in records}
if not {"default", "many_lights"} <= scenes:
    failures.append(f"scenes checked: {sorted(scenes)}")
if len(records) < 2 * 36:
    failures.append(f"{len(records)} records, expected one per scene, view and light (>= 72)")
for r in records:
    for key in ("plan", "target", "predicted_error", "target_met", "error", "technique"):
        if key not in r:
            failures.append(f"record {r.get('scene')}/{r.get('view')} lacks '{key}'")
            break
# Shown failing: with arealight's samples not flagged ANTUMBRA_PARAM_SAMPLE_COUNT the panel's
# front view keeps arealight's defaults, 0.0118 against 0.01 (71 of 72).
all_within("default model", d)

calibration = Path(__file__).resolve().parents[2] / "samples/bench/calibration/llvmpipe-160x96.json"
p, d = run("repository-calibration", ["--calibration", str(calibration)])
if p.returncode != 0 or "\nMISS" in "\n" + p.stdout:
    failures.append(f"the repository's calibration: a light predicted within its target measured over it "
                    f"(exit {p.returncode})")
# With this machine's calibration every light of every scene is within its target: the
# calibration knows configurations that meet it (the city's rect panel: arealight's most
# accurate). A failure here after a technique changed means the calibration is stale:
# regenerate it (docs/planner.md gives the commands).
all_within("the repository's calibration", d)

lie = out / "lying-calibration.json"
lie.write_text(json.dumps({
    "format": "antumbra-calibration/1", "renderer": "", "timing": "wall", "unshadowed_ms": 1.0,
    "techniques": [{"technique": "none", "light": t, "params": {}, "cost_ratio": 1.0, "misclassified": 0.0,
                    "mae": 0.0} for t in ("directional", "spot", "point", "rect", "disc", "sphere")]}))
p, d = run("lying-model", ["--calibration", str(lie)])
if p.returncode != 1 or "\nMISS" not in "\n" + p.stdout:
    failures.append(f"a calibration claiming `none` is exact was not caught (exit {p.returncode})")

if failures:
    print("plan check FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("plan check: ok")
