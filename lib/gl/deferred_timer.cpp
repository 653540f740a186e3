#include "gl/deferred_timer.hpp"

namespace antumbra::gl {

Query DeferredTimer::take(const GladGLContext& gl) {
    if (spare_.empty()) return make_query(gl, GL_TIMESTAMP);
    Query q = std::move(spare_.back());
    spare_.pop_back();
    return q;
}

void DeferredTimer::begin(const GladGLContext& gl) {
    if (!open_) open_start_ = take(gl);
    open_ = true;
    gl.Flush();
    gl.QueryCounter(open_start_.get(), GL_TIMESTAMP);
    gl.Flush();
}

void DeferredTimer::end(const GladGLContext& gl, uint64_t tag) {
    if (!open_) return;
    Interval interval;
    interval.start = std::move(open_start_);
    interval.stop = take(gl);
    interval.tag = tag;
    open_ = false;
    gl.Flush();
    gl.QueryCounter(interval.stop.get(), GL_TIMESTAMP);
    gl.Flush();
    pending_.push_back(std::move(interval));
    while (pending_.size() > kMaxInFlight) {
        spare_.push_back(std::move(pending_.front().start));
        spare_.push_back(std::move(pending_.front().stop));
        pending_.pop_front();
    }
}

void DeferredTimer::cancel() {
    if (open_) spare_.push_back(std::move(open_start_));
    open_ = false;
}

void DeferredTimer::collect(const GladGLContext& gl, const std::function<void(uint64_t, double)>& each) {
    // With a query buffer bound, GL would write the results into it instead of here.
    gl.BindBuffer(GL_QUERY_BUFFER, 0);
    while (!pending_.empty()) {
        Interval& interval = pending_.front();
        // The stop query completes after the start one: its availability covers both.
        GLuint available = GL_FALSE;
        gl.GetQueryObjectuiv(interval.stop.get(), GL_QUERY_RESULT_AVAILABLE, &available);
        if (!available) return;
        GLuint64 t0 = 0, t1 = 0;
        gl.GetQueryObjectui64v(interval.start.get(), GL_QUERY_RESULT, &t0);
        gl.GetQueryObjectui64v(interval.stop.get(), GL_QUERY_RESULT, &t1);
        const uint64_t tag = interval.tag;
        spare_.push_back(std::move(interval.start));
        spare_.push_back(std::move(interval.stop));
        pending_.pop_front();
        each(tag, t1 > t0 ? double(t1 - t0) * 1e-6 : 0.0);
    }
}

}  // namespace antumbra::gl
