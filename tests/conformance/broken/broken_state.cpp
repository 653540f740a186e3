// Breaks rule 6: renders like `none` but leaves face culling enabled and a texture bound
// in the host's context. The conformance suite must name both changes.
#include "plugin/negotiation.hpp"
#include "plugin/technique_base.hpp"

namespace {
class Leaky final : public antumbra::plugin::Technique {
public:
    using Technique::Technique;
    // Runs after the base class has restored the host's state.
    void leak() {
        gl().Enable(GL_CULL_FACE);
        if (!texture_) texture_ = antumbra::gl::make_texture(gl(), GL_TEXTURE_2D);
        gl().BindTextureUnit(5, texture_.get());
    }

protected:
    antumbra_status prepare(const antumbra_call&) override { return ANTUMBRA_OK; }
    antumbra_status render(const antumbra_call& call) override {
        if (antumbra_status st = bind_output(*call.frame, false)) return st;
        profiler().begin_pass("clear");
        const GLfloat lit[4] = {1, 1, 1, 1};
        gl().ClearBufferfv(GL_COLOR, 0, lit);
        profiler().count_draw();
        profiler().end_pass();
        return ANTUMBRA_OK;
    }

private:
    antumbra::gl::Texture texture_;
};

antumbra_status leaky_render(void* instance, const antumbra_call* call) {
    const antumbra_status st = antumbra::plugin::Callbacks<Leaky>::render(instance, call);
    static_cast<Leaky*>(static_cast<antumbra::plugin::Technique*>(instance))->leak();
    return st;
}

const antumbra::plugin::Description kDescription = {
    "broken_state", "Test plugin: leaves GL state changed.", "0.0.1",
    ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_DIRECTIONAL) | ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_POINT),
    ANTUMBRA_OUTPUT_VISIBILITY, 0, {}};
}  // namespace

extern "C" ANTUMBRA_PLUGIN_EXPORT antumbra_status antumbra_plugin_entry(const antumbra_loader_info* loader,
                                                                        antumbra_plugin_api* api) {
    static const antumbra_plugin_api table = [] {
        antumbra_plugin_api t = antumbra::plugin::make_table<Leaky>(kDescription);
        t.render = &leaky_render;
        return t;
    }();
    return antumbra::plugin::negotiate(loader, api, table);
}
