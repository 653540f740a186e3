#!/usr/bin/env python3
"""Drives the windowed viewer under Xvfb with scripted input (--at FRAME:ACTION) and checks
what a person would see: the interface and a shadowed scene in the screenshot, shadow
pixels that change with the technique, --record rows, the accuracy overlay of an exact
technique, and a window that survives being resized to 1x1 and minimised.

    check_viewer.py VIEWER OUT_DIR MODE    (MODE: interface, side_by_side, record, accuracy, resize,
                                           gltf, drag, widgets, ambient, plan)
"""
import csv
import math
import os
import re
import subprocess
import sys

import matplotlib.image as mpimg
import numpy as np

SIZE = (800, 450)          # window, in pixels (Xvfb has no high-DPI scaling)
PANEL = 360                # the interface panel's width at content scale 1 (main.cpp)
ASSETS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "assets", "models")


def run(viewer, args, timeout=600):
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 1280x720x24", viewer,
           "--size", f"{SIZE[0]}x{SIZE[1]}"] + args
    print("$", " ".join(cmd))
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    print(r.stdout, r.stderr)
    if r.returncode != 0:
        raise AssertionError(f"the viewer exited with {r.returncode}")
    return r.stdout


def image(path):
    a = mpimg.imread(path)[:, :, :3].astype(np.float64)
    if a.shape[:2] != (SIZE[1], SIZE[0]):
        raise AssertionError(f"{path} is {a.shape[1]}x{a.shape[0]}, expected {SIZE[0]}x{SIZE[1]}")
    return a


def luminance(a):
    return a @ np.array([0.2126, 0.7152, 0.0722])


def check(condition, message):
    print(("ok:   " if condition else "FAIL: ") + message)
    if not condition:
        raise AssertionError(message)


def scene_shown(a, what):
    view = a[:, PANEL + 4:]
    differs = np.any(np.abs(view - view[0, -1]) > 0.05, axis=2).mean()
    check(differs > 0.3, f"{what}: {differs:.1%} of the view shows the scene (> 30 %)")


