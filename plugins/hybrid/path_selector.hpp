// The hybrid's per-light path choice wired to GL and the ABI: one PathChooser per light
// (path_choice.hpp), fed by the instance's own deferred GPU timer or by a cost source the
// host set (antumbra.hybrid_path/1), and the report of the last call. The plugin asks
// planned() what a call should run, brackets each call with begin_call/end_call, and says
// in end_call what the call actually ran.
//
// Context rule: begin_call and end_call run inside a plugin call, its context current;
// planned, last_call and set_cost_source touch no GL.
#pragma once

#include "path_choice.hpp"

#include "gl/deferred_timer.hpp"

#include <antumbra/ext/hybrid_path.h>
#include <antumbra/plugin.h>

#include <unordered_map>

namespace antumbra::hybrid {

enum class ClassifyMode : int { automatic = 0, always = 1, never = 2 };

class PathSelector {
public:
    // What the call's light should run next (before the scene tells whether there is a map).
    PathChooser::Decision planned(const antumbra_call& call, ClassifyMode mode);
    // Collects finished timings; starts timing the call when the chooser needs it (`rendering`
    // false: a prepare, whose work is added to the light's next render).
    void begin_call(const GladGLContext& gl, const antumbra_call& call, ClassifyMode mode, bool rendering);
    // After a successful call: `ran` is what it did (path and reason; reason FORCED or NO_MAP
    // or a path other than the decision's means it does not count for the chooser).
    void end_call(const GladGLContext& gl, const antumbra_call& call, ClassifyMode mode, bool rendering,
                  const PathChooser::Decision& decision, antumbra_hybrid_path_info ran);

    // antumbra.hybrid_path/1
    antumbra_status last_call(antumbra_hybrid_path_info* out) const;
    void set_cost_source(antumbra_hybrid_cost_fn cost, void* user);

private:
    struct LightPaths {
        PathChooser chooser;
        int width = 0, height = 0;
    };
    LightPaths& paths_for(const antumbra_call& call);
    bool self_timed(ClassifyMode mode) const { return !cost_source_ && mode == ClassifyMode::automatic; }
    void collect(const GladGLContext& gl);

    static constexpr uint32_t kRenderTag = 0, kPrepareTag = 1;
    // A host that makes and drops lights without end must not grow this without end.
    static constexpr size_t kMaxLightsTracked = 4096;
    std::unordered_map<uint32_t, LightPaths> lights_;
    std::unordered_map<uint32_t, double> prepare_ms_;  // a prepare's cost, waiting for its render's
    gl::DeferredTimer timer_;
    antumbra_hybrid_cost_fn cost_source_ = nullptr;
    void* cost_user_ = nullptr;
    antumbra_hybrid_path_info last_call_{};
    bool has_last_call_ = false;
};

}  // namespace antumbra::hybrid
