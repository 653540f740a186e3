// A technique assembled from passes: a map pass, a volume pass, screen passes, a resolve,
// in the order the technique lists them, instead of one fixed render. The hybrid chains a
// map pass, a stencil-masked volume pass and a resolve; a shadow-map technique is a map
// pass and a resolve; `none` is one clear.
//
// Each pass declares
//   - its name (the statistics' pass name when the assembly profiles it),
//   - what it reads and writes (Resource bits), checked before the pass runs: a read must
//     be the host's (depth, normals, its stencil), something the technique keeps across
//     calls, or what an earlier pass of this call wrote; a pass that writes the output or
//     the host's stencil gets the output framebuffer bound (with the host's depth-stencil
//     attachment when it reads or writes the stencil), once per change of binding,
//   - when it runs: in prepare and render (the passes that bring cached state up to date:
//     maps, volume geometry) or in render only,
//   - how it is profiled: as one statistics pass named after it, or through passes of its
//     own (a cube map's six faces, the volumes' light, count and resolve passes).
// plan() does the CPU side and says whether the pass has work this call (a cached map, a
// light that casts nothing: no); run() issues the GL work. Every pass of a call runs
// inside the call's state scope (Technique::run): whatever a pass changes, the host gets
// its state back; a pass that throws ends the call as ANTUMBRA_ERROR_PLUGIN.
//
// Lifetime: a PassTechnique owns its passes; the passes and what they hold live as long as
// the technique instance. Everything runs on the thread of the call, its context current.
#pragma once

#include "plugin/technique_base.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace antumbra::plugin {

// What passes read and write.
enum Resource : uint32_t {
    kHostDepth = 1u << 0,      // frame.depth_texture (always there)
    kHostNormals = 1u << 1,    // frame.normal_texture (when the host gave one)
    kHostStencil = 1u << 2,    // the granted bits of the host's depth-stencil attachment
    kOutput = 1u << 3,         // frame.output_texture, the visibility mask
    kShadowMap = 1u << 4,      // a map the technique owns
    kVolumeGeometry = 1u << 5, // silhouettes, triangle lists: what volumes are drawn from
    kPluginTarget = 1u << 6,   // a render target the technique owns
};
using Resources = uint32_t;

// What the host hands every call (readable by any pass).
constexpr Resources kHostResources = kHostDepth | kHostNormals | kHostStencil;

enum class PassStage { prepare_and_render, render_only };
enum class PassProfiling { one_pass, own_passes };

class PassTechnique;

// What a pass sees of its call and technique.
class PassContext {
public:
    const antumbra_call& call;
    const bool rendering;  // false in prepare

    const GladGLContext& gl() const;
    gl::PassProfiler& profiler() const;
    // Reports a failure (antumbra_get_error_message says `message`) and returns `status`.
    antumbra_status fail(antumbra_status status, const std::string& message) const;

private:
    friend class PassTechnique;
    PassContext(PassTechnique& technique, const antumbra_call& c, bool r) : call(c), rendering(r), technique_(technique) {}
    PassTechnique& technique_;
};

struct PassPlan {
    antumbra_status status = ANTUMBRA_OK;  // not OK: the call ends with it (fail() reported why)
    bool runs = true;                      // false: nothing to do this call (its output stays valid)
};

struct Pass {
    std::string name;
    Resources reads = 0;
    Resources writes = 0;
    PassStage stage = PassStage::render_only;
    PassProfiling profiling = PassProfiling::one_pass;
    std::function<PassPlan(PassContext&)> plan;        // empty: always runs
    std::function<antumbra_status(PassContext&)> run;  // required
};

// A render-only pass profiled as one statistics pass of its name (set stage, profiling
// and plan on the result for anything else).
Pass make_pass(std::string name, Resources reads, Resources writes, std::function<antumbra_status(PassContext&)> run);

class PassTechnique : public Technique {
public:
    using Technique::Technique;

protected:
    // The passes in the order they run; called once, on the first call (the technique's
    // members exist by then, so passes may capture `this`).
    virtual std::vector<Pass> assemble() = 0;
    // What the technique keeps valid across calls before its passes run (e.g. kShadowMap
    // for a map that a prepare-stage pass keeps), readable without a writer in this call.
    virtual Resources kept_resources() const { return 0; }

    // Plans and runs one pass for `call` as the assembly would (binding the output when the
    // pass writes it, profiling it when it is one_pass): for an extension's entry point that
    // runs passes of the technique outside prepare and render (a batch's map passes). Sets
    // `ran` to whether the pass had work.
    antumbra_status run_pass(const Pass& pass, const antumbra_call& call, bool rendering, bool& ran);

    antumbra_status prepare(const antumbra_call& call) final { return run_passes(call, false); }
    antumbra_status render(const antumbra_call& call) final { return run_passes(call, true); }

private:
    friend class PassContext;
    antumbra_status run_passes(const antumbra_call& call, bool rendering);
    // `bound_binding`: the output binding made so far in this call (passes.cpp's Binding).
    antumbra_status plan_and_run(const Pass& pass, PassContext& context, int& bound_binding, bool& ran);

    std::vector<Pass> passes_;
    bool assembled_ = false;
};

// The name of one Resource bit ("host stencil", "output", ...), for messages.
const char* resource_name(Resources bit);

}  // namespace antumbra::plugin
