// Times intervals of GL work without ever waiting for the GPU: each interval is a pair of
// GL_TIMESTAMP queries, and its result is collected only once the driver says it is
// available (usually a call or two later). For a technique that steers itself by what its
// own passes cost (the hybrid's classify-or-not choice), where a glFinish or a blocking
// query read would cost more than it measures.
//
// The timestamps are taken between glFlush calls: llvmpipe otherwise records a query
// against one tile's work (FACTS.md); on a GPU a flush costs microseconds. Timestamps, not
// GL_TIME_ELAPSED, so an interval may span the profiler's per-pass queries (only one
// GL_TIME_ELAPSED query may be active at a time).
//
// Context rule: every member that takes `gl` runs on the thread where the context that
// made the timer is current (inside a plugin call). Query objects live until the timer is
// destroyed.
#pragma once

#include "gl/objects.hpp"

#include <cstdint>
#include <deque>
#include <functional>
#include <vector>

namespace antumbra::gl {

class DeferredTimer {
public:
    // Starts an interval (one at a time; a begin while one is open restarts it).
    void begin(const GladGLContext& gl);
    // Ends the open interval, tagged with `tag` for whoever collects it.
    void end(const GladGLContext& gl, uint64_t tag);
    // Forgets the open interval (a call that failed half way).
    void cancel();
    // Hands every interval whose result is available, oldest first, to `each(tag, ms)`,
    // and stops at the first one still in flight. Never waits.
    void collect(const GladGLContext& gl, const std::function<void(uint64_t tag, double ms)>& each);

    bool open() const { return open_; }
    size_t in_flight() const { return pending_.size(); }

private:
    struct Interval {
        Query start, stop;
        uint64_t tag = 0;
    };
    // Beyond this many uncollected intervals the oldest is dropped (a host that never
    // lets the GPU catch up loses measurements, not memory).
    static constexpr size_t kMaxInFlight = 16;

    Query take(const GladGLContext& gl);

    std::deque<Interval> pending_;
    std::vector<Query> spare_;
    Query open_start_;
    bool open_ = false;
};

}  // namespace antumbra::gl
