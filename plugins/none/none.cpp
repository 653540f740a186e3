// `none`: every pixel lit. The control measurement every cost ratio is taken against, and
// the simplest subject of the conformance suite. It runs no shadow pass at all: one clear
// of the output's red channel inside the viewport.
#include "plugin/negotiation.hpp"
#include "plugin/technique_base.hpp"

namespace {

class NoShadows final : public antumbra::plugin::Technique {
public:
    using Technique::Technique;

protected:
    antumbra_status prepare(const antumbra_call&) override { return ANTUMBRA_OK; }

    antumbra_status render(const antumbra_call& call) override {
        if (antumbra_status st = bind_output(*call.frame, false)) return st;
        profiler().begin_pass("clear");
        const GLfloat lit[4] = {1.0f, 1.0f, 1.0f, 1.0f};
        gl().ClearBufferfv(GL_COLOR, 0, lit);  // honours the scissor and the red-only mask
        profiler().count_draw();
        profiler().end_pass();
        return ANTUMBRA_OK;
    }
};

const antumbra::plugin::Description kDescription = {
    "none",
    "No shadows: visibility 1 everywhere. The control for every cost ratio.",
    "1.0.0",
    ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_DIRECTIONAL) | ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_SPOT) |
        ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_POINT) | ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_AREA_RECT) |
        ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_AREA_DISC) | ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_AREA_SPHERE),
    ANTUMBRA_OUTPUT_VISIBILITY,
    0,
    {},
};

}  // namespace

ANTUMBRA_PLUGIN(NoShadows, kDescription)
