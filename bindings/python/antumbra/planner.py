"""The planner (include/antumbra/planner.h): per light and frame, skip, which technique
with which parameters, or reuse of a cached result; then run the plan."""
from __future__ import annotations

import ctypes
import json
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Dict, List, Optional, Sequence, Union

from . import _abi
from ._owned import OwnedHandle
from .frame import Frame
from .gl_names import GLName, gl_name
from .technique import SKIP_REASONS

if TYPE_CHECKING:
    from .context import Context
    from .plugin import Plugin
    from .scene import Scene, SceneLight

POLICIES = {"exact": _abi.POLICY_EXACT, "max_error": _abi.POLICY_MAX_ERROR,
            "budget_ms": _abi.POLICY_BUDGET_MS}
ACTIONS = {_abi.PLAN_SKIP: "skip", _abi.PLAN_RUN: "run", _abi.PLAN_REUSE: "reuse"}


@dataclass(frozen=True)
class PlanEntry:
    """One decision of a plan (antumbra_plan_entry)."""
    action: str                      # "skip" | "run" | "reuse"
    light_id: int                    # 0 for the ambient-occlusion entry
    skip_reason: str                 # "none" unless skipped
    technique: Optional[str]         # the plugin chosen (for a skip: whose reach pass writes it)
    params: Dict[str, float]         # the planned configuration: every parameter by name
    hard_by_penumbra: bool
    predicted_ms: float
    predicted_error: float
    penumbra_pixels: float           # -1 for punctual lights
    executed: bool
    cached: bool
    pass_count: int
    gpu_ms: float


class Planner(OwnedHandle):
    """Made by Context.create_planner(calibration=None): a cost/accuracy model from a
    calibration file (or $ANTUMBRA_CALIBRATION, or the documented defaults)."""

    def __init__(self, context: "Context", calibration: Optional[Union[str, Path]] = None):
        self._context = context
        self._lib = context._lib
        desc = _abi.new(_abi.antumbra_planner_desc)
        if calibration is not None:
            desc.calibration_path = str(calibration).encode()
        pointer = _abi.PlannerPtr()
        self._lib.antumbra_planner_create(context, ctypes.byref(desc), ctypes.byref(pointer))
        self._pointer = pointer
        context._adopt(self)
        self._scene: Optional["Scene"] = None

    _destroy_function = "antumbra_planner_destroy"
    _null_pointer = _abi.PlannerPtr

    def _closed_message(self) -> str:
        return "the planner is closed"

    def plan(self, scene: "Scene", frame: Frame, policy: str = "exact", *,
             lights: Optional[Sequence["SceneLight"]] = None, max_misclassified: float = 0.0,
             max_mae: float = 0.0, budget_ms: float = 0.0, ambient_occlusion: bool = False,
             culling: bool = True, reuse: bool = True, keep_outputs: bool = False,
             relative_targets: bool = False, depth_bounds: bool = False) -> List[PlanEntry]:
        """Plans `lights` (None = every light of the scene) for the camera of `frame`
        under a policy: "exact", "max_error" (max_misclassified for hard lights, max_mae
        for soft ones and AO; with relative_targets, added to the most accurate
        configuration's predicted error) or "budget_ms". [no-gl]; with depth_bounds
        [gl]: lights whose reach meets no surface in the frame's depth texture (which must
        hold this frame's depth) are skipped too. Returns the entries."""
        self._require_open()
        scene._require_open()
        if policy not in POLICIES:
            raise ValueError(f"policy {policy!r} is not one of {', '.join(POLICIES)}")
        raw = _abi.new(_abi.antumbra_plan_policy)
        raw.kind = POLICIES[policy]
        raw.flags = ((_abi.PLAN_AMBIENT_OCCLUSION if ambient_occlusion else 0)
                     | (0 if culling else _abi.PLAN_NO_CULLING) | (0 if reuse else _abi.PLAN_NO_REUSE)
                     | (_abi.PLAN_KEEP_OUTPUTS if keep_outputs else 0)
                     | (_abi.PLAN_RELATIVE_TARGETS if relative_targets else 0)
                     | (_abi.PLAN_DEPTH_BOUNDS if depth_bounds else 0))
        raw.max_misclassified = max_misclassified
        raw.max_mae = max_mae
        raw.budget_ms = budget_ms
        handles = None
        count = 0
        if lights is not None:
            count = len(lights)
            handles = (_abi.antumbra_light * max(1, count))()
            for i, light in enumerate(lights):
                light._require_live()
                handles[i] = light._handle
        desc = frame.to_abi()
        self._lib.antumbra_plan(self, scene, handles, count, ctypes.byref(desc), ctypes.byref(raw))
        self._scene = scene
        return self.entries

    @property
    def entries(self) -> List[PlanEntry]:
        self._require_open()
        out = []
        for i in range(self._lib.antumbra_plan_entry_count(self)):
            e = _abi.new(_abi.antumbra_plan_entry)
            self._lib.antumbra_plan_get_entry(self, i, ctypes.byref(e))
            plugin: Optional["Plugin"] = self._context._plugin_object(e.plugin) if e.plugin else None
            params: Dict[str, float] = {}
            if plugin is not None:
                # The entry lists only values that differ from the defaults: the rest are those.
                by_id = {p.id: p.name for p in plugin.parameters}
                params = {p.name: float(p.default) for p in plugin.parameters}
                for k in range(e.param_count):
                    params[by_id.get(e.param_ids[k], str(e.param_ids[k]))] = float(e.param_values[k])
            out.append(PlanEntry(
                action=ACTIONS.get(e.action, "unknown"), light_id=int(e.light.id),
                skip_reason=SKIP_REASONS.get(int(e.skip_reason), "unknown"),
                technique=plugin.name if plugin is not None else None, params=params,
                hard_by_penumbra=bool(e.hard_by_penumbra), predicted_ms=float(e.predicted_ms),
                predicted_error=float(e.predicted_error), penumbra_pixels=float(e.penumbra_pixels),
                executed=bool(e.executed), cached=bool(e.cached), pass_count=int(e.pass_count),
                gpu_ms=float(e.gpu_ms)))
        return out

    def execute(self, scene: "Scene", frame: Frame, outputs: Sequence[GLName], *,
                gpu_time: bool = False) -> List[PlanEntry]:
        """Runs the plan: entry i writes into outputs[i] (a texture or GL name). [gl]"""
        self._require_open()
        scene._require_open()
        names = (ctypes.c_uint32 * max(1, len(outputs)))(*[gl_name(o) for o in outputs])
        count = self._lib.antumbra_plan_entry_count(self)
        if len(outputs) < count:
            raise ValueError(f"the plan has {count} entries and {len(outputs)} outputs were given")
        desc = frame.to_abi()
        self._context._flush_deferred()
        self._lib.antumbra_plan_execute(self, scene, ctypes.byref(desc), names,
                                        _abi.STATS_GPU_TIME if gpu_time else 0)
        return self.entries

    @property
    def report(self) -> Dict[str, Any]:
        """The plan report (antumbra_plan_report) parsed from its JSON."""
        self._require_open()
        text = self._lib.antumbra_plan_report(self)
        report: Dict[str, Any] = json.loads(text.decode()) if text else {}
        return report

    def __repr__(self) -> str:
        return f"<antumbra.Planner{' (closed)' if self.closed else ''}>"
