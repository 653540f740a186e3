#!/usr/bin/env python3
"""antumbra-bench --scenario many_lights, small: every record carries the scenario's keys,
both plans run every frame of the path, the planner skips and reuses work, and the planned
frame's error is within the policy's target of the naive plan's on every frame (hard
lights: misclassified within +0.05 percentage points; area lights: MAE within 0.01).
Times are not asserted: speed is the benchmark's to measure, not a test's."""
import json
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

bench, plugins, out = sys.argv[1], sys.argv[2], Path(sys.argv[3])
out.mkdir(parents=True, exist_ok=True)
cmd = [bench, "--scenario", "many_lights", "--quick", "--resolution", "128x80", "--path-frames", "4",
       "--plugins", plugins, "--no-report", "--report", str(out), "--json", str(out / "results.json")]
print(" ".join(cmd), flush=True)
subprocess.run(cmd, check=True)

results = json.loads((out / "results.json").read_text())
records = results["records"]
failures = []
by_frame = defaultdict(dict)
still = [r for r in records if r.get("plan") == "still_check"]
records = [r for r in records if r.get("plan") != "still_check"]
for r in records:
    for key in ("scene", "view", "technique", "frame_ms", "ratio_to_none", "error", "passes",
                "plan", "lights", "lights_skipped", "cached"):
        if key not in r:
            failures.append(f"record {r.get('view')}/{r.get('plan')} lacks '{key}'")
    by_frame[r.get("frame")][r.get("plan")] = r

if sorted(by_frame) != [0, 1, 2, 3]:
    failures.append(f"frames {sorted(by_frame)}, expected 0..3")
skipped_any = reused_any = False
for frame, plans in sorted(by_frame.items()):
    if set(plans) != {"naive", "planned"}:
        failures.append(f"frame {frame}: plans {sorted(plans)}")
        continue
    naive, planned = plans["naive"], plans["planned"]
    # The naive plan skips nothing; its techniques' own caches (an area light's maps on a
    # still frame) may still report cached, which the planner has no part in.
    if naive["lights_skipped"] != 0:
        failures.append(f"frame {frame}: the naive plan skipped {naive['lights_skipped']} lights")
    skipped_any |= planned["lights_skipped"] > 0
    reused_any |= planned["cached"] > 0
    hard_n, hard_p = naive["error"]["misclassified"], planned["error"]["misclassified"]
    if hard_p > hard_n + 0.0005:
        failures.append(f"frame {frame}: planned misclassified {hard_p:.5f} > naive {hard_n:.5f} + 0.0005")
    mae_n, mae_p = naive["error"]["mae"], planned["error"]["mae"]
    if mae_p > mae_n + 0.01:
        failures.append(f"frame {frame}: planned area MAE {mae_p:.4f} > naive {mae_n:.4f} + 0.01")
    print(f"frame {frame}: naive {naive['frame_ms']['median']:.1f} ms, planned {planned['frame_ms']['median']:.1f} ms, "
          f"skipped {planned['lights_skipped']:.0f}, cached {planned['cached']:.0f}, "
          f"misclassified {100 * hard_n:.4f} % / {100 * hard_p:.4f} %, area MAE {mae_n:.4f} / {mae_p:.4f}")
if not skipped_any:
    failures.append("the planner skipped no light on any frame")
if not reused_any:
    failures.append("the planner reused no result on any frame (the last frames hold still)")
report = out / "plan_report_frame3.json"
if not report.exists() or not json.loads(report.read_text()).get("lights"):
    failures.append("no plan report with per-light decisions")
# The still check (interleaved still and unshadowed frames at the path's end): a planned
# frame with nothing moving runs no pass, and both sides' times and the spread are there.
if len(still) != 1:
    failures.append(f"{len(still)} still_check records, expected 1")
else:
    s = still[0]
    if s["passes"] != 0:
        failures.append(f"the still check's planned frames ran {s['passes']} passes, expected none")
    for key in ("pairs", "none_ms", "ratio_p10", "ratio_p90", "plan_and_execute_cpu_ms"):
        if not isinstance(s.get(key), (int, float)):
            failures.append(f"the still check lacks '{key}'")
    if s.get("pairs", 0) < 2 or not s.get("none_ms", 0) > 0 or not s.get("ratio_p10", 0) <= s.get("ratio_p90", -1):
        failures.append(f"the still check's figures are not measured: {s}")
if failures:
    print("\n".join(failures))
    sys.exit(1)
print("many_lights: ok")
