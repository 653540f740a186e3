// Measuring one configuration: the whole frame a host renders (G-buffer, the technique,
// shading), timed over N frames after warm-up, each between two glFinish calls, by the wall
// clock and by GPU timestamps (glQueryCounter) at its ends; then one more frame with the
// technique's statistics on (per-pass queries change timing, so they are kept out of the
// timed frames). With a control, every timed frame has a `none` frame beside it, so a
// ratio to none compares frames taken under the same load.
#pragma once

#include "host/antumbra_bridge.hpp"
#include "host/gbuffer.hpp"
#include "host/shading.hpp"

#include <string>
#include <vector>

namespace bench {

struct Timing {
    double median_ms = 0, min_ms = 0, max_ms = 0;
};

// Which clock `Measurement::frame` (and so every ratio) is taken from. The wall clock
// includes the driver's CPU work, which on llvmpipe is the rendering itself; on a GPU the
// frames are short and the GPU's own timestamps are the steadier figure.
// Cpu: the process's CPU time (user + system, every thread) between the same glFinish
// calls: on llvmpipe the rendering is this process's threads, so a machine shared with
// other work inflates the wall clock but hardly this one.
enum class TimingBasis { Wall, Gpu, Cpu };

// Median, min and max of frame times (ms); zeros for none.
Timing summary(std::vector<double> times);

// GPU timestamps at both ends of a frame: start() before its first command, stop() after
// its last, elapsed_ms() once it has finished (after glFinish the results are there without
// waiting). Timestamps, not a GL_TIME_ELAPSED range, so a technique's own per-pass queries
// never nest inside ours. available() is false where GL_TIMESTAMP has no counter bits;
// elapsed_ms() is then 0.
class GpuClock {
public:
    explicit GpuClock(const GladGLContext& gl);
    ~GpuClock();
    GpuClock(const GpuClock&) = delete;
    GpuClock& operator=(const GpuClock&) = delete;
    bool available() const { return queries_[0] != 0; }
    void start() { stamp(0); }
    void stop() { stamp(1); }
    double elapsed_ms() const;

private:
    void stamp(int i);
    const GladGLContext& gl_;
    GLuint queries_[2] = {0, 0};
};

// This process's CPU time (user + system, every thread: llvmpipe's rasteriser threads
// included), in ms. On a shared machine it counts the work done, not the waiting.
double process_cpu_ms();

// The `none` frame a measurement interleaves with its own: the same view, with this light
// (-1 and null for none). Its frames alternate with the technique's (none first on even
// frames, second on odd ones), so a drifting load weighs on both alike.
struct Control {
    antumbra_technique* none = nullptr;
    int light_index = -1;
    const antumbra_light_desc* light_desc = nullptr;
};

struct Measurement {
    antumbra_status status = ANTUMBRA_OK;
    std::string error;                // the library's message when status is not OK
    Timing frame;                     // = wall or gpu, as FrameSetup::basis says
    Timing control;                   // the interleaved `none` frames, same basis; zero without a control
    double ratio_to_control = 0;      // median over frames of (frame / the `none` frame beside it); 0 without
    Timing wall, gpu, cpu;            // gpu stays zero where GL_TIMESTAMP has no bits
    antumbra_stats stats{};
    std::vector<float> visibility;    // the mask, bottom row first
};

struct FrameSetup {
    antumbra_context* context;
    antumbra::host::RegisteredScene& scene;
    const antumbra::host::SceneRenderer& renderer;
    const antumbra::host::GBuffer& gbuffer;
    const antumbra::host::Shader& shader;
    const GladGLContext& gl;
    TimingBasis basis = TimingBasis::Wall;
    bool static_light = false;  // --static-light: the light is submitted once, not every frame
};

// `light_index` indexes the registered lights; -1 = no light (ambient occlusion). The light
// is re-submitted every frame (as a moving light would be), so cached shadow maps are
// re-rendered and the frame time is the cost of a frame in which the light moved; with
// `setup.static_light` it is submitted once, before the warm-up, so a technique that caches
// per light reuses its map and the frame time is that of a static light (a camera move
// that keeps the map costs the same: the technique's cache key says when it does).
// `control` (optional) is timed beside every frame, warm-up included.
Measurement measure(const FrameSetup& setup, antumbra_technique* technique, const antumbra::host::Camera& camera,
                    int light_index, const antumbra_light_desc* light_desc, bool ambient_occlusion, int warmup,
                    int frames, const Control* control = nullptr);

}  // namespace bench
