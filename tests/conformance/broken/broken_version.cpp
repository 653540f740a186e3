// Breaks rule 2: answers with an interface version outside the loader's range instead of
// refusing. The loader must refuse it with a message naming both versions.
#include "plugin/negotiation.hpp"
#include "plugin/technique_base.hpp"

namespace {
class Lit final : public antumbra::plugin::Technique {
public:
    using Technique::Technique;

protected:
    antumbra_status prepare(const antumbra_call&) override { return ANTUMBRA_OK; }
    antumbra_status render(const antumbra_call&) override { return ANTUMBRA_OK; }
};

const antumbra::plugin::Description kDescription = {
    "broken_version", "Test plugin: claims interface version 999.", "0.0.1",
    ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_DIRECTIONAL), ANTUMBRA_OUTPUT_VISIBILITY, 0, {}};
}  // namespace

extern "C" ANTUMBRA_PLUGIN_EXPORT antumbra_status antumbra_plugin_entry(const antumbra_loader_info* loader,
                                                                        antumbra_plugin_api* api) {
    static const antumbra_plugin_api table = antumbra::plugin::make_table<Lit>(kDescription);
    if (antumbra_status st = antumbra::plugin::negotiate(loader, api, table)) return st;
    api->interface_version = 999;  // the breach
    return ANTUMBRA_OK;
}
