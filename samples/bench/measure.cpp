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


Measurement measure(const FrameSetup& s, antumbra_technique* technique, const antumbra::host::Camera& camera,
                    int light_index, const antumbra_light_desc* light_desc, bool ao, int warmup, int frames) {
    Measurement m;
    const antumbra_light light = light_index >= 0 ? s.scene.lights()[size_t(light_index)] : antumbra_light{0};
    const antumbra_light_desc shade_light = light_desc ? *light_desc : antumbra_light_desc{};
    std::vector<double> wall_times, gpu_times, cpu_times;
    GpuClock gpu_clock(s.gl);

    auto frame = [&](antumbra_stats* stats) -> bool {
        s.renderer.draw_gbuffer(s.gbuffer, camera);
        if (light_index >= 0) antumbra_light_update(s.scene.get(), light, light_desc);
        antumbra_frame_desc f = s.gbuffer.frame(camera);
        const antumbra_status st = antumbra_technique_render(technique, s.scene.get(), light, &f, stats);
        if (st != ANTUMBRA_OK) {
            m.status = st;
            m.error = antumbra_get_error_message(s.context);
            return false;
        }
        s.shader.shade(s.gbuffer, camera, shade_light, ao ? 0 : s.gbuffer.visibility(), ao ? s.gbuffer.visibility() : 0);
        return true;
    };
    for (int i = 0; i < warmup + frames; ++i) {
        s.gl.Finish();
        const double t0 = now_ms(), c0 = process_cpu_ms();
        gpu_clock.start();
        if (!frame(nullptr)) break;
        gpu_clock.stop();
        s.gl.Finish();
        if (i < warmup) continue;
        wall_times.push_back(now_ms() - t0);
        cpu_times.push_back(process_cpu_ms() - c0);
        gpu_times.push_back(gpu_clock.elapsed_ms());
    }
    if (m.status == ANTUMBRA_OK) {
        m.stats.struct_size = sizeof m.stats;
        m.stats.flags = ANTUMBRA_STATS_GPU_TIME | ANTUMBRA_STATS_SAMPLES;
        frame(&m.stats);
    }
    if (m.status != ANTUMBRA_OK) return m;
    m.wall = summary(wall_times);
    m.gpu = summary(gpu_times);
    m.cpu = summary(cpu_times);
    m.frame = s.basis == TimingBasis::Gpu ? m.gpu : s.basis == TimingBasis::Cpu ? m.cpu : m.wall;
    m.visibility = antumbra::host::read_red_float(s.gl, s.gbuffer.visibility(), s.gbuffer.width(), s.gbuffer.height());
    return m;
}

}  // namespace bench
