#include "gl/profiler.hpp"

#include <cstring>

namespace antumbra::gl {

void PassProfiler::begin(const GladGLContext& gl, antumbra_plugin_stats* stats) {
    gl_ = &gl;
    stats_ = stats;
    pass_ = 0;
    in_pass_ = false;
    in_group_ = false;
    if (!stats_) return;
    timing_ = (stats_->flags & ANTUMBRA_STATS_GPU_TIME) != 0;
    sampling_ = (stats_->flags & ANTUMBRA_STATS_SAMPLES) != 0;
}

void PassProfiler::begin_group(const char* name) {
    begin_pass(name);
    in_group_ = stats_ != nullptr;
}

void PassProfiler::end_group() {
    in_group_ = false;
    end_pass();
}

void PassProfiler::begin_pass(const char* name) {
    if (!stats_ || in_group_) return;
    if (in_pass_) end_pass();
    const uint32_t i = pass_;
    if (i < ANTUMBRA_PLUGIN_MAX_PASSES) {
        // The query objects exist before any query begins, so an allocation failure here
        // leaves no query active.
        if (timing_ && time_queries_.size() <= i) time_queries_.push_back(make_query(*gl_, GL_TIME_ELAPSED));
        if (sampling_ && sample_queries_.size() <= i) sample_queries_.push_back(make_query(*gl_, GL_SAMPLES_PASSED));
    }
    stats_->pass_count = pass_ + 1;
    in_pass_ = true;
    if (i >= ANTUMBRA_PLUGIN_MAX_PASSES) return;  // counted, not listed
    antumbra_plugin_pass_stats& p = stats_->passes[i];
    std::memset(&p, 0, sizeof p);
    std::strncpy(p.name, name, sizeof p.name - 1);
    if (timing_) {
        gl_->BeginQuery(GL_TIME_ELAPSED, time_queries_[i].get());
        // llvmpipe times only the first tile of a query unless the work is flushed at both
        // ends (FACTS.md); on a GPU the flush costs microseconds.
        gl_->Flush();
    }
    if (sampling_) gl_->BeginQuery(GL_SAMPLES_PASSED, sample_queries_[i].get());
}

void PassProfiler::count_draw(uint64_t primitives) {
    if (!stats_) return;
    stats_->draw_calls += 1;
    if (in_pass_ && pass_ < ANTUMBRA_PLUGIN_MAX_PASSES) {
        stats_->passes[pass_].draw_calls += 1;
        stats_->passes[pass_].primitives += static_cast<uint32_t>(primitives);
    }
}

void PassProfiler::end_pass() {
    if (!stats_ || !in_pass_ || in_group_) return;
    in_pass_ = false;
    if (pass_ < ANTUMBRA_PLUGIN_MAX_PASSES) {
        if (timing_) {
            gl_->Flush();
            gl_->EndQuery(GL_TIME_ELAPSED);
        }
        if (sampling_) gl_->EndQuery(GL_SAMPLES_PASSED);
    }
    ++pass_;
}

void PassProfiler::abort() noexcept {
    if (!stats_) return;
    if (in_pass_ && pass_ < ANTUMBRA_PLUGIN_MAX_PASSES) {
        if (timing_) gl_->EndQuery(GL_TIME_ELAPSED);
        if (sampling_) gl_->EndQuery(GL_SAMPLES_PASSED);
    }
    in_pass_ = false;
    in_group_ = false;
    stats_ = nullptr;
}

void PassProfiler::end(uint64_t gpu_memory_bytes) {
    if (!stats_) return;
    if (in_pass_) end_pass();
    // With a query buffer bound, GL would write the results into it instead of here.
    gl_->BindBuffer(GL_QUERY_BUFFER, 0);
    const uint32_t listed = pass_ < ANTUMBRA_PLUGIN_MAX_PASSES ? pass_ : ANTUMBRA_PLUGIN_MAX_PASSES;
    for (uint32_t i = 0; i < listed; ++i) {
        antumbra_plugin_pass_stats& p = stats_->passes[i];
        if (timing_) {
            GLuint64 ns = 0;
            gl_->GetQueryObjectui64v(time_queries_[i].get(), GL_QUERY_RESULT, &ns);
            p.gpu_ms = static_cast<double>(ns) * 1e-6;
            stats_->gpu_ms += p.gpu_ms;
        }
        if (sampling_) {
            GLuint64 n = 0;
            gl_->GetQueryObjectui64v(sample_queries_[i].get(), GL_QUERY_RESULT, &n);
            p.samples_passed = n;
            stats_->samples_passed += n;
        }
    }
    stats_->gpu_memory_bytes = gpu_memory_bytes;
    stats_ = nullptr;
}

}  // namespace antumbra::gl
