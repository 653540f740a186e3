#include "options.hpp"

#include <antumbra/antumbra.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace bench {

namespace {
const char* kUsage =
    "usage: antumbra-bench [options]\n"
    "  --scene FILE.glb         a scene to measure (repeatable; default: the built-in scene)\n"
    "  --ground                 stand each --scene on a ground plane (a receiver for a model\n"
    "                           loaded alone)\n"
    "  --technique NAME         only this technique (repeatable; `none` is always measured)\n"
    "  --light TYPE             directional|spot|point|area|rect|disc|sphere: replaces the\n"
    "                           scene's lights (repeatable); a scene without lights gets a\n"
    "                           directional and a point light placed from its bounds; without\n"
    "                           --light, a technique that handles none of the lights gets one\n"
    "                           of the first type it handles\n"
    "  --light-position X,Y,Z   put the spot, point and area lights of --light there (in the\n"
    "                           scene after --ground), aimed at the scene's centre\n"
    "  --area-size F            size of the area lights of --light, times their default (a\n"
    "                           quarter of the scene's radius); e.g. 0.2 small, 3 large\n"
    "  --resolution WxH         frame size (default 640x360)\n"
    "  --frames N               timed frames per configuration (default 9)\n"
    "  --warmup N               untimed frames before them (default 2)\n"
    "  --timing wall|gpu|cpu    the clock of frame_ms and every ratio: wall (glFinish on both\n"
    "                           sides, the default), gpu (GL_TIMESTAMP queries at the frame's\n"
    "                           ends) or cpu (this process's CPU time between the glFinish\n"
    "                           calls: llvmpipe on a shared machine); all are recorded\n"
    "  --require-gpu            fail unless a hardware GPU renders (no llvmpipe)\n"
    "  --views N                camera views per scene (default 2, at most 4)\n"
    "  --area-samples N         reference samples per pixel for area lights (default 64)\n"
    "  --ao-samples N           reference samples per pixel for ambient occlusion (default 256)\n"
    "  --json FILE  --csv FILE  where the records go (default REPORT_DIR/results.*)\n"
    "  --report DIR             report folder (default out/report)\n"
    "  --plugins DIR            plugin folder (default: the library's)\n"
    "  --full-sweep             every combination of swept values (default: one at a time)\n"
    "  --sweep NAME             sweep only this parameter (repeatable; with --full-sweep, every\n"
    "                           combination of the named ones); TECHNIQUE.NAME: of that one only\n"
    "  --quick                  a tiny sweep that runs in seconds (for CI)\n"
    "  --scenario many_lights   the planner's scenario: a city of the shipped models, 32 point\n"
    "                           and spot lights, a sun and two area lights, moving instances, a\n"
    "                           camera path; per frame the naive plan against the planner\n"
    "  --calibration FILE       the planner's cost/accuracy model (scripts/calibrate.py)\n"
    "  --path-frames N          frames of the scenario's path (default 8, --quick 2)\n"
    "  --still-pairs N          the scenario's still check: N planned still frames interleaved\n"
    "                           with N unshadowed ones at the path's end (default 32, --quick 6;\n"
    "                           0: none), their ratio's median and spread\n"
    "  --no-depth-bounds        the scenario's planner without ANTUMBRA_PLAN_DEPTH_BOUNDS (visible\n"
    "                           receivers by the camera frustum only)\n"
    "  --absolute-targets       the scenario's planned policy with absolute targets (0.05 %\n"
    "                           misclassified, MAE 0.01), not relative to the naive plan's\n"
    "  --plan-check             the planner's MAX_ERROR plan on every scene (the --scene files or\n"
    "                           the built-in one, and the many_lights city) and view, each\n"
    "                           light's error against the reference; exit 1 when one misses\n"
    "  --plan-max-misclassified F  its target per hard light (default 0.001 = 0.1 %)\n"
    "  --plan-max-mae F         its target per area light (default 0.01)\n"
    "  --scaling                how cost grows with triangles, lights and resolution\n"
    "  --static-light           submit each light once per configuration, not every frame: cached maps\n"
    "                           are reused (a static light); the default re-submits it (a moving light)\n"
    "  --batch                  8 spot lights, then 8 point lights: one batch call vs 8 single calls,\n"
    "                           cached and not\n"
    "  --batch-lights T         with --batch, only lights of type T (spot or point)\n"
    "  --no-report              write JSON and CSV only\n"
    "  --list                   print each technique found as a JSON line and stop\n";

[[noreturn]] void usage(int code) {
    std::fputs(kUsage, code ? stderr : stdout);
    std::exit(code);
}

int to_int(const std::string& flag, const std::string& v, int lo, int hi) {
    char* end = nullptr;
    const long n = std::strtol(v.c_str(), &end, 10);
    if (!end || *end || n < lo || n > hi) {
        std::fprintf(stderr, "%s takes a whole number in [%d, %d], not '%s'\n", flag.c_str(), lo, hi, v.c_str());
        std::exit(2);
    }
    return int(n);
}
double to_fraction(const std::string& flag, const std::string& v) {
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (!end || *end || !(x > 0.0) || !(x <= 1.0)) {
        std::fprintf(stderr, "%s takes a number in (0, 1], not '%s'\n", flag.c_str(), v.c_str());
        std::exit(2);
    }
    return x;
}
}  // namespace