def interface(viewer, out):
    lit, shadowed, wiped = (os.path.join(out, n) for n in ("none.png", "volumes.png", "wipe.png"))
    for p in (lit, shadowed, wiped):
        if os.path.exists(p):
            os.remove(p)
    run(viewer, ["--technique", "none", "--frames", "10", "--at", f"3:screenshot={lit}",
                 "--at", "4:technique=volumes", "--at", f"6:screenshot={shadowed}", "--at", "7:compare=none",
                 "--screenshot", wiped])
    a, b = image(lit), image(shadowed)
    # The panel: ImGui's dark window with text on it (bright glyph pixels in many rows).
    panel = b[:, 4:PANEL - 4]
    text = luminance(panel) > 0.55
    rows_with_text = text.any(axis=1).mean()
    check(np.median(luminance(panel)) < 0.2, f"the panel is dark (median {np.median(luminance(panel)):.2f})")
    check(rows_with_text > 0.3, f"the panel has text in {rows_with_text:.0%} of its rows (> 30 %)")
    check(0.005 < text.mean() < 0.4, f"glyph pixels cover {text.mean():.1%} of the panel")
    scene_shown(b, "volumes")
    # Shadows: the same view, lights and shading; only the technique changed. Volumes can
    # only darken pixels (visibility 1 -> 0); a real shadow is a sizeable darker region.
    view_a, view_b = luminance(a[:, PANEL + 4:]), luminance(b[:, PANEL + 4:])
    darker = (view_a - view_b > 0.1).mean()
    brighter = (view_b - view_a > 0.1).mean()
    check(darker > 0.015, f"switching none -> volumes darkens {darker:.1%} of the view (> 1.5 %): the shadows")
    check(brighter < 0.002, f"and brightens {brighter:.2%} (< 0.2 %)")
    # The shadow lies on the ground, in the lower part of the view, not only on the models.
    lower = (view_a - view_b > 0.1)[SIZE[1] // 2:].mean()
    check(lower > 0.015, f"{lower:.1%} of the lower half is shadowed (> 1.5 %)")
    # The wipe: volumes left of the line (at the middle of the view), none right of it, in
    # one frame. Below the technique labels at the top, each side matches its own shot.
    w = image(wiped)
    line = PANEL + (SIZE[0] - PANEL) // 2
    left, right = slice(PANEL + 4, line - 2), slice(line + 2, SIZE[0])
    rows = slice(30, SIZE[1])
    left_err = np.abs(w[rows, left] - b[rows, left]).max()
    right_err = np.abs(w[rows, right] - a[rows, right]).max()
    check(left_err < 0.02, f"left of the wipe is volumes (max difference {left_err:.3f})")
    check(right_err < 0.02, f"right of the wipe is none (max difference {right_err:.3f})")
    for side, name in ((left, "left"), (right, "right")):
        differs = np.abs(a[rows, side] - b[rows, side]).max()
        check(differs > 0.1, f"the two techniques differ {name} of the line ({differs:.2f}): the wipe shows both")


def side_by_side(viewer, out):
    """Two half views of one camera: volumes left, none right; the same geometry in both
    halves, the shadows in the left one only."""
    shot = os.path.join(out, "side_by_side.png")
    run(viewer, ["--technique", "volumes", "--compare", "none", "--at", "0:side-by-side", "--frames", "3",
                 "--screenshot", shot])
    v = image(shot)[30:, PANEL:]          # below the technique labels
    half = v.shape[1] // 2
    left, right = v[:, 4:half - 4], v[:, half + 4:2 * half - 4]   # away from the separating line
    sky_l = np.all(np.abs(left - left[0, 0]) < 0.01, axis=2)
    sky_r = np.all(np.abs(right - right[0, 0]) < 0.01, axis=2)
    check(0.05 < sky_r.mean() < 0.95, f"the right half shows sky and scene ({sky_r.mean():.0%} sky)")
    check((sky_l ^ sky_r).mean() < 0.01, f"both halves see the same scene ({(sky_l ^ sky_r).mean():.2%} of the sky differs;"
                                         f" the light handle is drawn on the left)")
    darker = (luminance(right) - luminance(left) > 0.1).mean()
    brighter = (luminance(left) - luminance(right) > 0.1).mean()
    check(darker > 0.015, f"the left half (volumes) is darker in {darker:.1%} of its pixels: its shadows")
    check(brighter < 0.01, f"and brighter in {brighter:.2%} (< 1 %: the handle)")


def record(viewer, out):
    path = os.path.join(out, "record.csv")
    if os.path.exists(path):
        os.remove(path)
    frames = 12
    run(viewer, ["--demo", "--frames", str(frames), "--record", path, "--at", "2:light=spot"])
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    check(len(rows) == frames, f"{len(rows)} rows for {frames} frames")
    check([int(r["frame"]) for r in rows] == list(range(frames)), "one row per frame, in order")
    for r in rows:
        for key in ("frame_ms", "gpu_ms", "time_s"):
            v = float(r[key])
            if not (math.isfinite(v) and v >= 0):
                check(False, f"frame {r['frame']}: {key} = {r[key]} is not a finite time")
        check(float(r["frame_ms"]) > 0, f"frame {r['frame']}: frame_ms {r['frame_ms']} > 0")
        passes = [p for p in r["pass_gpu_ms"].split(";") if p]
        total = sum(float(p.split("=")[1]) for p in passes)
        check(all(math.isfinite(float(p.split("=")[1])) for p in passes), f"frame {r['frame']}: per-pass times finite")
        check(abs(total - float(r["gpu_ms"])) <= 1e-3 * max(1.0, total) + 2e-4 * len(passes),
              f"frame {r['frame']} ({r['technique']}): passes {total:.4f} ms sum to gpu_ms {r['gpu_ms']}")
        check(r["settings"] != "" or r["technique"] == "none", f"frame {r['frame']}: settings '{r['settings'][:40]}'")
    techniques = {r["technique"] for r in rows}
    check(len(techniques) >= 3, f"the tour showed {sorted(techniques)}")
    check(any(r["compare"] for r in rows), "the tour wiped two techniques in some shot")
    timed = [r for r in rows if r["technique"] != "none" and float(r["gpu_ms"]) > 0]
    check(len(timed) > 0, "shadowing frames report GPU time per pass")
    check(any("spot" in r["lights"] for r in rows[3:]), "the added spot light is recorded")


def accuracy_line(stdout, technique):
    m = re.search(r"accuracy: " + technique + r", light \d+ \((\w+)\): ([0-9.]+) % misclassified \((\d+) of (\d+)",
                  stdout)
    check(m is not None, f"the viewer printed the overlay's figures for {technique}")
    return float(m.group(2)), int(m.group(4))


def accuracy(viewer, out):
    before, shot = os.path.join(out, "accuracy_before.png"), os.path.join(out, "accuracy.png")
    stdout = run(viewer, ["--technique", "volumes", "--accuracy", "--frames", "3", "--at", f"0:screenshot={before}",
                          "--screenshot", shot])
    percent, compared = accuracy_line(stdout, "volumes")
    check(compared > 50000, f"{compared} pixels compared (> 50000)")
    check(percent <= 0.05, f"volumes: {percent} % misclassified (<= 0.05 %)")
    # The same view before the overlay arrived and with it: only the error map differs, and it
    # is drawn in the error image's greys (agreement) over the surfaces.
    a, b = image(before)[:, PANEL + 4:], image(shot)[:, PANEL + 4:]
    changed = np.any(np.abs(a - b) > 0.05, axis=2)
    check(changed.mean() > 0.2, f"the error overlay changes {changed.mean():.0%} of the view (> 20 %)")
    saturation = b.max(axis=2) - b.min(axis=2)
    check(np.median(saturation[changed]) < 0.08, "where it is drawn it is grey: technique and reference agree")
    # The same measurement must see an unshadowed technique as wrong: the check can fail.
    stdout = run(viewer, ["--technique", "none", "--accuracy", "--frames", "3"])
    percent_none, _ = accuracy_line(stdout, "none")
    check(percent_none > 1.0, f"none (no shadows at all): {percent_none} % misclassified (> 1 %)")
    # A soft (area) light: the reference averages the emitter; MAE is what is reported.
    stdout = run(viewer, ["--technique", "none", "--at", "0:light=rect", "--at", "1:accuracy", "--frames", "3"])
    m = re.search(r"accuracy: none, light 1 \(area rect\): MAE ([0-9.]+), RMSE ([0-9.]+) over (\d+)", stdout)
    check(m is not None, "the overlay of a rect light reports MAE and RMSE")
    check(float(m.group(1)) > 0.005 and int(m.group(3)) > 50000,
          f"none under a rect light: MAE {m.group(1)} over {m.group(3)} px (unshadowed, so > 0.005)")


def resize(viewer, out):
    shot = os.path.join(out, "resized.png")
    if os.path.exists(shot):
        os.remove(shot)
    tiny = os.path.join(out, "one_pixel.png")
    run(viewer, ["--technique", "shadowmap", "--frames", "12", "--at", "2:resize=1x1", "--at", f"3:screenshot={tiny}",
                 "--at", "4:resize=1x300",
                 "--at", "5:iconify", "--at", "7:restore", "--at", f"8:resize={SIZE[0]}x{SIZE[1]}",
                 "--screenshot", shot])
    a = mpimg.imread(tiny)
    check(a.shape[:2] == (1, 1), f"the window really was 1x1 (its screenshot is {a.shape[1]}x{a.shape[0]})")
    scene_shown(image(shot), "after 1x1, 1x300 and minimise")


def write_gltf(path, light_color=(1, 1, 1)):
    """A red box over a green ground, lit by one KHR_lights_punctual spot light from the side."""
    import base64
    import json
    import struct
    plane = [(-3, 0, -3), (3, 0, -3), (3, 0, 3), (-3, 0, 3)]
    plane_idx = [0, 2, 1, 0, 3, 2]   # counter-clockwise seen from above
    box = [(x, y, z) for x in (-0.5, 0.5) for y in (0.2, 1.2) for z in (-0.5, 0.5)]
    faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    box_idx = []
    for a, b, c, d in faces:
        box_idx += [a, b, c, a, c, d]
    blob = b""
    views, accessors = [], []

    def add(data, fmt, count, target, acc_type, component, minmax=None):
        nonlocal blob
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data), "target": target})
        a = {"bufferView": len(views) - 1, "componentType": component, "count": count, "type": acc_type}
        if minmax:
            a["min"], a["max"] = minmax
        accessors.append(a)
        blob += data + b"\0" * ((4 - len(data) % 4) % 4)
        return len(accessors) - 1

    def mesh_accessors(vertices, indices):
        pos = add(struct.pack(f"<{3 * len(vertices)}f", *[c for v in vertices for c in v]), None, len(vertices),
                  34962, "VEC3", 5126, ([min(v[i] for v in vertices) for i in range(3)],
                                        [max(v[i] for v in vertices) for i in range(3)]))
        idx = add(struct.pack(f"<{len(indices)}I", *indices), None, len(indices), 34963, "SCALAR", 5125)
        return pos, idx

    pp, pi = mesh_accessors(plane, plane_idx)
    bp, bi = mesh_accessors(box, box_idx)
    d = np.array([-1.5, -3.0, 0.6])
    d /= np.linalg.norm(d)
    axis = np.cross([0, 0, -1], d)
    angle = math.acos(float(np.dot([0, 0, -1], d)))
    axis /= np.linalg.norm(axis)
    q = list(axis * math.sin(angle / 2)) + [math.cos(angle / 2)]
    gltf = {
        "asset": {"version": "2.0"},
        "extensionsUsed": ["KHR_lights_punctual"],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"type": "spot", "color": list(light_color), "intensity": 10, "spot": {"outerConeAngle": 0.9}}]}},
        "scene": 0,
        "scenes": [{"nodes": [0, 1, 2]}],
        "nodes": [{"mesh": 0, "name": "ground"}, {"mesh": 1, "name": "box"},
                  {"name": "lamp", "translation": [1.5, 3.0, -0.6], "rotation": q,
                   "extensions": {"KHR_lights_punctual": {"light": 0}}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": pp}, "indices": pi, "material": 0}]},
                   {"primitives": [{"attributes": {"POSITION": bp}, "indices": bi, "material": 1}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.15, 0.7, 0.15, 1], "metallicFactor": 0,
                                                "roughnessFactor": 0.8}},
                      {"pbrMetallicRoughness": {"baseColorFactor": [0.85, 0.1, 0.1, 1], "metallicFactor": 0,
                                                "roughnessFactor": 0.5}}],
        "buffers": [{"byteLength": len(blob),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}],
        "bufferViews": views,
        "accessors": accessors,
    }
    with open(path, "w") as f:
        json.dump(gltf, f)


