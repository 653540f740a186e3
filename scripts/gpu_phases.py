"""What scripts/gpu-benchmark measures, in one table that scripts/gpu-bundle reads too (it
computes the reference images of exactly these scenes, views, lights and resolutions, so
the GPU machine only times).

Each phase is one antumbra-bench run. `args` says what is measured (and so which reference
images it needs); `timing` how many frames, on the GPU machine; `short` replaces both for
the --short proof run on llvmpipe (`make test`). Techniques are chosen by what the plugins
declare (`antumbra-bench --list`), never by name, so a plugin added later (hybrid, a
planner) is picked up without editing this file.
"""

SPOT = "assets/models/spot/spot.glb"
BUNNY = "assets/models/bunny_closed_144k/bunny_closed_144k.glb"


def every_technique(techniques):
    """No --technique filter: every plugin found, `none` first (the bench's default)."""
    return []


def exact_techniques(techniques):
    """The exact ones (volumes, hybrid, ...): at 1920x1080 fill dominates, which is where
    hybrid is to beat volumes (issue 12's measure). `none` is always measured."""
    return [t["name"] for t in techniques if t["exact"] and t["name"] != "none"]


def reference_techniques(techniques):
    """For computing the cache only: `none` needs every hard-light reference, and an
    ambient-occlusion technique makes the bench trace the AO reference too."""
    return ["none"] + [t["name"] for t in techniques if t["ambient_occlusion"]]


PHASES = [
    {
        "name": "table31",
        "title": "Thesis Table 3.1 beside ours: spot and the bunny on a ground plane, 640x360",
        "args": ["--scene", SPOT, "--scene", BUNNY, "--ground", "--light", "directional", "--light", "spot",
                 "--light", "point", "--views", "4", "--resolution", "640x360"],
        "timing": ["--warmup", "3", "--frames", "31"],
        "short": ["--scene", SPOT, "--scene", BUNNY, "--ground", "--light", "directional", "--light", "point",
                  "--views", "1",
                  "--resolution", "160x96", "--quick", "--warmup", "1", "--frames", "3"],
        "select": every_technique,
        "references": True,
        "cap_s": 210,
    },
    {
        "name": "hd",
        "title": "Exact techniques at 1920x1080 (hybrid against volumes where hybrid exists)",
        "args": ["--scene", SPOT, "--scene", BUNNY, "--ground", "--light", "directional", "--light", "point",
                 "--views", "4", "--resolution", "1920x1080"],
        "timing": ["--warmup", "3", "--frames", "15"],
        "short": ["--scene", SPOT, "--ground", "--light", "point", "--views", "1", "--resolution", "320x180",
                  "--quick", "--warmup", "1", "--frames", "3"],
        "select": exact_techniques,
        "references": True,
        "cap_s": 120,
    },
    {
        "name": "scaling",
        "title": "How cost grows with triangles, lights and resolution",
        "args": ["--scaling"],
        "timing": ["--warmup", "3", "--frames", "21"],
        "short": ["--scaling", "--quick", "--warmup", "0", "--frames", "1"],
        "select": every_technique,
        "references": False,
        "cap_s": 100,
    },
    {
        # The planner's scenario (issue 15), run only where the bench offers it.
        "name": "many_lights",
        "title": "The planner's many-light scenario at 1920x1080 (naive against planned)",
        "args": ["--scenario", "many_lights", "--resolution", "1920x1080"],
        "timing": ["--warmup", "2", "--frames", "11"],
        "short": ["--scenario", "many_lights", "--quick"],
        "select": every_technique,
        "requires_option": "--scenario",
        "references": False,
        "cap_s": 60,
    },
]


def phase_args(phase, short):
    """The bench arguments of a phase: what it measures plus its frame counts."""
    return list(phase["short"] if short else phase["args"] + phase["timing"])


def scene_parts(args):
    """A run of several scenes as one run per scene, [(scene stem, args)], so that a run cut
    off by the time budget loses one scene, not the phase. Arguments without --scene (the
    scaling sweep, a scenario) stay one part."""
    scenes = [args[i + 1] for i, a in enumerate(args) if a == "--scene"]
    if len(scenes) < 2:
        return [(None, list(args))]
    rest, skip = [], False
    for i, a in enumerate(args):
        if skip:
            skip = False
        elif a == "--scene":
            skip = True
        else:
            rest.append(a)
    stem = lambda path: path.rsplit("/", 1)[-1].rsplit(".", 1)[0]  # noqa: E731
    return [(stem(s), ["--scene", s] + rest) for s in scenes]


def available(phase, bench_help):
    """A phase whose bench option does not exist yet (the planner's --scenario) is skipped."""
    option = phase.get("requires_option")
    return option is None or option in bench_help
