"""The ctypes declarations match the C compiler's layout of antumbra.h, field by field.

antumbra-abi-layout (tests/python/abi_layout.c, C99, only the public header) prints the
size, alignment, and every field's offset and size of each public struct, and the values
of the constants; a mismatch here would otherwise corrupt memory silently at run time."""
from __future__ import annotations

import ctypes
import json
import re
import subprocess
from typing import Any, Dict

import pytest

from antumbra import _abi
from conftest import REPO_ROOT, artefact


@pytest.fixture(scope="module")
def c_layout() -> Dict[str, Any]:
    binary = artefact("ANTUMBRA_ABI_LAYOUT", "the C layout printer")
    out = subprocess.run([str(binary)], check=True, capture_output=True, text=True).stdout
    return json.loads(out)  # type: ignore[no-any-return]


def python_layout(struct: Any) -> Dict[str, Any]:
    fields = [{"name": name, "offset": getattr(struct, name).offset,
               "size": getattr(struct, name).size} for name, *_ in struct._fields_]
    return {"size": ctypes.sizeof(struct), "align": ctypes.alignment(struct), "fields": fields}


def test_every_public_struct_is_declared_once(c_layout: Dict[str, Any]) -> None:
    assert sorted(c_layout["structs"]) == sorted(_abi.STRUCTS)


@pytest.mark.parametrize("name", sorted(_abi.STRUCTS))
def test_struct_layout_matches_c(c_layout: Dict[str, Any], name: str) -> None:
    expected = c_layout["structs"][name]
    actual = python_layout(_abi.STRUCTS[name])
    assert [f["name"] for f in actual["fields"]] == [f["name"] for f in expected["fields"]], \
        f"{name}: fields differ"
    for c_field, py_field in zip(expected["fields"], actual["fields"]):
        assert py_field == c_field, f"{name}.{c_field['name']}: ctypes {py_field} != C {c_field}"
    assert actual["size"] == expected["size"], f"sizeof({name})"
    assert actual["align"] == expected["align"], f"alignment of {name}"


def test_constants_match_c(c_layout: Dict[str, Any]) -> None:
    constants = dict(c_layout["constants"])
    assert constants.pop("ANTUMBRA_VERSION_MAJOR") == _abi.ABI_MAJOR
    assert constants.pop("ANTUMBRA_VERSION_MINOR") >= _abi.ABI_MIN_MINOR
    wrong = {}
    for c_name, value in constants.items():
        py_name = c_name[len("ANTUMBRA_"):]
        if getattr(_abi, py_name, None) != value:
            wrong[c_name] = (value, getattr(_abi, py_name, "missing"))
    assert not wrong, f"constants differ (C, Python): {wrong}"


def test_callback_types_are_pointer_sized(c_layout: Dict[str, Any]) -> None:
    fields = {f["name"]: f for f in c_layout["structs"]["antumbra_context_desc"]["fields"]}
    assert ctypes.sizeof(_abi.get_proc_address_fn) == fields["get_proc_address"]["size"]
    assert ctypes.sizeof(_abi.log_fn) == fields["log"]["size"]


def test_every_function_of_the_table_exists_with_its_declared_types() -> None:
    lib = ctypes.CDLL(str(artefact("ANTUMBRA_LIBRARY", "libantumbra")))
    from antumbra.errors import raise_status
    _abi.bind(lib, raise_status)
    for name, restype, argtypes, errors in _abi.FUNCTIONS:
        function = getattr(lib, name)
        assert function.restype is restype and function.argtypes == list(argtypes), name
        assert (function.errcheck is not None) == (errors is not None), name


def test_the_table_binds_every_function_of_the_header() -> None:
    """A function added to antumbra.h and not to the table fails here, not in a user's hands."""
    header = "".join((REPO_ROOT / "include" / "antumbra" / name).read_text() for name in ("antumbra.h", "planner.h"))
    declared = set(re.findall(r"ANTUMBRA_API\s+[\w\s\*]+?\b(antumbra_\w+)\s*\(", header))
    assert len(declared) > 30
    assert declared == {name for name, *_ in _abi.FUNCTIONS}
