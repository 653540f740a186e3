// `none`: every pixel lit. The control measurement every cost ratio is taken against, and
// the simplest subject of the conformance suite. It runs no shadow pass at all: one clear
// of the output's red channel inside the viewport.
#include "plugin/negotiation.hpp"
#include "plugin/passes.hpp"

namespace {

class NoShadows final : public antumbra::plugin::PassTechnique {
public:
    using PassTechnique::PassTechnique;

protected:
    // One pass, in render only: prepare has nothing to bring up to date.
    std::vector<antumbra::plugin::Pass> assemble() override {
        antumbra::plugin::Pass clear;
        clear.name = "clear";
        clear.writes = antumbra::plugin::kOutput;
        clear.run = [](antumbra::plugin::PassContext& c) -> antumbra_status {
            const GLfloat lit[4] = {1.0f, 1.0f, 1.0f, 1.0f};
            c.gl().ClearBufferfv(GL_COLOR, 0, lit);  // honours the scissor and the red-only mask
            c.profiler().count_draw();
            return ANTUMBRA_OK;
        };
        return {clear};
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