def gltf(viewer, out):
    scene, shot, rec = (os.path.join(out, n) for n in ("lamp.gltf", "lamp.png", "lamp.csv"))
    write_gltf(scene)
    # The colours are checked before the overlay arrives (the overlay paints the error image).
    stdout = run(viewer, ["--scene", scene, "--technique", "volumes", "--accuracy", "--frames", "3",
                          "--record", rec, "--at", f"0:screenshot={shot}"])
    with open(rec, newline="") as f:
        rows = list(csv.DictReader(f))
    check(all(r["lights"] == "spot" for r in rows), f"the file's KHR_lights_punctual spot is the rig's light: "
                                                  f"{rows[0]['lights']}")
    view = image(shot)[:, PANEL + 4:]
    red = (view[:, :, 0] > view[:, :, 1] + 0.25).mean()
    green = (view[:, :, 1] > view[:, :, 0] + 0.15).mean()
    check(red > 0.01, f"the box's base colour factor shows: {red:.1%} of the view is red")
    check(green > 0.1, f"the ground's shows: {green:.1%} of the view is green")
    percent, compared = accuracy_line(stdout, "volumes")
    check(percent <= 0.05 and compared > 10000, f"volumes under the file's spot light: {percent} % misclassified")
    # The light's KHR_lights_punctual colour reaches the shading: an orange lamp (blue 0.2)
    # takes most of the blue out of the lit ground.
    orange_scene, orange_shot = os.path.join(out, "lamp_orange.gltf"), os.path.join(out, "lamp_orange.png")
    write_gltf(orange_scene, (1.0, 0.6, 0.2))
    run(viewer, ["--scene", orange_scene, "--technique", "volumes", "--frames", "2", "--screenshot", orange_shot])
    white = image(shot)[:, PANEL + 4:]
    orange = image(orange_shot)[:, PANEL + 4:]
    lit = (white[:, :, 1] > 0.5) & (white[:, :, 1] > white[:, :, 0] + 0.15)
    check(lit.mean() > 0.05, f"{lit.mean():.0%} of the view is lit ground")
    ratio = orange[lit][:, 2].mean() / white[lit][:, 2].mean()
    check(ratio < 0.8, f"under the orange lamp the lit ground keeps {ratio:.0%} of its blue (< 80 %; 100 % if the colour were lost)")
    # A base colour texture (Cesium's BoxTextured: white factor, a blue and green logo).
    textured = os.path.join(out, "box_textured.png")
    run(viewer, ["--scene", os.path.join(ASSETS, "simple", "BoxTextured_khronos.glb"), "--technique", "volumes",
                 "--frames", "2", "--screenshot", textured])
    view = image(textured)[:, PANEL + 4:]
    r, g, b = view[:, :, 0], view[:, :, 1], view[:, :, 2]
    blue, green = ((b > r + 0.2) & (b > g)).mean(), ((g > r + 0.05) & (g > b + 0.1)).mean()
    check(blue > 0.003 and green > 0.003, f"the texture shows on the box: {blue:.1%} blue, {green:.1%} green pixels")


