// Per-pass statistics for antumbra_stats: GPU time (GL_TIME_ELAPSED), fragments
// (GL_SAMPLES_PASSED), draw calls and primitives. Does nothing when the host passed no
// stats, so the timed path of a benchmark carries no query overhead.
#pragma once

#include "gl/objects.hpp"

#include <antumbra/plugin.h>

#include <vector>

namespace antumbra::gl {

class PassProfiler {
public:
    // Starts collecting into `stats` (may be NULL: then every call below is a no-op).
    void begin(const GladGLContext& gl, antumbra_plugin_stats* stats);
    void begin_pass(const char* name);
    // Counts a draw or dispatch call of the current pass.
    void count_draw(uint64_t primitives = 0);
    void end_pass();
    // One pass named `name` holding the work of passes others begin inside it: until
    // end_group, begin_pass and end_pass do nothing and every draw counts towards it (a
    // batch's maps drawn one light after another, each recording its own passes, would
    // else fill the 16 listed passes before the batch's resolve).
    void begin_group(const char* name);
    void end_group();
    // Waits for the queries, fills in the totals and the memory figure.
    void end(uint64_t gpu_memory_bytes);
    // After a failure: ends the queries still active (so none outlives the call) and
    // stops collecting; the statistics keep what was counted.
    void abort() noexcept;

    bool active() const { return stats_ != nullptr; }

private:
    const GladGLContext* gl_ = nullptr;
    antumbra_plugin_stats* stats_ = nullptr;
    bool timing_ = false;
    bool sampling_ = false;
    bool in_pass_ = false;
    bool in_group_ = false;
    std::vector<Query> time_queries_;
    std::vector<Query> sample_queries_;
    uint32_t pass_ = 0;
};

}  // namespace antumbra::gl
