#!/usr/bin/env python3
"""Bad-input battery for the command-line programs (issue 17): missing, empty, random,
truncated, cyclic and out-of-range scene files and bad flags. Each case asserts the exit
code, the message (verbatim where it is ours) and that no output was left behind.

    cli_battery.py --bin BUILD/bin --models assets/models --work DIR
"""
import argparse
import base64
import json
import os
import random
import shutil
import struct
import subprocess
import sys

failures = []


def gltf(path, positions=(0, 0, 0, 1, 0, 0, 0, 1, 0), indices=(0, 1, 2), nodes=None, index_count=None,
         meshes=True):
    """A one-triangle glTF; the arguments break it in one chosen way."""
    data = struct.pack("<%df" % len(positions), *positions) + struct.pack("<%dI" % len(indices), *indices)
    doc = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
           "nodes": nodes if nodes is not None else [{"mesh": 0} if meshes else {}],
           "buffers": [{"byteLength": len(data),
                        "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
           "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 4 * len(positions)},
                           {"buffer": 0, "byteOffset": 4 * len(positions), "byteLength": 4 * len(indices)}],
           "accessors": [{"bufferView": 0, "componentType": 5126, "count": len(positions) // 3, "type": "VEC3"},
                         {"bufferView": 1, "componentType": 5125,
                          "count": index_count if index_count is not None else len(indices), "type": "SCALAR"}]}
    if meshes:
        doc["meshes"] = [{"name": "triangle", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}]
    with open(path, "w") as f:
        json.dump(doc, f)
    return path


def check(name, cmd, code, message, out_dir, exact=False):
    if os.path.exists(out_dir):
        shutil.rmtree(out_dir)
    run = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, errors="replace", timeout=300)
    err = run.stderr.strip().splitlines()
    last = err[-1] if err else ""
    problems = []
    if run.returncode != code:
        problems.append("exit %d, expected %d" % (run.returncode, code))
    if (last != message) if exact else (message not in run.stderr):
        problems.append("stderr %r lacks %r" % (run.stderr[-500:], message))
    left = [os.path.join(d, f) for d, _, fs in os.walk(out_dir) for f in fs] if os.path.exists(out_dir) else []
    if left:
        problems.append("left output behind: %s" % left[:5])
    print("%-4s %s" % ("ok" if not problems else "FAIL", name))
    for p in problems:
        print("       " + p)
        failures.append(name)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    ap.add_argument("--models", required=True)
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    w = a.work
    if os.path.exists(w):
        shutil.rmtree(w)
    os.makedirs(w)
    render = os.path.join(a.bin, "antumbra-render")
    bench = os.path.join(a.bin, "antumbra-bench")
    out = os.path.join(w, "out")
    report = os.path.join(w, "report")

    cube = os.path.join(a.models, "simple", "cube.glb")
    with open(cube, "rb") as f:
        cube_bytes = f.read()
    files = {}
    files["empty.glb"] = b""
    files["empty.gltf"] = b""
    rng = random.Random(17)
    files["random.glb"] = b"glTF" + bytes(rng.getrandbits(8) for _ in range(4096))
    files["random.gltf"] = bytes(rng.getrandbits(8) for _ in range(4096))
    files["truncated.glb"] = cube_bytes[: len(cube_bytes) // 2]
    files["truncated_header.glb"] = cube_bytes[:10]
    for name, data in files.items():
        with open(os.path.join(w, name), "wb") as f:
            f.write(data)
    p = lambda name: os.path.join(w, name)
    gltf(p("cycle.gltf"), nodes=[{"mesh": 0, "children": [1]}, {"children": [0]}])
    gltf(p("self_child.gltf"), nodes=[{"mesh": 0, "children": [0]}])
    gltf(p("bad_index.gltf"), indices=(0, 1, 3))
    gltf(p("huge_count.gltf"), index_count=1 << 40)
    gltf(p("child_out_of_range.gltf"), nodes=[{"mesh": 0, "children": [99]}])
    gltf(p("mesh_out_of_range.gltf"), nodes=[{"mesh": 5}])
    gltf(p("huge_positions.gltf"), positions=(0, 0, 0, 3e38, 0, 0, 0, 3e38, 0))
    gltf(p("singular_matrix.gltf"), nodes=[{"mesh": 0, "matrix": [1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}])
    gltf(p("no_triangles.gltf"), meshes=False)
    gltf(p("partial_triangle.gltf"), indices=(0, 1))

    def scene_cases(tool, flags, out_flag, out_path):
        base = [tool] + flags + [out_flag, out_path]
        name = os.path.basename(tool)
        missing = p("missing.glb")
        check(name + ": missing file", base + ["--scene", missing], 1, "cannot load glTF '%s'" % missing, out_path)
        for f in ["empty.glb", "empty.gltf", "random.glb", "random.gltf", "truncated.glb", "truncated_header.glb"]:
            check(name + ": " + f, base + ["--scene", p(f)], 1, "cannot load glTF '%s'" % p(f), out_path)
        expect = {
            "cycle.gltf": "glTF '%s': node 0 is its own ancestor (a cycle)",
            "self_child.gltf": "glTF '%s': node 0 is its own ancestor (a cycle)",
            "bad_index.gltf": "glTF '%s': mesh 'triangle': index 2 is 3, POSITION has 3 vertices",
            "child_out_of_range.gltf": "glTF '%s' refers to a missing accessor, view, node or mesh",
            "mesh_out_of_range.gltf": "glTF '%s' refers to a missing accessor, view, node or mesh",
            "partial_triangle.gltf": "glTF '%s': mesh 'triangle': 2 vertex indices do not make whole triangles",
        }
        for f, m in expect.items():
            check(name + ": " + f, base + ["--scene", p(f)], 1, "%s: %s" % (name, m % p(f)), out_path, exact=True)
        # Refused by tinygltf or by our bounds check; either way with the file named.
        check(name + ": huge_count.gltf", base + ["--scene", p("huge_count.gltf")], 1, p("huge_count.gltf"), out_path)
        check(name + ": huge_positions.gltf", base + ["--scene", p("huge_positions.gltf")], 1,
              "beyond the +-1e+15 of ANTUMBRA_MAX_WORLD_COORDINATE", out_path)
        check(name + ": singular_matrix.gltf", base + ["--scene", p("singular_matrix.gltf")], 1,
              "antumbra_instance_create: model matrix is singular", out_path)

    scene_cases(render, ["--technique", "none", "--resolution", "32x32"], "--out", out)
    check("antumbra-render: no_triangles.gltf",
          [render, "--scene", p("no_triangles.gltf"), "--out", out], 1,
          "antumbra-render: scene '%s' has no triangles to render" % p("no_triangles.gltf"), out, exact=True)
    check("antumbra-render: unknown option", [render, "--bogus", "--out", out], 2, "usage: antumbra-render", out)
    check("antumbra-render: flag without value", [render, "--out", out, "--scene"], 2, "--scene needs a value", out,
          exact=True)
    check("antumbra-render: zero resolution", [render, "--resolution", "0x0", "--out", out], 2,
          "--resolution takes WxH, e.g. 640x480", out, exact=True)
    check("antumbra-render: huge resolution", [render, "--resolution", "100000x100000", "--out", out], 1,
          "antumbra-render: a 100000x100000 G-buffer does not fit this GL's texture size limit (1 to 16384 per side)",
          out, exact=True)
    check("antumbra-render: unknown light", [render, "--light", "laser", "--out", out], 1,
          "antumbra-render: unknown light type 'laser'", out, exact=True)
    check("antumbra-render: unknown technique", [render, "--technique", "raytrace", "--out", out], 1,
          "antumbra-render: --technique 'raytrace' is not a loaded plugin (loaded: ", out)

    bench_flags = ["--quick", "--no-report", "--technique", "none"]
    scene_cases(bench, bench_flags, "--report", report)
    check("antumbra-bench: no_triangles.gltf",
          [bench, "--report", report, "--no-report", "--scene", p("no_triangles.gltf")], 1,
          "antumbra-bench: scene '%s' has no triangles to measure (no mesh node with triangle primitives)"
          % p("no_triangles.gltf"), report, exact=True)
    check("antumbra-bench: unknown technique", [bench, "--report", report, "--quick", "--technique", "raytrace"], 1,
          "antumbra-bench: --technique 'raytrace' is not a loaded plugin (loaded: ", report)
    check("antumbra-bench: unknown option", [bench, "--report", report, "--bogus"], 2, "unknown option '--bogus'", report)
    check("antumbra-bench: frames 0", [bench, "--report", report, "--frames", "0"], 2,
          "--frames takes a whole number in [1, 10000], not '0'", report, exact=True)
    check("antumbra-bench: huge resolution", [bench, "--report", report, "--resolution", "100000x100000"], 2,
          "--resolution takes WxH between 8x8 and 8192x8192, not '100000x100000'", report, exact=True)
    check("antumbra-bench: light position", [bench, "--report", report, "--light-position", "1,2"], 2,
          "--light-position takes X,Y,Z, not '1,2'", report, exact=True)
    check("antumbra-bench: unknown light", [bench, "--report", report, "--quick", "--light", "laser"], 1,
          "antumbra-bench: unknown light type 'laser'", report, exact=True)
    # A light far beyond the world limit fails the run after images started: nothing stays.
    check("antumbra-bench: light beyond the world limit",
          [bench, "--report", report, "--quick", "--no-report", "--technique", "cubemap", "--light", "point",
           "--light-position", "0,1e300,0"], 1, "is beyond the +-1e+15 of ANTUMBRA_MAX_WORLD_COORDINATE", report)

    # The second scene is refused after the first one's images were written: none remain.
    check("antumbra-bench: a failing second scene",
          [bench, "--report", report, "--quick", "--no-report", "--technique", "none", "--scene", cube,
           "--scene", p("huge_positions.gltf")], 1, "beyond the +-1e+15 of ANTUMBRA_MAX_WORLD_COORDINATE", report)

    print("%d case(s) failed" % len(failures) if failures else "all cases passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
