// Test-only plugin with one parameter of every type: it writes its "level" parameter as
// the visibility, and logs each creation, so tests can see what the library hands it.
#include "plugin/negotiation.hpp"
#include "plugin/technique_base.hpp"

namespace {

using namespace antumbra::plugin;

const char* const kModes[] = {"first", "second", "third"};
const double kLevelSweep[] = {0.0, 0.5, 1.0};
constexpr Param<float> kLevel{1};
const antumbra_param_info kParams[] = {
    param_float(kLevel, "level", "The value written as visibility.", 0.0, 1.0, 1.0, ANTUMBRA_PARAM_SWEEP, kLevelSweep),
    param_bool(2, "flag", "A bool.", false),
    param_int(3, "count", "An int in [1, 8].", 1, 8, 4),
    param_enum(4, "mode", "An enum.", kModes, 1),
    param_int(5, "size", "Rebuilds the instance when changed.", 16, 4096, 256, ANTUMBRA_PARAM_NEEDS_RECREATE),
};

class Probe final : public Technique {
public:
    explicit Probe(const antumbra_host& host) : Technique(host) { log(ANTUMBRA_LOG_INFO, "probe created"); }

protected:
    antumbra_status prepare(const antumbra_call&) override { return ANTUMBRA_OK; }
    antumbra_status render(const antumbra_call& call) override {
        if (antumbra_status st = bind_output(*call.frame, false)) return st;
        const float level = param(call, kLevel);
        const GLfloat v[4] = {level, level, level, level};
        profiler().begin_pass("fill");
        gl().ClearBufferfv(GL_COLOR, 0, v);
        profiler().count_draw();
        profiler().end_pass();
        return ANTUMBRA_OK;
    }
};

const Description kDescription = {"probe", "Test plugin: writes its level parameter.", "0.0.1",
                                  ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_DIRECTIONAL), ANTUMBRA_OUTPUT_VISIBILITY, 0,
                                  kParams};

}  // namespace

ANTUMBRA_PLUGIN(Probe, kDescription)
