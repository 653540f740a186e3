#include "measure.hpp"

#include "host/image_io.hpp"

#include <algorithm>
#include <chrono>

#include <sys/resource.h>

namespace bench {

namespace {
double now_ms() {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

double process_cpu_ms() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return (double(u.ru_utime.tv_sec) + double(u.ru_stime.tv_sec)) * 1e3 +
           (double(u.ru_utime.tv_usec) + double(u.ru_stime.tv_usec)) * 1e-3;
}

Timing summary(std::vector<double> times) {
    Timing t;
    if (times.empty()) return t;
    std::sort(times.begin(), times.end());
    const size_t n = times.size();
    t.median_ms = n % 2 ? times[n / 2] : 0.5 * (times[n / 2 - 1] + times[n / 2]);
    t.min_ms = times.front();
    t.max_ms = times.back();
    return t;
}

GpuClock::GpuClock(const GladGLContext& gl) : gl_(gl) {
    GLint bits = 0;
    gl_.GetQueryiv(GL_TIMESTAMP, GL_QUERY_COUNTER_BITS, &bits);
    if (bits > 0) gl_.GenQueries(2, queries_);
}

GpuClock::~GpuClock() {
    if (queries_[0]) gl_.DeleteQueries(2, queries_);
}

// The glFlush calls are for llvmpipe, which otherwise records a query against one tile's
// work (shared/design FACTS.md); on a GPU they only submit what is queued.
void GpuClock::stamp(int i) {
    if (!queries_[0]) return;
    gl_.Flush();
    gl_.QueryCounter(queries_[i], GL_TIMESTAMP);
    gl_.Flush();
}

double GpuClock::elapsed_ms() const {
    if (!queries_[0]) return 0.0;
    GLuint64 t0 = 0, t1 = 0;
    gl_.GetQueryObjectui64v(queries_[0], GL_QUERY_RESULT, &t0);
    gl_.GetQueryObjectui64v(queries_[1], GL_QUERY_RESULT, &t1);
    return t1 > t0 ? double(t1 - t0) * 1e-6 : 0.0;
}


namespace {
// One frame's time by each clock.
struct Sample {
    double wall = 0, cpu = 0, gpu = 0;
    double by(TimingBasis b) const { return b == TimingBasis::Gpu ? gpu : b == TimingBasis::Cpu ? cpu : wall; }
};
}  // namespace

Measurement measure(const FrameSetup& s, antumbra_technique* technique, const antumbra::host::Camera& camera,
                    int light_index, const antumbra_light_desc* light_desc, bool ao, int warmup, int frames,
                    const Control* control) {
    Measurement m;
    GpuClock gpu_clock(s.gl);
    bool light_submitted = false;

    // One host frame with `t` and this light (index -1 = none); false (and m.status set) on failure.
    auto frame = [&](antumbra_technique* t, int li, const antumbra_light_desc* desc, bool shade_ao,
                     antumbra_stats* stats) -> bool {
        const antumbra_light light = li >= 0 ? s.scene.lights()[size_t(li)] : antumbra_light{0};
        const antumbra_light_desc shade_light = desc ? *desc : antumbra_light_desc{};
        s.renderer.draw_gbuffer(s.gbuffer, camera);
        if (li >= 0 && !(s.static_light && light_submitted)) antumbra_light_update(s.scene.get(), light, desc);
        light_submitted = true;
        antumbra_frame_desc f = s.gbuffer.frame(camera);
        const antumbra_status st = antumbra_technique_render(t, s.scene.get(), light, &f, stats);
        if (st != ANTUMBRA_OK) {
            m.status = st;
            m.error = antumbra_get_error_message(s.context);
            return false;
        }
        s.shader.shade(s.gbuffer, camera, shade_light, shade_ao ? 0 : s.gbuffer.visibility(),
                       shade_ao ? s.gbuffer.visibility() : 0);
        return true;
    };
    auto timed = [&](auto&& render, Sample& out) -> bool {
        s.gl.Finish();
        const double t0 = now_ms(), c0 = process_cpu_ms();
        gpu_clock.start();
        if (!render()) return false;
        gpu_clock.stop();
        s.gl.Finish();
        out = {now_ms() - t0, process_cpu_ms() - c0, gpu_clock.elapsed_ms()};
        return true;
    };
    auto own = [&] { return frame(technique, light_index, light_desc, ao, nullptr); };
    auto none = [&] { return frame(control->none, control->light_index, control->light_desc, false, nullptr); };

    std::vector<Sample> own_times, control_times;
    for (int i = 0; i < warmup + frames; ++i) {
        Sample a, b;
        // Alternating which goes first keeps a load that rises or falls within a pair from
        // favouring one side.
        const bool none_first = i % 2 == 0;
        if (control && none_first && !timed(none, b)) break;
        if (!timed(own, a)) break;
        if (control && !none_first && !timed(none, b)) break;
        if (i < warmup) continue;
        own_times.push_back(a);
        if (control) control_times.push_back(b);
    }
    if (m.status == ANTUMBRA_OK) {
        m.stats.struct_size = sizeof m.stats;
        m.stats.flags = ANTUMBRA_STATS_GPU_TIME | ANTUMBRA_STATS_SAMPLES;
        frame(technique, light_index, light_desc, ao, &m.stats);
    }
    if (m.status != ANTUMBRA_OK) return m;
    auto column = [](const std::vector<Sample>& v, auto field) {
        std::vector<double> out;
        for (const Sample& x : v) out.push_back(field(x));
        return summary(out);
    };
    m.wall = column(own_times, [](const Sample& x) { return x.wall; });
    m.gpu = column(own_times, [](const Sample& x) { return x.gpu; });
    m.cpu = column(own_times, [](const Sample& x) { return x.cpu; });
    m.frame = s.basis == TimingBasis::Gpu ? m.gpu : s.basis == TimingBasis::Cpu ? m.cpu : m.wall;
    if (control) {
        m.control = column(control_times, [&](const Sample& x) { return x.by(s.basis); });
        std::vector<double> ratios;
        for (size_t i = 0; i < own_times.size(); ++i)
            if (control_times[i].by(s.basis) > 0.0) ratios.push_back(own_times[i].by(s.basis) / control_times[i].by(s.basis));
        m.ratio_to_control = summary(ratios).median_ms;
    }
    m.visibility = antumbra::host::read_red_float(s.gl, s.gbuffer.visibility(), s.gbuffer.width(), s.gbuffer.height());
    return m;
}

}  // namespace bench
