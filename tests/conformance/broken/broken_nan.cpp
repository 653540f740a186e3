// Breaks rule 8: writes NaN into the visibility mask. The conformance suite must catch it.
#include "plugin/negotiation.hpp"
#include "plugin/technique_base.hpp"

#include <limits>

namespace {
class NotANumber final : public antumbra::plugin::Technique {
public:
    using Technique::Technique;

protected:
    antumbra_status prepare(const antumbra_call&) override { return ANTUMBRA_OK; }
    antumbra_status render(const antumbra_call& call) override {
        if (antumbra_status st = bind_output(*call.frame, false)) return st;
        profiler().begin_pass("nan");
        const GLfloat nan = std::numeric_limits<float>::quiet_NaN();
        const GLfloat value[4] = {nan, nan, nan, nan};
        gl().ClearBufferfv(GL_COLOR, 0, value);
        profiler().count_draw();
        profiler().end_pass();
        return ANTUMBRA_OK;
    }
};

const antumbra::plugin::Description kDescription = {
    "broken_nan", "Test plugin: writes NaN.", "0.0.1", ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_DIRECTIONAL),
    ANTUMBRA_OUTPUT_VISIBILITY, 0, {}};
}  // namespace

ANTUMBRA_PLUGIN(NotANumber, kDescription)