Options parse_options(int argc, char** argv) {
    Options o;
    bool frames_given = false, resolution_given = false, views_given = false, warmup_given = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "%s needs a value\n", a.c_str());
                usage(2);
            }
            return argv[++i];
        };
        if (a == "--help" || a == "-h") usage(0);
        else if (a == "--scene") o.scenes.push_back(next());
        else if (a == "--ground") o.ground = true;
        else if (a == "--light-position") {
            const std::string v = next();
            double* p = o.light_position;
            if (std::sscanf(v.c_str(), "%lf,%lf,%lf", &p[0], &p[1], &p[2]) != 3) {
                std::fprintf(stderr, "--light-position takes X,Y,Z, not '%s'\n", v.c_str());
                std::exit(2);
            }
            o.light_position_given = true;
        }
        else if (a == "--area-size") {
            const std::string v = next();
            if (std::sscanf(v.c_str(), "%lf", &o.area_size) != 1 || !(o.area_size > 0.0) || o.area_size > 1e6) {
                std::fprintf(stderr, "--area-size takes a positive factor, not '%s'\n", v.c_str());
                std::exit(2);
            }
        }
        else if (a == "--technique") o.techniques.push_back(next());
        else if (a == "--light") o.lights.push_back(next());
        else if (a == "--resolution") {
            const std::string v = next();
            if (std::sscanf(v.c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width < 8 || o.height < 8 ||
                o.width > 8192 || o.height > 8192) {
                std::fprintf(stderr, "--resolution takes WxH between 8x8 and 8192x8192, not '%s'\n", v.c_str());
                std::exit(2);
            }
            resolution_given = true;
        } else if (a == "--frames") { o.frames = to_int(a, next(), 1, 10000); frames_given = true; }
        else if (a == "--warmup") { o.warmup = to_int(a, next(), 0, 1000); warmup_given = true; }
        else if (a == "--timing") {
            const std::string v = next();
            if (v != "wall" && v != "gpu" && v != "cpu") {
                std::fprintf(stderr, "--timing takes wall, gpu or cpu, not '%s'\n", v.c_str());
                std::exit(2);
            }
            o.gpu_timing = v == "gpu";
            o.cpu_timing = v == "cpu";
        }
        else if (a == "--require-gpu") o.require_gpu = true;
        else if (a == "--list") o.list = true;
        else if (a == "--views") { o.views = to_int(a, next(), 1, 4); views_given = true; }
        else if (a == "--area-samples") o.area_samples = to_int(a, next(), 1, 65536);
        else if (a == "--ao-samples") o.ao_samples = to_int(a, next(), 1, 65536);
        else if (a == "--json") o.json = next();
        else if (a == "--csv") o.csv = next();
        else if (a == "--report") o.report = next();
        else if (a == "--plugins") o.plugin_folder = next();
        else if (a == "--full-sweep") o.full_sweep = true;
        else if (a == "--sweep") o.sweep_only.push_back(next());
        else if (a == "--quick") o.quick = true;
        else if (a == "--scaling") o.scaling = true;
        else if (a == "--batch") o.batch = true;
        else if (a == "--batch-lights") {
            const std::string t = next();
            if (t == "spot") o.batch_light_type = ANTUMBRA_LIGHT_SPOT;
            else if (t == "point") o.batch_light_type = ANTUMBRA_LIGHT_POINT;
            else {
                std::fprintf(stderr, "--batch-lights takes spot or point, not '%s'\n", t.c_str());
                std::exit(2);
            }
        }
        else if (a == "--static-light") o.static_light = true;
        else if (a == "--no-report") o.no_report = true;
        else if (a == "--scenario") {
            o.scenario = next();
            if (o.scenario != "many_lights") {
                std::fprintf(stderr, "--scenario takes many_lights, not '%s'\n", o.scenario.c_str());
                std::exit(2);
            }
        }
        else if (a == "--calibration") o.calibration = next();
        else if (a == "--path-frames") o.path_frames = to_int(a, next(), 2, 1000);
        else if (a == "--still-pairs") o.still_pairs = to_int(a, next(), 0, 100000);
        else if (a == "--plan-check") o.plan_check = true;
        else if (a == "--absolute-targets") o.absolute_targets = true;
        else if (a == "--no-depth-bounds") o.no_depth_bounds = true;
        else if (a == "--plan-max-misclassified") o.plan_max_misclassified = to_fraction(a, next());
        else if (a == "--plan-max-mae") o.plan_max_mae = to_fraction(a, next());
        else {
            std::fprintf(stderr, "unknown option '%s'\n", a.c_str());
            usage(2);
        }
    }
    if (o.json.empty()) o.json = o.report + "/results.json";
    if (o.csv.empty()) o.csv = o.report + "/results.csv";
    if (o.quick) {
        // Seconds, not minutes: one small view, few frames, coarse reference, defaults plus
        // the first and last swept value of each parameter.
        if (!resolution_given) { o.width = 160; o.height = 96; }
        if (!frames_given) o.frames = 2;
        if (!views_given) o.views = 1;
        if (!warmup_given) o.warmup = 1;
        o.area_samples = 16;
        o.ao_samples = 16;
        // The scenario in seconds: two frames (one moving, one still) of a small image.
        if (o.path_frames == 8) o.path_frames = 2;
        if (o.still_pairs == 32) o.still_pairs = 6;
        if (!resolution_given && !o.scenario.empty()) { o.width = 96; o.height = 64; }
        if (!warmup_given && !o.scenario.empty()) o.warmup = 0;
    }
    return o;
}

}  // namespace bench