def sky(a):
    """Pixels showing the background (the view's top-right colour): where the camera looks."""
    view = a[:, PANEL + 4:]
    return np.all(np.abs(view - view[0, -1]) < 0.01, axis=2)


def drag(viewer, out):
    """Drags the directional light's handle with the (scripted) mouse: its shadows move and
    the camera does not; dragging empty sky instead orbits the camera (so the check can fail)."""
    before, after, orbited = (os.path.join(out, n) for n in ("drag_before.png", "drag_after.png", "orbit.png"))
    probe = run(viewer, ["--technique", "volumes", "--frames", "1"])
    m = re.search(r"handle: light 0 position at ([0-9.-]+),([0-9.-]+)", probe)
    aim = re.search(r"handle: light 0 aim at ([0-9.-]+),([0-9.-]+)", probe)
    check(m is not None and aim is not None, "the viewer told where light 0's handles are")
    x, y = float(m.group(1)), float(m.group(2))
    # The handles and the line between them move with the drag: the camera is judged
    # outside the box they can cover.
    xs, ys = [x, x + 90, float(aim.group(1))], [y, y + 40, float(aim.group(2))]
    keep = np.ones((SIZE[1], SIZE[0] - PANEL - 4), bool)
    keep[max(0, int(min(ys)) - 15):int(max(ys)) + 15, max(0, int(min(xs)) - 15 - PANEL - 4):int(max(xs)) + 15 - PANEL - 4] = False
    check(PANEL < x < SIZE[0] and 0 < y < SIZE[1], f"the handle ({x:.0f}, {y:.0f}) is inside the view")
    def gesture(x0, y0, dx, dy):
        steps = [f"2:mouse={x0},{y0}", f"3:mouse={x0},{y0},down"]
        steps += [f"{4 + k}:mouse={x0 + dx * (k + 1) / 4},{y0 + dy * (k + 1) / 4}" for k in range(4)]
        steps += [f"8:mouse={x0 + dx},{y0 + dy},up", "9:mouse=off"]
        return [arg for s in steps for arg in ("--at", s)]
    run(viewer, ["--technique", "volumes", "--frames", "11", "--at", f"1:screenshot={before}", "--screenshot", after]
        + gesture(x, y, 90, 40))
    a, b = image(before), image(after)
    moved = np.any(np.abs(a[:, PANEL + 4:] - b[:, PANEL + 4:]) > 0.1, axis=2).mean()
    camera_moved = (sky(a) ^ sky(b))[keep].mean()
    check(moved > 0.01, f"dragging the light handle changed {moved:.1%} of the view (> 1 %): its shadows moved")
    check(camera_moved < 0.002, f"and the camera stayed ({camera_moved:.2%} of the sky changed, < 0.2 %)")
    run(viewer, ["--technique", "volumes", "--frames", "11", "--screenshot", orbited]
        + gesture(SIZE[0] - 30, 20, -90, 0))
    orbit_moved = (sky(a) ^ sky(image(orbited)))[keep].mean()
    check(orbit_moved > 0.01, f"dragging the empty sky orbits instead ({orbit_moved:.1%} of the sky changed)")


