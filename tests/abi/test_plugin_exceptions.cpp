// The plugin base under exceptions: the test-only plugin `thrower` throws at each point a
// technique's code runs (constructor, set_param, state_scope, prepare, render mid-pass
// with queries active, a non-std exception, gpu_memory, get_extension). At every point the
// call ends with ANTUMBRA_ERROR_PLUGIN and a message naming it, no GL query is left
// active, the host's whole GL state is as before, and the next call works.
#include <catch2/catch.hpp>

#include "gl/state.hpp"
#include "one_box_fixture.hpp"

#include <cstdlib>

using namespace antumbra::host;

namespace {

struct ThrowerFixture : OneBoxFixture {
    ThrowerFixture() : OneBoxFixture(test_plugin_dir() + "/thrower.so") {}
    void throw_at(double where) { REQUIRE(antumbra_technique_set_param(tech, id("throw_at"), where) == ANTUMBRA_OK); }
    antumbra_status call(bool render) {
        antumbra_frame_desc f = gbuffer.frame(camera);
        antumbra_stats stats{};
        stats.struct_size = sizeof stats;
        stats.flags = ANTUMBRA_STATS_GPU_TIME | ANTUMBRA_STATS_SAMPLES;  // queries active in every pass
        return render ? antumbra_technique_render(tech, registered->get(), registered->lights()[0], &f, &stats)
                      : antumbra_technique_prepare(tech, registered->get(), registered->lights()[0], &f, &stats);
    }
    std::string message() const { return antumbra_get_error_message(lib.get()); }
    antumbra::gl::StateSnapshot snapshot() const {
        return antumbra::gl::StateSnapshot::capture(egl.gl(), antumbra::gl::StateScope::everything(egl.gl()));
    }
    // The query active on this context for `target`, or 0.
    GLint active_query(GLenum target) const {
        GLint q = 0;
        egl.gl().GetQueryiv(target, GL_CURRENT_QUERY, &q);
        return q;
    }
};

}  // namespace

TEST_CASE("an exception at any point of prepare or render becomes ANTUMBRA_ERROR_PLUGIN, state intact",
          "[exceptions]") {
    struct Point {
        double throw_at;
        bool render;
        const char* message;
    };
    const Point points[] = {
        {2, false, "internal error in prepare: thrown at state_scope"},
        {2, true, "internal error in render: thrown at state_scope"},
        {3, false, "internal error in prepare: thrown at prepare"},
        {4, true, "internal error in render: thrown at render_mid_pass"},
        {5, true, "internal error in render: an exception not derived from std::exception"},
        {6, false, "internal error in prepare: thrown at gpu_memory"},
        {6, true, "internal error in render: thrown at gpu_memory"},
    };
    ThrowerFixture f;
    for (const Point& p : points) {
        INFO("throw_at " << p.throw_at << (p.render ? " in render" : " in prepare"));
        f.throw_at(p.throw_at);
        const antumbra::gl::StateSnapshot before = f.snapshot();
        CHECK(f.call(p.render) == ANTUMBRA_ERROR_PLUGIN);
        CHECK_THAT(f.message(), Catch::Contains(p.message));
        CHECK(f.active_query(GL_TIME_ELAPSED) == 0);
        CHECK(f.active_query(GL_SAMPLES_PASSED) == 0);
        for (const std::string& d : before.differences(f.snapshot())) FAIL_CHECK("GL state changed: " << d);
        // And the instance still works: its queries can begin again, its output is written.
        f.throw_at(0);
        CHECK(f.call(true) == ANTUMBRA_OK);
        CHECK(read_red_float(f.egl.gl(), f.gbuffer.visibility(), 16, 16)[0] == 1.0f);
        for (const std::string& e : f.lib.log())
            if (e.find("GL debug") != std::string::npos && e.find("error") != std::string::npos) FAIL_CHECK(e);
    }
}

TEST_CASE("an exception in set_param or get_extension is reported, not propagated", "[exceptions]") {
    ThrowerFixture f;
    f.throw_at(1);
    CHECK(antumbra_technique_set_param(f.tech, f.id("poke"), 0.5) == ANTUMBRA_ERROR_PLUGIN);
    CHECK_THAT(f.message(), Catch::Contains("internal error in set_param: thrown at set_param"));
    double poke = -1;
    REQUIRE(antumbra_technique_get_param(f.tech, f.id("poke"), &poke) == ANTUMBRA_OK);
    CHECK(poke == 0.0);  // the refused value was not stored

    f.throw_at(7);
    void* instance = nullptr;
    CHECK(antumbra_technique_get_extension(f.tech, "antumbra.shadow_map_export/1", &instance) == nullptr);
    CHECK(instance == nullptr);
    CHECK(std::any_of(f.lib.log().begin(), f.lib.log().end(), [](const std::string& l) {
        return l.find("internal error in get_extension: thrown at get_extension") != std::string::npos;
    }));
}

TEST_CASE("an exception in the constructor fails create with a message", "[exceptions]") {
    test_gl();
    Library lib{0, kLogSilent};
    antumbra_plugin* plugin = nullptr;
    const std::string path = test_plugin_dir() + "/thrower.so";
    REQUIRE(antumbra_plugin_load(lib.get(), path.c_str(), &plugin) == ANTUMBRA_OK);
    ::setenv("ANTUMBRA_TEST_THROW_IN_CREATE", "1", 1);
    antumbra_technique* tech = nullptr;
    const antumbra_status st = antumbra_technique_create(lib.get(), plugin, &tech);
    ::unsetenv("ANTUMBRA_TEST_THROW_IN_CREATE");
    CHECK(st == ANTUMBRA_ERROR_PLUGIN);
    CHECK(tech == nullptr);
    CHECK_THAT(std::string(antumbra_get_error_message(lib.get())), Catch::Contains("internal error in create: thrown at create"));
}

TEST_CASE("a re-create honours set_param's status when the values are replayed", "[exceptions]") {
    ThrowerFixture f;
    REQUIRE(f.call(true) == ANTUMBRA_OK);  // the instance has run: it accepts a new size
    f.throw_at(8);
    REQUIRE(antumbra_technique_set_param(f.tech, f.id("size"), 512) == ANTUMBRA_OK);
    // The re-created instance refuses the replayed size: the call fails, naming it ...
    CHECK(f.call(true) == ANTUMBRA_ERROR_UNSUPPORTED);
    CHECK_THAT(f.message(), Catch::Contains("could not be re-created: size = 512"));
    CHECK_THAT(f.message(), Catch::Contains("size refused by a fresh instance"));
    // ... and every later call fails the same way (never runs a half-configured instance)
    // until the parameters allow a re-create again.
    CHECK(f.call(false) == ANTUMBRA_ERROR_UNSUPPORTED);
    REQUIRE(antumbra_technique_set_param(f.tech, f.id("throw_at"), 0) == ANTUMBRA_OK);
    CHECK(f.call(true) == ANTUMBRA_OK);
}
