// Measuring one configuration: the whole frame a host renders (G-buffer, the technique,
// shading), timed over N frames after warm-up with glFinish and the wall clock, then one
// more frame with the technique's statistics on (queries change timing, so they are kept
// out of the timed frames).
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

struct Measurement {
    antumbra_status status = ANTUMBRA_OK;
    std::string error;                // the library's message when status is not OK
    Timing frame;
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
};

// `light_index` indexes the registered lights; -1 = no light (ambient occlusion). The light
// is re-submitted every frame (as a moving light would be), so cached shadow maps are
// re-rendered and the frame time is the cost of a frame in which the light moved.
Measurement measure(const FrameSetup& setup, antumbra_technique* technique, const antumbra::host::Camera& camera,
                    int light_index, const antumbra_light_desc* light_desc, bool ambient_occlusion, int warmup,
                    int frames);

}  // namespace bench