class Skip(Exception):
    pass


def plugin_info():
    """The plugins' declarations as the Python binding reads them."""
    import json
    env = dict(os.environ, PYTHONPATH=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                                  "bindings", "python"))
    if os.environ.get("ANTUMBRA_SANITIZER_PRELOAD"):
        # A sanitizer build's library in an interpreter without ASan: its runtimes first, and
        # no leak check of the interpreter's own allocations (the viewer keeps its own).
        env["LD_PRELOAD"] = os.environ["ANTUMBRA_SANITIZER_PRELOAD"]
        env["ASAN_OPTIONS"] = "detect_leaks=0:allocator_may_return_null=1"
    return json.loads(subprocess.run([sys.executable, "-m", "antumbra", "info", "--json"], env=env, check=True,
                                     capture_output=True, text=True, timeout=120).stdout)


def ambient(viewer, out):
    """An ambient-occlusion technique's mask scales the ambient term only: switching it on
    darkens creases and contacts and brightens nothing."""
    ao = [p["name"] for p in plugin_info()["plugins"] if p["output"] == "ambient_occlusion"]
    if not ao:
        raise Skip("no ambient-occlusion plugin is loaded")
    plain, occluded = os.path.join(out, "no_ao.png"), os.path.join(out, "ao.png")
    run(viewer, ["--technique", "volumes", "--frames", "6", "--at", f"2:screenshot={plain}", "--at", f"3:ao={ao[0]}",
                 "--screenshot", occluded])
    a, b = luminance(image(plain)[:, PANEL + 4:]), luminance(image(occluded)[:, PANEL + 4:])
    darker, brighter = ((a - b) > 0.02).mean(), ((b - a) > 0.02).mean()
    check(darker > 0.003, f"{ao[0]} darkens {darker:.1%} of the view (> 0.3 %)")
    check(brighter < 0.001, f"and brightens {brighter:.2%} (< 0.1 %)")


