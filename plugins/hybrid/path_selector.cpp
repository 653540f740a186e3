#include "path_selector.hpp"

namespace antumbra::hybrid {

namespace {

uint64_t tag_of(uint32_t light_id, uint32_t kind, uint32_t path) {
    return (uint64_t(light_id) << 8) | (uint64_t(kind) << 4) | path;
}

}  // namespace

PathSelector::LightPaths& PathSelector::paths_for(const antumbra_call& call) {
    if (lights_.size() > kMaxLightsTracked && !lights_.count(call.light->id)) lights_.clear();
    LightPaths& light = lights_[call.light->id];
    // A new target size: the costs measured before say nothing about it.
    const int w = call.frame->viewport[2], h = call.frame->viewport[3];
    if (light.width != w || light.height != h) light = LightPaths{PathChooser{}, w, h};
    return light;
}

PathChooser::Decision PathSelector::planned(const antumbra_call& call, ClassifyMode mode) {
    switch (mode) {
    case ClassifyMode::always: return {Path::classify, Reason::forced};
    case ClassifyMode::never: return {Path::volumes, Reason::forced};
    case ClassifyMode::automatic: break;
    }
    return paths_for(call).chooser.next();
}

void PathSelector::collect(const GladGLContext& gl) {
    timer_.collect(gl, [this](uint64_t tag, double ms) {
        const uint32_t light_id = uint32_t(tag >> 8);
        const auto found = lights_.find(light_id);
        if (found == lights_.end()) return;
        double& before = prepare_ms_[light_id];
        if (((tag >> 4) & 0xF) == kPrepareTag) {
            before += ms;
            return;
        }
        found->second.chooser.measured(Path(tag & 0xF), ms + before);
        before = 0.0;
    });
}

void PathSelector::begin_call(const GladGLContext& gl, const antumbra_call& call, ClassifyMode mode, bool rendering) {
    if (!call.light || !self_timed(mode)) return;
    collect(gl);
    // A prepare is timed only when it will draw the map, the one thing the paths differ
    // in before the render.
    if (!rendering && planned(call, mode).path != Path::classify) return;
    timer_.begin(gl);
}

void PathSelector::end_call(const GladGLContext& gl, const antumbra_call& call, ClassifyMode mode, bool rendering,
                            const PathChooser::Decision& decision, antumbra_hybrid_path_info ran) {
    if (!call.light) return;
    if (!rendering) {
        if (timer_.open()) timer_.end(gl, tag_of(call.light->id, kPrepareTag, 0));
        return;
    }
    LightPaths& light = paths_for(call);
    // Only a call that ran what the chooser asked for counts towards its comparison.
    const bool counts = mode == ClassifyMode::automatic && ran.reason == uint32_t(decision.reason) &&
                        ran.path == uint32_t(decision.path);
    if (counts) {
        light.chooser.ran();
        if (timer_.open()) timer_.end(gl, tag_of(call.light->id, kRenderTag, ran.path));
        if (cost_source_) light.chooser.measured(decision.path, cost_source_(cost_user_, call.light->id, ran.path));
    } else {
        timer_.cancel();
    }
    ran.light_id = call.light->id;
    ran.classify_ms = light.chooser.cost(Path::classify);
    ran.volumes_ms = light.chooser.cost(Path::volumes);
    ran.calls_until_probe = light.chooser.calls_until_probe();
    last_call_ = ran;
    has_last_call_ = true;
}

antumbra_status PathSelector::last_call(antumbra_hybrid_path_info* out) const {
    if (!out) return ANTUMBRA_ERROR_INVALID_ARGUMENT;
    if (!has_last_call_) return ANTUMBRA_ERROR_INVALID_STATE;
    *out = last_call_;
    return ANTUMBRA_OK;
}

void PathSelector::set_cost_source(antumbra_hybrid_cost_fn cost, void* user) {
    cost_source_ = cost;
    cost_user_ = user;
    lights_.clear();
    prepare_ms_.clear();
    timer_.cancel();
}

}  // namespace antumbra::hybrid
