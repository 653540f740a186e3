#include "plugin/passes.hpp"

namespace antumbra::plugin {

namespace {

// The binding a pass needs: none, the output alone, or the output with the host's
// depth-stencil attachment.
enum class Binding { none, output, output_and_stencil };

Binding binding_for(const Pass& pass) {
    if (!(pass.writes & (kOutput | kHostStencil))) return Binding::none;
    return ((pass.reads | pass.writes) & kHostStencil) ? Binding::output_and_stencil : Binding::output;
}

std::string names_of(Resources bits) {
    std::string s;
    for (Resources bit = 1; bit != 0 && bit <= bits; bit <<= 1) {
        if (!(bits & bit)) continue;
        if (!s.empty()) s += ", ";
        s += resource_name(bit);
    }
    return s;
}

// Each pass reads only what the host gives, what the technique keeps, or what an earlier
// pass that runs in the same calls wrote. Empty when the order is sound.
std::string order_error(const std::vector<Pass>& passes, Resources kept) {
    Resources written_any = kHostResources | kept, written_prepare = kHostResources | kept;
    for (const Pass& pass : passes) {
        const bool in_prepare = pass.stage == PassStage::prepare_and_render;
        const Resources available = in_prepare ? written_prepare : written_any;
        if (const Resources missing = pass.reads & ~available)
            return "pass '" + pass.name + "' reads " + names_of(missing) +
                   (in_prepare ? ", which no earlier prepare-stage pass writes" : ", which no earlier pass writes");
        if (!pass.run) return "pass '" + pass.name + "' has nothing to run";
        written_any |= pass.writes;
        if (in_prepare) written_prepare |= pass.writes;
    }
    return {};
}

}  // namespace

const char* resource_name(Resources bit) {
    switch (bit) {
    case kHostDepth: return "the host's depth";
    case kHostNormals: return "the host's normals";
    case kHostStencil: return "the host's stencil";
    case kOutput: return "the output";
    case kShadowMap: return "a shadow map";
    case kVolumeGeometry: return "volume geometry";
    case kPluginTarget: return "a render target";
    default: return "an unknown resource";
    }
}

Pass make_pass(std::string name, Resources reads, Resources writes, std::function<antumbra_status(PassContext&)> run) {
    Pass pass;
    pass.name = std::move(name);
    pass.reads = reads;
    pass.writes = writes;
    pass.run = std::move(run);
    return pass;
}

const GladGLContext& PassContext::gl() const { return technique_.gl(); }
gl::PassProfiler& PassContext::profiler() const { return technique_.profiler(); }
antumbra_status PassContext::fail(antumbra_status status, const std::string& message) const {
    return technique_.fail(status, message);
}

antumbra_status PassTechnique::run_passes(const antumbra_call& call, bool rendering) {
    if (!assembled_) {
        std::vector<Pass> passes = assemble();
        // A technique whose passes read what nothing wrote is a bug in the plugin: refuse
        // every call rather than draw from stale or missing data.
        if (const std::string error = order_error(passes, kept_resources()); !error.empty())
            return fail(ANTUMBRA_ERROR_PLUGIN, "internal error in the pass assembly: " + error);
        passes_ = std::move(passes);
        assembled_ = true;
    }
    PassContext context(*this, call, rendering);
    int bound = int(Binding::none);
    for (const Pass& pass : passes_) {
        if (!rendering && pass.stage == PassStage::render_only) continue;
        bool ran = false;
        if (antumbra_status st = plan_and_run(pass, context, bound, ran)) return st;
    }
    return ANTUMBRA_OK;
}

antumbra_status PassTechnique::run_pass(const Pass& pass, const antumbra_call& call, bool rendering, bool& ran) {
    PassContext context(*this, call, rendering);
    int bound = int(Binding::none);
    return plan_and_run(pass, context, bound, ran);
}

antumbra_status PassTechnique::plan_and_run(const Pass& pass, PassContext& context, int& bound_binding, bool& ran) {
    ran = false;
    if (pass.plan) {
        const PassPlan plan = pass.plan(context);
        if (plan.status != ANTUMBRA_OK) return plan.status;
        if (!plan.runs) return ANTUMBRA_OK;
    }
    const Binding needed = binding_for(pass);
    if (needed != Binding::none && int(needed) != bound_binding) {
        if (antumbra_status st = bind_output(*context.call.frame, needed == Binding::output_and_stencil)) return st;
        bound_binding = int(needed);
    }
    const bool profiled = pass.profiling == PassProfiling::one_pass;
    if (profiled) profiler().begin_pass(pass.name.c_str());
    const antumbra_status st = pass.run(context);
    if (profiled) profiler().end_pass();
    ran = true;
    return st;
}

}  // namespace antumbra::plugin