def widgets(viewer, out):
    """Every parameter of every plugin gets the widget its description calls for, checked
    against the plugins' declarations as the Python binding reads them (another reader of
    the same ABI): bool -> checkbox, enum -> combo of its labels, int/float -> slider over
    [min, max], logarithmic exactly where LOG_SCALE is declared."""
    import json
    stdout = run(viewer, ["--frames", "1", "--print-widgets"])
    shown = {}
    for line in stdout.splitlines():
        if line.startswith("widget "):
            key, rest = line[len("widget "):].split(" ", 1)
            shown[key] = rest
    info = plugin_info()
    expected = {}
    for plugin in info["plugins"]:
        for p in plugin["parameters"]:
            kind = {"bool": "checkbox", "enum": "combo", "int": "slider_int", "float": "slider_float"}[p["type"]]
            text = kind
            if kind.startswith("slider"):
                text += f" {p['min']:.9g}..{p['max']:.9g}" + (" log" if "log_scale" in p["flags"] else "")
            if kind == "combo":
                text += " " + "|".join(p["enum_labels"])
            expected[f"{plugin['name']}.{p['name']}"] = text
    check(len(expected) > 0, f"{len(expected)} parameters declared by {len(info['plugins'])} plugins")
    check(set(shown) == set(expected), f"the viewer shows a widget for each of them ({len(shown)} widgets)")
    for key in sorted(expected):
        check(shown[key] == expected[key], f"{key}: {shown[key]}")
    check(any(v.endswith(" log") for v in shown.values()), "some slider is logarithmic (a LOG_SCALE parameter)")


