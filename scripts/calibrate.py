#!/usr/bin/env python3
"""Writes the planner's calibration file (docs/planner.md) from antumbra-bench's results.json.

Per technique, light type and parameter setting: the mean over the run's views of the
frame-time ratio to the unshadowed frame (ratio_to_none) and of the errors against the
reference (misclassified fraction for hard lights, MAE for every light and AO); and the
unshadowed frame's median time, so a budget in milliseconds can be planned. Each ratio is
taken within its run (against the `none` frames timed beside it).

For area lights each entry also carries penumbra_screen, the planner's size-normalised
predictor of the light it was measured on (the fraction of the view its penumbrae cover,
the mean over the views), and mae_per_coverage, the worst view's MAE over it: the planner
predicts a soft technique's error on another light from them. Several results files may be given, e.g.
runs with --area-size 0.3, 1 and 3: each run's configurations are entries of their own.
--base RESULTS adds an earlier run's records for the (technique, light type) pairs the
others do not hold (to re-measure part of a calibration).

    build/bin/antumbra-bench --views 2 --no-report --report out/cal
    scripts/calibrate.py out/cal/results.json -o calibration.json
    ANTUMBRA_CALIBRATION=calibration.json my_host ...
"""
from __future__ import annotations

import argparse
import json
import statistics
import sys
from collections import defaultdict
from typing import Any, Dict, List, Optional, Tuple

LIGHTS = {"directional", "spot", "point", "rect", "disc", "sphere"}


def usable(r: Dict[str, Any]) -> bool:
    if "plan" in r:  # scenario records (many_lights, plan check) are not per-technique measurements
        return False
    light = r.get("light")
    return light in LIGHTS or light == "none"


def calibration(runs: List[Dict[str, Any]], base: Optional[Dict[str, Any]] = None) -> Dict[str, Any]:
    per_run: List[List[Dict[str, Any]]] = []
    for results in runs:
        records = results.get("records")
        if not isinstance(records, list) or not records:
            raise ValueError("a results.json has no records")
        per_run.append([r for r in records if usable(r)])
    if base is not None:
        # The base run fills in only the (technique, light) pairs the other runs lack.
        measured = {(r["technique"], r.get("light")) for rs in per_run for r in rs if r["technique"] != "none"}
        per_run.append([r for r in base.get("records", []) if usable(r)
                        and (r["technique"], r.get("light")) not in measured])
    groups: Dict[Tuple[int, str, str, str], List[Dict[str, Any]]] = defaultdict(list)
    none_ms: List[float] = []
    for run, records in enumerate(per_run):
        for r in records:
            light = "ao" if r.get("light") == "none" else r.get("light")
            if r["technique"] == "none" and r.get("is_default", True):
                none_ms.append(float(r["frame_ms"]["median"]))
            groups[(run, r["technique"], light, json.dumps(r.get("params", {}), sort_keys=True))].append(r)
    if not none_ms:
        raise ValueError("results.json has no `none` records: no unshadowed frame to relate costs to")
    entries = []
    for (_, technique, light, params), rs in sorted(groups.items(), key=lambda kv: kv[0][1:] + (kv[0][0],)):
        ratios = [float(r["ratio_to_none"]) for r in rs if r.get("ratio_to_none")]
        if not ratios:
            continue
        entry: Dict[str, Any] = {"technique": technique, "light": light, "params": json.loads(params),
                                 "cost_ratio": statistics.mean(ratios), "views": len(rs)}
        for key in ("misclassified", "mae"):
            values = [r["error"][key] for r in rs if r.get("error", {}).get(key) is not None]
            if values:
                entry[key] = statistics.mean(values)
        covered = [r for r in rs if isinstance(r.get("penumbra_screen"), (int, float)) and r["penumbra_screen"] > 0
                   and r.get("error", {}).get("mae") is not None]
        if covered and light in ("rect", "disc", "sphere"):
            entry["penumbra_screen"] = statistics.mean(float(r["penumbra_screen"]) for r in covered)
            # The error per unit of penumbra coverage, of the worst view: what the planner
            # carries over to lights of other coverages.
            entry["mae_per_coverage"] = max(float(r["error"]["mae"]) / float(r["penumbra_screen"]) for r in covered)
        entries.append(entry)
    first = runs[0]
    return {"format": "antumbra-calibration/1", "renderer": first.get("renderer", ""),
            "timing": first.get("timing", "wall"), "unshadowed_ms": statistics.median(none_ms),
            "techniques": entries}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("results", nargs="+", help="antumbra-bench's results.json (later files replace the "
                        "(technique, light) pairs they hold)")
    parser.add_argument("--base", help="an earlier results.json whose (technique, light) pairs the others "
                        "lack are added")
    parser.add_argument("-o", "--output", required=True, help="the calibration file to write")
    args = parser.parse_args()
    try:
        runs = []
        for path in args.results:
            with open(path, encoding="utf-8") as f:
                runs.append(json.load(f))
        base = None
        if args.base:
            with open(args.base, encoding="utf-8") as f:
                base = json.load(f)
        out = calibration(runs, base)
    except (OSError, ValueError, KeyError) as e:
        print(f"calibrate.py: {e}", file=sys.stderr)
        return 1
    with open(args.output, "w", encoding="utf-8") as f:
        json.dump(out, f, indent=1)
    print(f"{args.output}: {len(out['techniques'])} configurations, unshadowed frame {out['unshadowed_ms']:.3f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
