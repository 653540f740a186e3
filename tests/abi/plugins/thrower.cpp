// Test-only plugin that throws at the point its "throw_at" parameter names (and in its
// constructor when ANTUMBRA_TEST_THROW_IN_CREATE is set): the proof that the plugin base
// turns every exception into ANTUMBRA_ERROR_PLUGIN with a message, ends the queries it
// began and restores the host's GL state (tests/abi/test_plugin_exceptions.cpp). Before
// throwing it changes GL state and, mid-pass, leaves its timer and sample queries active.
// Its "size" parameter (NEEDS_RECREATE) is refused when replayed into a fresh instance
// while throw_at is refuse_on_replay, to show that a re-create honours set_param's status.
#include "plugin/negotiation.hpp"
#include "plugin/technique_base.hpp"

#include <cstdlib>
#include <stdexcept>

namespace {

using namespace antumbra::plugin;

enum class ThrowAt : int {
    nothing, set_param, state_scope, prepare, render_mid_pass, render_non_std, gpu_memory, get_extension,
    refuse_on_replay
};
const char* const kThrowLabels[] = {"nothing",        "set_param",      "state_scope",   "prepare",
                                    "render_mid_pass", "render_non_std", "gpu_memory",    "get_extension",
                                    "refuse_on_replay"};
constexpr Param<ThrowAt> kThrowAt{1};
constexpr Param<double> kPoke{2};
constexpr Param<int> kSize{3};
const antumbra_param_info kParams[] = {
    param_enum(kThrowAt, "throw_at", "Where the plugin throws.", kThrowLabels, 0),
    param_float(kPoke, "poke", "Setting it throws when throw_at is set_param.", 0.0, 1.0, 0.0),
    param_int(kSize, "size", "Rebuilds the instance when changed.", 16, 4096, 256, ANTUMBRA_PARAM_NEEDS_RECREATE),
};

class Thrower final : public Technique {
public:
    explicit Thrower(const antumbra_host& host) : Technique(host) {
        if (std::getenv("ANTUMBRA_TEST_THROW_IN_CREATE")) throw std::runtime_error("thrown at create");
    }

    antumbra_status set_param(uint32_t id, double value) override {
        if (id == kThrowAt) throw_at_ = ThrowAt(int(value));
        if (id == kPoke && throw_at_ == ThrowAt::set_param) throw std::runtime_error("thrown at set_param");
        if (id == kSize && throw_at_ == ThrowAt::refuse_on_replay && calls_ == 0)
            return fail(ANTUMBRA_ERROR_UNSUPPORTED, "size refused by a fresh instance");
        return ANTUMBRA_OK;
    }

    const void* extension(const char*) override {
        if (throw_at_ == ThrowAt::get_extension) throw std::runtime_error("thrown at get_extension");
        return nullptr;
    }

protected:
    antumbra_status prepare(const antumbra_call&) override {
        ++calls_;
        if (throw_at_ == ThrowAt::prepare) {
            gl().Enable(GL_CULL_FACE);
            throw std::runtime_error("thrown at prepare");
        }
        return ANTUMBRA_OK;
    }
    antumbra_status render(const antumbra_call& call) override {
        ++calls_;
        if (antumbra_status st = bind_output(*call.frame, false)) return st;
        profiler().begin_pass("fill");
        if (throw_at_ == ThrowAt::render_mid_pass) {
            gl().Enable(GL_DEPTH_TEST);
            gl().BlendColor(0.5f, 0.25f, 0.125f, 1.0f);
            throw std::runtime_error("thrown at render_mid_pass");
        }
        if (throw_at_ == ThrowAt::render_non_std) throw 42;
        const GLfloat lit[4] = {1, 1, 1, 1};
        gl().ClearBufferfv(GL_COLOR, 0, lit);
        profiler().count_draw();
        profiler().end_pass();
        return ANTUMBRA_OK;
    }
    uint64_t gpu_memory() const override {
        if (throw_at_ == ThrowAt::gpu_memory) throw std::runtime_error("thrown at gpu_memory");
        return 0;
    }
    antumbra::gl::StateScope state_scope() const override {
        if (throw_at_ == ThrowAt::state_scope) throw std::runtime_error("thrown at state_scope");
        return {};
    }

private:
    ThrowAt throw_at_ = ThrowAt::nothing;
    int calls_ = 0;
};

const Description kDescription = {"thrower", "Test plugin: throws where it is told to.", "0.0.1",
                                  ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_DIRECTIONAL), ANTUMBRA_OUTPUT_VISIBILITY, 0,
                                  kParams};

}  // namespace

ANTUMBRA_PLUGIN(Thrower, kDescription)
