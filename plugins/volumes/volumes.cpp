// `volumes`: exact hard shadows by stencil shadow volumes, counted in the host's own
// depth-stencil attachment. Two constructions (per-triangle volumes from a geometry shader,
// as the thesis did; silhouette-edge volumes from the library's edge multiplicities, found
// by compute passes) and three ways to count (z-pass, z-fail, or per instance whichever is
// exact and cheaper). docs/volumes.md gives the argument for why the count is exact on open,
// non-manifold and inconsistently wound meshes, and the measured cost.
#include "volumes/volume_renderer.hpp"

#include "plugin/negotiation.hpp"
#include "plugin/passes.hpp"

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

using antumbra::plugin::Pass;
using antumbra::plugin::PassContext;
using antumbra::plugin::PassPlan;

// Five passes: the volume geometry (light- and caster-dependent, kept across calls), the
// light's reach into the output, the count in the host's stencil, the statistics-only fill
// probe, and the resolve of the count into the output. The last three run only when some
// instance casts a volume into the view.
class ShadowVolumes final : public antumbra::plugin::PassTechnique {
public:
    using PassTechnique::PassTechnique;

protected:
    std::vector<Pass> assemble() override {
        using namespace antumbra::plugin;
        Pass geometry = make_pass("volume_geometry", 0, kVolumeGeometry,
                                  [this](PassContext& c) { return update_geometry(c); });
        geometry.stage = PassStage::prepare_and_render;
        geometry.profiling = PassProfiling::own_passes;
        Pass reach = make_pass("light_reach", kHostDepth, kOutput, [this](PassContext& c) { return light_reach(c); });
        reach.profiling = PassProfiling::own_passes;
        Pass count = make_pass("volumes", kVolumeGeometry | kHostDepth, kHostStencil,
                               [this](PassContext& c) { return count_volumes(c); });
        count.plan = [this](PassContext& c) { return plan_volumes(c); };
        const auto after_count = [this](PassContext&) { return PassPlan{ANTUMBRA_OK, !plans_.empty()}; };
        Pass probe = make_pass("volume_fill", kVolumeGeometry | kHostDepth, 0, [this](PassContext& c) {
            volumes_.fill_probe_pass(c.gl(), c.profiler(), c.call, plans_, depth_);
            return antumbra_status(ANTUMBRA_OK);
        });
        probe.profiling = PassProfiling::own_passes;
        probe.plan = after_count;
        Pass resolve = make_pass("resolve", kHostStencil, kOutput, [this](PassContext& c) {
            volumes_.resolve_pass(c.gl(), c.profiler(), depth_, counting_bits(c.call.frame->stencil_mask));
            return antumbra_status(ANTUMBRA_OK);
        });
        resolve.profiling = PassProfiling::own_passes;
        resolve.plan = after_count;
        return {geometry, reach, count, probe, resolve};
    }

    uint64_t gpu_memory() const override { return volumes_.gpu_bytes(); }

private:
    antumbra_status update_geometry(PassContext& c) {
        std::string error;
        if (!volumes_.ensure_resources(c.gl(), error)) return c.fail(ANTUMBRA_ERROR_GL, "volumes: " + error);
        bool issued = false;
        volumes_.prepare(c.gl(), c.profiler(), c.call, construction(c.call), issued);
        if (!c.rendering && !issued && c.call.stats) c.call.stats->cached = 1;
        return ANTUMBRA_OK;
    }

    antumbra_status light_reach(PassContext& c) {
        std::string error;
        if (!volumes_.light_reach_pass(c.gl(), c.profiler(), *c.call.frame, c.call.light->desc, error))
            return c.fail(ANTUMBRA_ERROR_MISSING_TARGET, "volumes: " + error);
        return ANTUMBRA_OK;
    }

    // No count when the light casts nothing or no instance's volume reaches the view.
    PassPlan plan_volumes(PassContext& c) {
        plans_.clear();
        depth_ = depth_convention(*c.call.frame);
        if (!(c.call.light->desc.flags & ANTUMBRA_LIGHT_NO_SHADOWS))
            plans_ = volumes_.plan(c.gl(), c.call, depth_, construction(c.call), counting(c.call));
        return {ANTUMBRA_OK, !plans_.empty()};
    }

    antumbra_status count_volumes(PassContext& c) {
        const GladGLContext& gl = c.gl();
        volumes_.begin_volumes(gl, depth_);
        const uint32_t bits = counting_bits(c.call.frame->stencil_mask);
        gl.StencilMask(bits);
        const GLint zero = 0;
        gl.ClearBufferiv(GL_STENCIL, 0, &zero);  // only the counting bits, only in the viewport
        c.profiler().count_draw();
        gl.Enable(GL_STENCIL_TEST);
        gl.StencilFunc(GL_ALWAYS, 0, bits);
        volumes_.draw(gl, c.profiler(), c.call, plans_, depth_, false);
        return ANTUMBRA_OK;
    }

    static Construction construction(const antumbra_call& call) {
        return antumbra::plugin::param(call, kConstructionId);
    }
    static Counting counting(const antumbra_call& call) {
        return antumbra::plugin::param(call, kCountingId);
    }

    VolumeRenderer volumes_;
    // This call's: the host's depth convention and the instances whose volumes are counted.
    DepthConvention depth_{};
    std::vector<InstancePlan> plans_;
};

const antumbra::plugin::Description kDescription = {
    "volumes",
    "Stencil shadow volumes: exact hard shadows, per-triangle or silhouette volumes, z-pass, z-fail or automatic.",
    "1.0.0",
    kVolumeLightTypes,
    ANTUMBRA_OUTPUT_VISIBILITY,
    kVolumeTechniqueFlags,
    kParams,
};

}  // namespace

ANTUMBRA_PLUGIN(ShadowVolumes, kDescription)