def plan_blocks(stdout):
    """The planner's decisions as the viewer prints them when they change: a list of
    (policy, [(light, type, action, technique, rest)])."""
    blocks = []
    for line in stdout.splitlines():
        if line.startswith("plan: policy "):
            blocks.append((line[len("plan: policy "):], []))
        elif line.startswith("plan: light ") and blocks:
            m = re.match(r"plan: light (\d+) \(([^)]*)\): (run|reuse|skip) (\S+)(.*)", line)
            check(m is not None, f"a plan line reads 'light I (TYPE): ACTION TECHNIQUE ...': {line!r}")
            blocks[-1][1].append((int(m.group(1)), m.group(2), m.group(3), m.group(4), m.group(5)))
        elif line.startswith("plan: error"):
            raise AssertionError(line)
    return blocks


def plan(viewer, out):
    """The planner as the shadow source: every enabled light gets a decision the panel and
    stdout show; under the exact policy each light runs an exact technique, and the image is
    the one that technique gives when chosen by hand (the planner adds no pass of its own);
    with the camera still, the next frames plan reuse; a tiny budget picks cheaper ones."""
    info = {p["name"]: p for p in plugin_info()["plugins"]}
    planned, direct = os.path.join(out, "planned.png"), os.path.join(out, "direct.png")
    lights = ["--at", "0:light=spot"]
    stdout = run(viewer, ["--technique", "planner", "--frames", "4", "--screenshot", planned] + lights)
    blocks = plan_blocks(stdout)
    check(len(blocks) >= 1 and blocks[0][0] == "exact", f"the exact policy's plan is printed ({len(blocks)} blocks)")
    first = blocks[0][1]
    check([e[0] for e in first] == [0, 1], f"one decision per light, in rig order: {[e[:4] for e in first]}")
    for light, kind, action, technique, _ in first:
        check(action == "run", f"light {light} ({kind}) runs on the first frame ({action})")
        check(technique in info and info[technique]["exact"],
              f"light {light} ({kind}): exact policy, exact technique ({technique})")
    check(any(all(e[2] == "reuse" for e in b[1]) for b in blocks[1:]),
          "a later frame, nothing moved, plans reuse for every light")
    chosen = {e[3] for e in first}
    check(len(chosen) == 1, f"both lights planned with one technique here ({sorted(chosen)})")
    run(viewer, ["--technique", chosen.pop(), "--frames", "4", "--screenshot", direct] + lights)
    a, b = image(planned)[:, PANEL + 4:], image(direct)[:, PANEL + 4:]
    differs = (np.abs(a - b).max(axis=2) > 2.5 / 255).mean()
    check(differs < 0.001, f"the planned view equals the view of the chosen technique ({differs:.3%} differ, < 0.1 %)")
    none = os.path.join(out, "none.png")
    run(viewer, ["--technique", "none", "--frames", "2", "--screenshot", none] + lights)
    darker = ((luminance(image(none)[:, PANEL + 4:]) - luminance(a)) > 0.05).mean()
    check(darker > 0.01, f"and it is shadowed: {darker:.1%} of the view darker than none's (> 1 %)")
    stdout = run(viewer, ["--frames", "2", "--at", "0:plan=budget_ms:0.01"] + lights)
    blocks = plan_blocks(stdout)
    check(blocks and blocks[0][0] == "budget_ms 0.01", f"the budget policy is shown ({blocks[0][0] if blocks else None})")
    cheap = [e[3] for e in blocks[0][1]]
    check(all(t in info and kind_handled(info[t], e[1]) for t, e in zip(cheap, blocks[0][1])),
          f"each light gets a technique that handles its type: {cheap}")
    check(any(not info[t]["exact"] for t in cheap), f"a 0.01 ms budget plans a cheaper, non-exact technique: {cheap}")


def kind_handled(plugin, kind):
    return kind.replace("area ", "") in plugin["light_types"]


def main():
    viewer, out, mode = sys.argv[1], sys.argv[2], sys.argv[3]
    os.makedirs(out, exist_ok=True)
    try:
        {"interface": interface, "record": record, "accuracy": accuracy, "resize": resize, "gltf": gltf, "drag": drag, "widgets": widgets,
         "side_by_side": side_by_side, "ambient": ambient, "plan": plan}[mode](viewer, out)
    except AssertionError as e:
        print("FAIL:", e)
        return 1
    except Skip as e:
        print("skipped:", e)
        return 77
    return 0


if __name__ == "__main__":
    sys.exit(main())
