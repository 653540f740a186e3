#include "measure.hpp"

#include "host/image_io.hpp"

#include <algorithm>
#include <chrono>

namespace bench {

namespace {
double now_ms() {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

Measurement measure(const FrameSetup& s, antumbra_technique* technique, const antumbra::host::Camera& camera,
                    int light_index, const antumbra_light_desc* light_desc, bool ao, int warmup, int frames) {
    Measurement m;
    const antumbra_light light = light_index >= 0 ? s.scene.lights()[size_t(light_index)] : antumbra_light{0};
    const antumbra_light_desc shade_light = light_desc ? *light_desc : antumbra_light_desc{};
    std::vector<double> times;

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
        const double t0 = now_ms();
        if (!frame(nullptr)) break;
        s.gl.Finish();
        if (i >= warmup) times.push_back(now_ms() - t0);
    }
    if (m.status == ANTUMBRA_OK) {
        m.stats.struct_size = sizeof m.stats;
        m.stats.flags = ANTUMBRA_STATS_GPU_TIME | ANTUMBRA_STATS_SAMPLES;
        frame(&m.stats);
    }
    if (m.status != ANTUMBRA_OK) return m;
    std::sort(times.begin(), times.end());
    m.frame.median_ms = times.size() % 2 ? times[times.size() / 2]
                                         : 0.5 * (times[times.size() / 2 - 1] + times[times.size() / 2]);
    m.frame.min_ms = times.front();
    m.frame.max_ms = times.back();
    m.visibility = antumbra::host::read_red_float(s.gl, s.gbuffer.visibility(), s.gbuffer.width(), s.gbuffer.height());
    return m;
}

}  // namespace bench
