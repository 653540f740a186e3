#!/usr/bin/env python3
"""Writes the planner's calibration file (docs/planner.md) from antumbra-bench's results.json.

Per technique, light type and parameter setting: the mean over the run's views of the
frame-time ratio to the unshadowed frame (ratio_to_none) and of the errors against the
reference (misclassified fraction for hard lights, MAE for every light and AO); and the
unshadowed frame's median time, so a budget in milliseconds can be planned. Records of one
run only: ratios from different runs are not comparable.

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
from typing import Any, Dict, List, Tuple

LIGHTS = {"directional", "spot", "point", "rect", "disc", "sphere"}


def calibration(results: Dict[str, Any]) -> Dict[str, Any]:
    records = results.get("records")
    if not isinstance(records, list) or not records:
        raise ValueError("results.json has no records")
    groups: Dict[Tuple[str, str, str], List[Dict[str, Any]]] = defaultdict(list)
    none_ms: List[float] = []
    for r in records:
        if "plan" in r:  # scenario records (many_lights) are not per-technique measurements
            continue
        light = "ao" if r.get("light") == "none" else r.get("light")
        if light not in LIGHTS and light != "ao":
            continue
        if r["technique"] == "none" and r.get("is_default", True):
            none_ms.append(float(r["frame_ms"]["median"]))
        key = (r["technique"], light, json.dumps(r.get("params", {}), sort_keys=True))
        groups[key].append(r)
    if not none_ms:
        raise ValueError("results.json has no `none` records: no unshadowed frame to relate costs to")
    entries = []
    for (technique, light, params), rs in sorted(groups.items()):
        ratios = [float(r["ratio_to_none"]) for r in rs if r.get("ratio_to_none")]
        if not ratios:
            continue
        entry: Dict[str, Any] = {"technique": technique, "light": light, "params": json.loads(params),
                                 "cost_ratio": statistics.mean(ratios), "views": len(rs)}
        for key in ("misclassified", "mae"):
            values = [r["error"][key] for r in rs if r.get("error", {}).get(key) is not None]
            if values:
                entry[key] = statistics.mean(values)
        entries.append(entry)
    return {"format": "antumbra-calibration/1", "renderer": results.get("renderer", ""),
            "timing": results.get("timing", "wall"), "unshadowed_ms": statistics.median(none_ms),
            "techniques": entries}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("results", help="antumbra-bench's results.json")
    parser.add_argument("-o", "--output", required=True, help="the calibration file to write")
    args = parser.parse_args()
    try:
        with open(args.results, encoding="utf-8") as f:
            out = calibration(json.load(f))
    except (OSError, ValueError, KeyError) as e:
        print(f"calibrate.py: {e}", file=sys.stderr)
        return 1
    with open(args.output, "w", encoding="utf-8") as f:
        json.dump(out, f, indent=1)
    print(f"{args.output}: {len(out['techniques'])} configurations, unshadowed frame {out['unshadowed_ms']:.3f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
