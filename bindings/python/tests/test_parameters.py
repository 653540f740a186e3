"""Plugins and parameters as Python objects: what the binding reads is what the C API
reports (a C++ program's --describe), values round-trip, and refused values raise."""
from __future__ import annotations

import json
import math
import subprocess
from pathlib import Path
from typing import Any, Dict, List

import pytest

import antumbra
from antumbra import LightType, OutputKind, ParamType
from conftest import artefact, helper_plugin, plugin_files


def all_plugins() -> List[Any]:
    return ([pytest.param(("build", p.name), id=p.stem) for p in plugin_files()]
            + [pytest.param(("test", f"{n}.so"), id=f"test-plugin-{n}") for n in ("probe", "scene_echo")])


def plugin_path(where: Any) -> Path:
    kind, file_name = where
    if kind == "build":
        return artefact("ANTUMBRA_PLUGIN_DIR", "the build's plugins") / file_name
    return helper_plugin(Path(file_name).stem)


def c_description(path: Path) -> Dict[str, Any]:
    host = artefact("ANTUMBRA_CROSSCHECK_HOST", "the C++ cross-check host")
    out = subprocess.run([str(host), "--describe", str(path)], capture_output=True, text=True,
                         timeout=60)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)  # type: ignore[no-any-return]


@pytest.mark.parametrize("where", all_plugins())
def test_plugin_objects_equal_what_the_c_api_reports(ctx: antumbra.Context, where: Any) -> None:
    path = plugin_path(where)
    plugin = ctx.load_plugin(path)
    c = c_description(path)
    info = plugin.info
    assert (info.name, info.description, info.version) == (c["name"], c["description"], c["version"])
    assert Path(info.path).resolve() == Path(c["path"]).resolve() == path.resolve()
    assert info.interface_version == c["interface_version"]
    assert sum(1 << int(t) for t in info.light_types) == c["light_types"]
    assert info.output == OutputKind(c["output"]) and int(info.flags) == c["flags"]
    assert [p.name for p in plugin.parameters] == [p["name"] for p in c["params"]]
    for ours, theirs in zip(plugin.parameters, c["params"]):
        assert (ours.id, ours.description, int(ours.type), int(ours.flags)) == \
            (theirs["id"], theirs["description"], theirs["type"], theirs["flags"])
        assert (ours.min, ours.max, ours.default) == (theirs["min"], theirs["max"], theirs["default"])
        assert list(ours.enum_labels) == theirs["enum_labels"]
        assert list(ours.sweep_values) == theirs["sweep_values"]
    assert ctx.plugin(info.name) is plugin  # found by name: the same object


def test_probe_declares_one_parameter_of_each_type(probe: antumbra.Plugin) -> None:
    by_name = {p.name: p for p in probe.parameters}
    assert probe.info.light_types == frozenset({LightType.DIRECTIONAL})
    assert by_name["level"].type == ParamType.FLOAT and by_name["level"].sweep
    assert by_name["level"].sweep_values == (0.0, 0.5, 1.0)
    assert by_name["flag"].type == ParamType.BOOL and by_name["flag"].default_value is False
    assert by_name["count"].type == ParamType.INT and (by_name["count"].min, by_name["count"].max) == (1, 8)
    assert by_name["mode"].enum_labels == ("first", "second", "third")
    assert by_name["size"].needs_recreate
    assert probe.parameter("mode").id == 4


def test_probe_values_round_trip(ctx: antumbra.Context, probe: antumbra.Plugin) -> None:
    technique = ctx.create_technique(probe)
    assert dict(technique.params) == {"level": 1.0, "flag": False, "count": 4, "mode": 1, "size": 256}
    technique.params["level"] = 0.3
    technique.params["flag"] = True
    technique.params["count"] = 8
    technique.params["mode"] = "third"
    technique.params["size"] = 16
    assert dict(technique.params) == {"level": 0.3, "flag": True, "count": 8, "mode": 2, "size": 16}
    assert isinstance(technique.params["count"], int) and isinstance(technique.params["flag"], bool)
    technique.params["mode"] = 0
    assert technique.params["mode"] == 0
    with pytest.raises(ValueError, match="labels: first, second, third"):
        technique.params["mode"] = "fourth"
    with pytest.raises(TypeError):
        technique.params["level"] = "high"
    technique.reset_params()
    assert technique.params["level"] == 1.0 and technique.params["mode"] == 1
    other = ctx.create_technique(probe)  # values belong to one technique
    technique.params["count"] = 2
    assert other.params["count"] == 4


def out_of_range_values(p: antumbra.Parameter) -> List[float]:
    if p.type == ParamType.BOOL:
        return [2.0, -1.0]
    if p.type == ParamType.ENUM:
        return [float(len(p.enum_labels)), -1.0]
    values = []
    if math.isfinite(p.max):
        values.append(p.max + (1.0 if p.type == ParamType.INT else max(abs(p.max) * 0.5, 1.0)))
    if math.isfinite(p.min):
        values.append(p.min - (1.0 if p.type == ParamType.INT else max(abs(p.min) * 0.5, 1.0)))
    return values


@pytest.mark.parametrize("where", all_plugins())
def test_every_parameter_round_trips_and_refuses_out_of_range(ctx: antumbra.Context, where: Any) -> None:
    plugin = ctx.load_plugin(plugin_path(where))
    technique = ctx.create_technique(plugin)
    for p in plugin.parameters:
        assert technique.params[p.name] == p.default_value, p.name
        legal = {ParamType.BOOL: [0.0, 1.0], ParamType.ENUM: [float(i) for i in range(len(p.enum_labels))]}
        for value in legal.get(p.type, [p.min, p.max, *p.sweep_values]):
            technique.params[p.name] = p.from_abi(value)
            assert technique.params[p.name] == p.from_abi(value), (p.name, value)
        technique.params[p.name] = p.default_value
        for value in out_of_range_values(p):
            with pytest.raises(antumbra.OutOfRangeError) as caught:
                technique.set_param(p.name, value)
            assert caught.value.message
            assert technique.params[p.name] == p.default_value, f"{p.name} changed by a refused {value}"
        if p.type in (ParamType.INT, ParamType.ENUM):
            with pytest.raises(antumbra.InvalidArgumentError):
                technique.set_param(p.name, (p.min if p.type == ParamType.INT else 0) + 0.5)
