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
using antumbra::plugin::PassProfiling;
using antumbra::plugin::PassStage;

// Five passes: the volume geometry (light- and caster-dependent, kept across calls), the
// light's reach into the output, the count in the host's stencil, the statistics-only fill
// probe, and the resolve of the count into the output. The last three run only when some
// instance casts a volume into the view.
class ShadowVolumes final : public antumbra::plugin::PassTechnique {
public:
    using PassTechnique::PassTechnique;

protected:
    std::vector<Pass> assemble() override {
        Pass geometry;
        geometry.name = "volume_geometry";
        geometry.writes = antumbra::plugin::kVolumeGeometry;
        geometry.stage = PassStage::prepare_and_render;
        geometry.profiling = PassProfiling::own_passes;
        geometry.run = [this](PassContext& c) -> antumbra_status {
            std::string error;
            if (!volumes_.ensure_resources(c.gl(), error)) return c.fail(ANTUMBRA_ERROR_GL, "volumes: " + error);
            bool issued = false;
            volumes_.prepare(c.gl(), c.profiler(), c.call, construction(c.call), issued);
            if (!c.rendering && !issued && c.call.stats) c.call.stats->cached = 1;
            return ANTUMBRA_OK;
        };

        Pass reach;
        reach.name = "light_reach";
        reach.reads = antumbra::plugin::kHostDepth;
        reach.writes = antumbra::plugin::kOutput;
        reach.profiling = PassProfiling::own_passes;
        reach.run = [this](PassContext& c) -> antumbra_status {
            std::string error;
            if (!volumes_.light_reach_pass(c.gl(), c.profiler(), *c.call.frame, c.call.light->desc, error))
                return c.fail(ANTUMBRA_ERROR_MISSING_TARGET, "volumes: " + error);
            return ANTUMBRA_OK;
        };

        Pass count;
        count.name = "volumes";
        count.reads = antumbra::plugin::kVolumeGeometry | antumbra::plugin::kHostDepth;
        count.writes = antumbra::plugin::kHostStencil;
        count.plan = [this](PassContext& c) -> PassPlan {
            plans_.clear();
            depth_ = depth_convention(*c.call.frame);
            if (!(c.call.light->desc.flags & ANTUMBRA_LIGHT_NO_SHADOWS))
                plans_ = volumes_.plan(c.gl(), c.call, depth_, construction(c.call), counting(c.call));
            return {ANTUMBRA_OK, !plans_.empty()};
        };
        count.run = [this](PassContext& c) -> antumbra_status {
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
        };

        const auto after_count = [this](PassContext&) { return PassPlan{ANTUMBRA_OK, !plans_.empty()}; };
        Pass probe;
        probe.name = "volume_fill";
        probe.reads = antumbra::plugin::kVolumeGeometry | antumbra::plugin::kHostDepth;
        probe.profiling = PassProfiling::own_passes;
        probe.plan = after_count;
        probe.run = [this](PassContext& c) -> antumbra_status {
            volumes_.fill_probe_pass(c.gl(), c.profiler(), c.call, plans_, depth_);
            return ANTUMBRA_OK;
        };

        Pass resolve;
        resolve.name = "resolve";
        resolve.reads = antumbra::plugin::kHostStencil;
        resolve.writes = antumbra::plugin::kOutput;
        resolve.profiling = PassProfiling::own_passes;
        resolve.plan = after_count;
        resolve.run = [this](PassContext& c) -> antumbra_status {
            volumes_.resolve_pass(c.gl(), c.profiler(), depth_, counting_bits(c.call.frame->stencil_mask));
            return ANTUMBRA_OK;
        };
        return {geometry, reach, count, probe, resolve};
    }

    uint64_t gpu_memory() const override { return volumes_.gpu_bytes(); }

private:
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
    ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_DIRECTIONAL) | ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_SPOT) |
        ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_POINT),
    ANTUMBRA_OUTPUT_VISIBILITY,
    ANTUMBRA_TECHNIQUE_EXACT | ANTUMBRA_TECHNIQUE_NEEDS_STENCIL,
    kParams,
};

}  // namespace

ANTUMBRA_PLUGIN(ShadowVolumes, kDescription)
