// Test-only plugin whose parameter table is malformed (a default outside its range): the
// loader must refuse it at load time with a message naming the parameter.
#include "plugin/negotiation.hpp"
#include "plugin/technique_base.hpp"

namespace {

using namespace antumbra::plugin;

const antumbra_param_info kParams[] = {param_int(1, "resolution", "Default outside the range.", 16, 64, 1024)};

class Nothing final : public Technique {
public:
    using Technique::Technique;

protected:
    antumbra_status prepare(const antumbra_call&) override { return ANTUMBRA_OK; }
    antumbra_status render(const antumbra_call&) override { return ANTUMBRA_OK; }
};

const Description kDescription = {"bad_table", "Test plugin: malformed parameter table.", "0.0.1",
                                  ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_DIRECTIONAL), ANTUMBRA_OUTPUT_VISIBILITY, 0,
                                  kParams};

}  // namespace

ANTUMBRA_PLUGIN(Nothing, kDescription)
