// Test-only plugin offering "antumbra.light_batch/1", for tests/abi/test_light_batch.cpp.
// A single render clears the output to a value made from the light (its type and
// position), so each light's mask differs; render_lights runs that same render once per
// light from the batch call's frozen views, and reports every light as SKIPPED (no shadow
// pass), which the generic loop never reports: a test can tell which path ran.
#include "plugin/negotiation.hpp"
#include "plugin/technique_base.hpp"

#include <antumbra/ext/light_batch.h>

#include <cmath>
#include <cstring>

namespace {

using namespace antumbra::plugin;

float value_of(const antumbra_plugin_light& light) {
    return float(std::fmod(0.21 * light.desc.type + 0.37 * std::abs(light.desc.position[0]), 1.0));
}

class Batcher final : public Technique {
public:
    using Technique::Technique;

protected:
    antumbra_status prepare(const antumbra_call&) override { return ANTUMBRA_OK; }
    antumbra_status render(const antumbra_call& call) override {
        if (antumbra_status st = bind_output(*call.frame, false)) return st;
        const float v[4] = {value_of(*call.light), 0.0f, 0.0f, 0.0f};
        gl().ClearBufferfv(GL_COLOR, 0, v);
        profiler().count_draw();
        return ANTUMBRA_OK;
    }
    const void* extension(const char* id) override {
        static const antumbra_ext_light_batch kBatch = {&Batcher::render_lights};
        return std::strcmp(id, ANTUMBRA_EXT_LIGHT_BATCH) == 0 ? &kBatch : nullptr;
    }

private:
    static antumbra_status render_lights(void* instance, const antumbra_light_batch_call* batch) {
        auto* self = static_cast<Batcher*>(static_cast<Technique*>(instance));
        for (uint32_t i = 0; i < batch->light_count; ++i) {
            antumbra_plugin_frame frame = *batch->frame;
            frame.output_texture = batch->output_textures[i];
            antumbra_plugin_stats one{};
            one.struct_size = sizeof one;
            antumbra_call call{};
            call.scene = batch->scene;
            call.light = &batch->lights[i];
            call.frame = &frame;
            call.stats = &one;
            call.params = batch->params;
            call.param_ids = batch->param_ids;
            call.param_count = batch->param_count;
            if (antumbra_status st = self->run(call, true)) return st;
            if (batch->stats) {
                batch->stats->pass_count += one.pass_count;
                batch->stats->draw_calls += one.draw_calls;
            }
            if (batch->light_stats) {
                batch->light_stats[i].result = ANTUMBRA_LIGHT_RESULT_SKIPPED;
                batch->light_stats[i].draw_calls = one.draw_calls;
            }
        }
        return ANTUMBRA_OK;
    }
};

Description description() {
    return {"batcher",
            "Test plugin: clears the output to a value per light, and renders batches itself.",
            "1.0.0",
            ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_DIRECTIONAL) | ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_POINT),
            ANTUMBRA_OUTPUT_VISIBILITY,
            ANTUMBRA_TECHNIQUE_FRACTIONAL,
            ParamList{}};
}

}  // namespace

ANTUMBRA_PLUGIN(Batcher, description())
