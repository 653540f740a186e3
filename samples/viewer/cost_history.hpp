// What the last few seconds cost, as the Cost panel plots it (frame time, the technique's
// GPU time per pass, stacked), and the --record CSV: one row per frame with technique,
// settings, frame ms and per-pass GPU ms.
#pragma once

#include "light_masks.hpp"

#include <cstdio>
#include <deque>
#include <string>
#include <vector>

namespace viewer {

struct FrameRecord {
    long frame = 0;
    double time_s = 0.0;     // since the viewer started
    double frame_ms = 0.0;   // wall clock from this frame's start to the next one's
    std::string technique;   // the shadow technique (left of the wipe)
    std::string settings;    // its parameters, name=value;...
    std::string lights;      // light types, ';'-separated
    std::string compare;     // the technique right of the wipe, or ""
    TechniqueCost cost;      // the shadow technique's calls this frame
};

class CostHistory {
public:
    static constexpr size_t kFrames = 240;
    void push(const FrameRecord& record);
    // The plot and the counters of the latest frame (ImGui, in the current window).
    void draw() const;

private:
    struct Sample {
        double frame_ms = 0.0;
        std::vector<TechniqueCost::Pass> passes;
    };
    std::deque<Sample> samples_;
    FrameRecord latest_;
};

// Writes rows as they come and flushes each, so a killed viewer still leaves its rows.
class Recorder {
public:
    Recorder() = default;
    ~Recorder();
    Recorder(const Recorder&) = delete;
    Recorder& operator=(const Recorder&) = delete;
    // Throws std::runtime_error when the file cannot be created.
    void open(const std::string& path);
    bool is_open() const { return file_ != nullptr; }
    void write(const FrameRecord& record);

private:
    std::FILE* file_ = nullptr;
};

}  // namespace viewer
