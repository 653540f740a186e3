// `volumes`: exact hard shadows by stencil shadow volumes, counted in the host's own
// depth-stencil attachment. Two constructions (per-triangle volumes from a geometry shader,
// as the thesis did; silhouette-edge volumes from the library's edge multiplicities, found
// by compute passes) and three ways to count (z-pass, z-fail, or per instance whichever is
// exact and cheaper). docs/volumes.md gives the argument for why the count is exact on open,
// non-manifold and inconsistently wound meshes, and the measured cost.
#include "volumes/volume_technique.hpp"

#include "plugin/negotiation.hpp"
#include "plugin/technique_base.hpp"

#include <vector>

namespace {

using namespace antumbra::volumes;

// Stable parameter ids (the get/set keys), with the type each is read as.
constexpr antumbra::plugin::Param<Construction> kConstructionId{1};
constexpr antumbra::plugin::Param<Counting> kCountingId{2};

const char* const kConstructionLabels[] = {"per_triangle", "silhouette"};
const char* const kCountingLabels[] = {"z_pass", "z_fail", "automatic"};
const double kConstructionSweep[] = {kPerTriangle, kSilhouette};
const double kCountingSweep[] = {kZPass, kZFail, kAutomatic};

const antumbra_param_info kParams[] = {
    antumbra::plugin::param_enum(kConstructionId, "construction",
                                 "How volumes are built: one per triangle by a geometry shader (the thesis's "
                                 "baseline), or from silhouette edges with multiplicities (compute shaders)",
                                 kConstructionLabels, kSilhouette, ANTUMBRA_PARAM_SWEEP, kConstructionSweep),
    antumbra::plugin::param_enum(kCountingId, "counting",
                                 "How the stencil counts: z-pass (wrong where the eye is inside a volume), z-fail "
                                 "(capped, always exact), or automatic: z-fail only for instances whose volume can "
                                 "reach the eye",
                                 kCountingLabels, kAutomatic, ANTUMBRA_PARAM_SWEEP, kCountingSweep),
};

class ShadowVolumes final : public VolumeTechnique {
public:
    using VolumeTechnique::VolumeTechnique;

protected:
    antumbra_status render(const antumbra_call& call) override {
        bool issued = false;
        if (antumbra_status st = update(call, issued)) return st;
        const antumbra_plugin_frame& frame = *call.frame;
        const DepthConvention depth = depth_convention(frame);
        if (antumbra_status st = bind_output(frame, false)) return st;
        std::string error;
        if (!volumes_.light_reach_pass(gl(), profiler(), frame, call.light->desc, error))
            return fail(ANTUMBRA_ERROR_MISSING_TARGET, "volumes: " + error);
        if (call.light->desc.flags & ANTUMBRA_LIGHT_NO_SHADOWS) return ANTUMBRA_OK;

        const std::vector<InstancePlan> plans =
            volumes_.plan(gl(), call, depth, construction(call), counting(call));
        if (plans.empty()) return ANTUMBRA_OK;
        if (antumbra_status st = bind_output(frame, true)) return st;
        const uint32_t bits = counting_bits(frame.stencil_mask);
        volumes_.begin_volumes(gl(), depth);

        profiler().begin_pass("volumes");
        gl().StencilMask(bits);
        const GLint zero = 0;
        gl().ClearBufferiv(GL_STENCIL, 0, &zero);  // only the counting bits, only in the viewport
        profiler().count_draw();
        gl().Enable(GL_STENCIL_TEST);
        gl().StencilFunc(GL_ALWAYS, 0, bits);
        volumes_.draw(gl(), profiler(), call, plans, depth, false);
        profiler().end_pass();

        volumes_.fill_probe_pass(gl(), profiler(), call, plans, depth);

        volumes_.resolve_pass(gl(), profiler(), depth, bits);
        return ANTUMBRA_OK;
    }

    uint64_t gpu_memory() const override { return volumes_.gpu_bytes(); }

private:
    static Construction construction(const antumbra_call& call) {
        return antumbra::plugin::param(call, kConstructionId);
    }
    static Counting counting(const antumbra_call& call) {
        return antumbra::plugin::param(call, kCountingId);
    }

    antumbra_status update(const antumbra_call& call, bool& issued) override {
        std::string error;
        if (!volumes_.ensure_resources(gl(), error)) return fail(ANTUMBRA_ERROR_GL, "volumes: " + error);
        volumes_.prepare(gl(), profiler(), call, construction(call), issued);
        return ANTUMBRA_OK;
    }
};

const antumbra::plugin::Description kDescription = {
    "volumes",
    "Stencil shadow volumes: exact hard shadows, per-triangle or silhouette volumes, z-pass, z-fail or automatic.",
    "1.0.0",
    ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_DIRECTIONAL) | ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_SPOT) |
        ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_POINT),
    ANTUMBRA_OUTPUT_VISIBILITY,
    ANTUMBRA_TECHNIQUE_EXACT | ANTUMBRA_TECHNIQUE_NEEDS_STENCIL,
    kParams,
};

}  // namespace

ANTUMBRA_PLUGIN(ShadowVolumes, kDescription)
