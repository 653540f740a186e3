// A plugin assembled from passes (lib/plugin/passes.hpp), through the test plugin
// `pass_order`: passes run in their order, prepare runs only the prepare-stage ones, a pass
// whose plan has nothing to do neither runs nor shows in the statistics, each profiled pass
// is a named statistics pass, and an assembly that reads what no earlier pass wrote is
// refused with ANTUMBRA_ERROR_PLUGIN and a message naming the pass, GL state unchanged.
#include <catch2/catch.hpp>

#include "gl/state.hpp"
#include "one_box_fixture.hpp"

#include <string>

using namespace antumbra::host;

namespace {

struct PassFixture : OneBoxFixture {
    PassFixture() : OneBoxFixture(test_plugin_dir() + "/pass_order.so") {}
    // `value` indexes pass_order's labels (sound, reads_unwritten, ...).
    void assemble(double value) { REQUIRE(antumbra_technique_set_param(tech, id("assembly"), value) == ANTUMBRA_OK); }
    antumbra_status call(bool render, antumbra_stats& stats) {
        antumbra_frame_desc f = gbuffer.frame(camera);
        stats = antumbra_stats{};
        stats.struct_size = sizeof stats;
        stats.flags = ANTUMBRA_STATS_SAMPLES;
        const antumbra_light light = registered->lights()[0];
        return render ? antumbra_technique_render(tech, registered->get(), light, &f, &stats)
                      : antumbra_technique_prepare(tech, registered->get(), light, &f, &stats);
    }
    std::vector<std::string> pass_names(const antumbra_stats& stats) const {
        std::vector<std::string> names;
        for (uint32_t i = 0; i < stats.pass_count; ++i) names.emplace_back(stats.passes[i].name);
        return names;
    }
    antumbra::gl::StateSnapshot snapshot() const {
        return antumbra::gl::StateSnapshot::capture(egl.gl(), antumbra::gl::StateScope::everything(egl.gl()));
    }
};

}  // namespace

TEST_CASE("passes run in order, prepare runs the prepare stage only, a pass with no work is skipped",
          "[passes]") {
    PassFixture f;
    antumbra_stats stats{};
    REQUIRE(f.call(false, stats) == ANTUMBRA_OK);
    CHECK(f.pass_names(stats) == std::vector<std::string>{"target"});
    CHECK(stats.draw_calls == 1);

    REQUIRE(f.call(true, stats) == ANTUMBRA_OK);
    CHECK(f.pass_names(stats) == std::vector<std::string>{"target", "mark", "finish"});
    CHECK(stats.draw_calls == 3);
    // The last pass's clear wins, inside the viewport, red only.
    const std::vector<float> out = read_red_float(f.egl.gl(), f.gbuffer.visibility(), 16, 16);
    for (float v : out) CHECK(v == 0.5f);
}

TEST_CASE("an assembly that reads what no earlier pass wrote is refused, state unchanged", "[passes]") {
    struct Fault {
        const char* assembly;
        double value;
        bool render;
        antumbra_status status;
        const char* message;
    };
    const Fault faults[] = {
        {"reads_unwritten", 1, true, ANTUMBRA_ERROR_PLUGIN,
         "internal error in the pass assembly: pass 'lookup' reads a shadow map, which no earlier pass writes"},
        {"reads_unwritten", 1, false, ANTUMBRA_ERROR_PLUGIN,
         "internal error in the pass assembly: pass 'lookup' reads a shadow map, which no earlier pass writes"},
        {"prepare_reads_render_only", 2, false, ANTUMBRA_ERROR_PLUGIN,
         "internal error in the pass assembly: pass 'early' reads the output, which no earlier prepare-stage pass "
         "writes"},
        {"plan_fails", 3, true, ANTUMBRA_ERROR_GL, "planned to fail"},
    };
    for (const Fault& fault : faults) {
        INFO(fault.assembly << (fault.render ? " render" : " prepare"));
        PassFixture f;
        f.assemble(fault.value);
        const antumbra::gl::StateSnapshot before = f.snapshot();
        antumbra_stats stats{};
        CHECK(f.call(fault.render, stats) == fault.status);
        CHECK_THAT(std::string(antumbra_get_error_message(f.lib.get())), Catch::EndsWith(fault.message));
        const antumbra::gl::StateSnapshot after = f.snapshot();
        CHECK(before.differences(after).empty());
    }
}
