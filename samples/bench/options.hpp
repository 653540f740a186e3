// The benchmark's command line.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace bench {

struct Options {
    std::vector<std::string> scenes;      // glTF files; empty = the built-in default scene
    std::vector<std::string> techniques;  // filter by name; empty = every plugin found
    std::vector<std::string> lights;      // override or supply lights: directional, spot, point, rect, disc, sphere
    bool ground = false;                  // stand each --scene on a ground plane (host::stand_on_ground)
    bool light_position_given = false;    // --light-position: where --light puts positioned lights
    double light_position[3] = {0, 0, 0};
    double area_size = 1.0;               // --area-size: factor on the area lights' default size
    int width = 640, height = 360;
    int frames = 9;                       // timed frames per configuration (median, min, max)
    int warmup = 2;
    int views = 2;                        // camera views per scene (of host::standard_views)
    int area_samples = 64;                // reference Monte Carlo samples per pixel for area lights
    int ao_samples = 256;                 // reference hemisphere samples per pixel for AO
    std::string json;                     // default: <report>/results.json
    std::string csv;                      // default: <report>/results.csv
    std::string report = "out/report";
    std::string plugin_folder;            // empty = the library's default / $ANTUMBRA_PLUGIN_PATH
    bool quick = false;
    bool scaling = false;
    bool static_light = false;            // --static-light: each light submitted once per configuration
    bool batch = false;                   // --batch: 8 spot, then 8 point lights, batch call vs single calls (batch.cpp)
    uint32_t batch_light_type = 0;        // --batch-lights spot|point: only that type (0: both)
    bool full_sweep = false;              // every combination of swept values, not one at a time
    std::vector<std::string> sweep_only;  // --sweep: sweep only these parameters (by name)
    bool no_report = false;               // skip the Python report step
    bool gpu_timing = false;              // --timing gpu: ratios from GPU timestamps, not the wall clock
    bool cpu_timing = false;              // --timing cpu: ratios from the process CPU time (llvmpipe)
    bool require_gpu = false;             // refuse a software renderer (llvmpipe)
    bool list = false;                    // print the techniques found (JSON lines) and stop
    std::string scenario;                 // --scenario many_lights: the planner's camera-path scenario
    std::string calibration;              // --calibration FILE: the planner's cost/accuracy model
    int path_frames = 8;                  // --path-frames: frames of the scenario's camera path
    int still_pairs = 32;                 // --still-pairs: interleaved still / none frames at the path's end
    bool absolute_targets = false;
    bool no_depth_bounds = false;         // --no-depth-bounds: the scenario's planner culls by the frustum only        // --absolute-targets: the scenario's planned targets not relative
    bool plan_check = false;              // --plan-check: the MAX_ERROR plan's error on every scene
    double plan_max_misclassified = 0.0;  // its targets; 0 = the policy's defaults
    double plan_max_mae = 0.0;
};

// Parses argv; prints usage and exits on --help or a malformed option.
Options parse_options(int argc, char** argv);

}  // namespace bench
