// One record per measured configuration, and the three ways they are written: a table on
// stdout, results.json (the keys other tools read) and results.csv.
#pragma once

#include "accuracy.hpp"
#include "sweep.hpp"

#include <antumbra/antumbra.h>

#include <string>
#include <utility>
#include <vector>

namespace bench {

struct Record {
    std::string scene, view, light, technique, label;
    std::vector<ParamValue> params;
    bool is_default = true;
    bool ambient_occlusion = false;
    double frame_median = 0, frame_min = 0, frame_max = 0;  // ms, by the run's timing basis
    double wall_median = 0, gpu_median = 0, cpu_median = 0;  // ms, by each clock
    std::vector<std::pair<std::string, double>> gpu_ms;     // pass name -> ms
    std::vector<std::pair<std::string, uint64_t>> samples_by_pass;  // pass name -> samples passed
    double ratio_to_none = 0;
    ErrorFigures error;
    uint64_t samples_passed = 0;
    uint32_t passes = 0, draw_calls = 0;
    uint64_t gpu_memory_bytes = 0;
    std::string renderer;
    size_t triangles = 0;
    int width = 0, height = 0;
    std::string image, error_image;  // paths relative to the report folder
    // Keys a scenario adds to the common ones (many_lights: plan, lights, lights_skipped, cached).
    std::vector<std::pair<std::string, std::string>> extra_text;
    std::vector<std::pair<std::string, double>> extra_numbers;
};

// What a whole run was measured with (results.json's top-level keys).
struct RunInfo {
    std::string renderer;  // GL_RENDERER / GL_VERSION
    std::string device;    // the EGL device or platform
    std::string timing;    // "wall" | "gpu": the clock of frame_ms and ratio_to_none
    std::string mode;      // "quick" | "default" | "full"
    int warmup = 0, frames = 0;
};

void write_json(const std::string& path, const std::vector<Record>& records, const RunInfo& run);
void write_csv(const std::string& path, const std::vector<Record>& records);
// Columns: scene, view, light, technique, settings, ms, x none, error, fragments, memory.
void print_table(const std::vector<Record>& records);

}  // namespace bench
