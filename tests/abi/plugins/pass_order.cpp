// Test-only plugin assembled from passes (lib/plugin/passes.hpp), for
// tests/abi/test_passes.cpp. Its "assembly" parameter (NEEDS_RECREATE: passes are
// assembled once per instance) picks a sound order or one of the faults the assembly
// must refuse:
//   sound                      prepare-stage "target" (writes a render target), a pass
//                              whose plan says it has nothing to do, render-only "mark"
//                              (reads the target, clears the output to 0.25) and
//                              "finish" (clears it to 0.5)
//   reads_unwritten            a pass reads a shadow map that no pass writes
//   prepare_reads_render_only  a prepare-stage pass reads what only a render pass writes
//   plan_fails                 a plan that reports ANTUMBRA_ERROR_GL (the call stops there)
#include "plugin/negotiation.hpp"
#include "plugin/passes.hpp"

namespace {

using namespace antumbra::plugin;

enum class Assembly : int { sound, reads_unwritten, prepare_reads_render_only, plan_fails };
const char* const kAssemblyLabels[] = {"sound", "reads_unwritten", "prepare_reads_render_only", "plan_fails"};
constexpr Param<Assembly> kAssembly{1};
const antumbra_param_info kParams[] = {
    param_enum(kAssembly, "assembly", "Which pass order the instance is assembled from.", kAssemblyLabels, 0,
               ANTUMBRA_PARAM_NEEDS_RECREATE),
};

Pass clear_pass(const char* name, float value, Resources reads) {
    Pass p;
    p.name = name;
    p.reads = reads;
    p.writes = kOutput;
    p.run = [value](PassContext& c) -> antumbra_status {
        const float v[4] = {value, value, value, value};
        c.gl().ClearBufferfv(GL_COLOR, 0, v);
        c.profiler().count_draw();
        return ANTUMBRA_OK;
    };
    return p;
}

class PassOrder final : public PassTechnique {
public:
    using PassTechnique::PassTechnique;

protected:
    std::vector<Pass> assemble() override {
        Pass target;
        target.name = "target";
        target.writes = kPluginTarget;
        target.stage = PassStage::prepare_and_render;
        target.run = [](PassContext& c) -> antumbra_status {
            c.profiler().count_draw();
            return ANTUMBRA_OK;
        };
        Pass idle;
        idle.name = "idle";
        idle.writes = kOutput;
        idle.plan = [](PassContext&) { return PassPlan{ANTUMBRA_OK, false}; };
        idle.run = [](PassContext& c) { return c.fail(ANTUMBRA_ERROR_PLUGIN, "a pass whose plan said no ran"); };

        switch (assembly_) {
        case Assembly::sound:
            return {target, idle, clear_pass("mark", 0.25f, kPluginTarget), clear_pass("finish", 0.5f, kOutput)};
        case Assembly::reads_unwritten:
            return {target, clear_pass("lookup", 0.5f, kShadowMap)};
        case Assembly::prepare_reads_render_only: {
            Pass early = target;
            early.name = "early";
            early.reads = kOutput;
            return {clear_pass("mark", 0.25f, 0), early};
        }
        case Assembly::plan_fails: {
            Pass failing = clear_pass("never", 0.5f, 0);
            failing.plan = [](PassContext& c) {
                return PassPlan{c.fail(ANTUMBRA_ERROR_GL, "planned to fail"), false};
            };
            return {clear_pass("mark", 0.25f, 0), failing};
        }
        }
        return {};
    }

    antumbra_status set_param(uint32_t id, double value) override {
        if (id == kAssembly.id) assembly_ = Assembly(int(value));
        return ANTUMBRA_OK;
    }

private:
    Assembly assembly_ = Assembly::sound;
};

const Description kDescription = {
    "pass_order",
    "Test only: passes in a sound order or a faulty one.",
    "1.0.0",
    ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_DIRECTIONAL) | ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_POINT),
    ANTUMBRA_OUTPUT_VISIBILITY,
    0,
    kParams,
};

}  // namespace

ANTUMBRA_PLUGIN(PassOrder, kDescription)
