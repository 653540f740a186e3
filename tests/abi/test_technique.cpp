// Techniques: parameters checked by the library against what the plugin declares, the
// values reaching the plugin, re-creation for NEEDS_RECREATE parameters, light types.
#include <catch2/catch.hpp>

#include "one_box_fixture.hpp"

#include <algorithm>

using namespace antumbra::host;

namespace {
struct ProbeFixture : OneBoxFixture {
    ProbeFixture() : OneBoxFixture(test_plugin_dir() + "/probe.so") {}
    size_t creations() const {
        return size_t(std::count_if(lib.log().begin(), lib.log().end(),
                                    [](const std::string& s) { return s.find("probe created") != std::string::npos; }));
    }
};
}  // namespace

TEST_CASE("parameter values reach the plugin, and refused values do not", "[technique]") {
    ProbeFixture f;
    const uint32_t level = f.id("level");
    REQUIRE(antumbra_technique_set_param(f.tech, level, 0.25) == ANTUMBRA_OK);
    REQUIRE(f.render(f.registered->lights()[0]) == ANTUMBRA_OK);
    std::vector<float> out = read_red_float(f.egl.gl(), f.gbuffer.visibility(), 16, 16);
    CHECK(out[0] == 0.25f);
    CHECK(antumbra_technique_set_param(f.tech, level, 1.5) == ANTUMBRA_ERROR_OUT_OF_RANGE);
    CHECK(std::string(antumbra_get_error_message(f.lib.get())).find("probe.level") != std::string::npos);
    REQUIRE(f.render(f.registered->lights()[0]) == ANTUMBRA_OK);
    out = read_red_float(f.egl.gl(), f.gbuffer.visibility(), 16, 16);
    CHECK(out[0] == 0.25f);  // still the last accepted value

    CHECK(antumbra_technique_set_param(f.tech, f.id("flag"), 2.0) == ANTUMBRA_ERROR_OUT_OF_RANGE);
    CHECK(antumbra_technique_set_param(f.tech, f.id("count"), 2.5) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(antumbra_technique_set_param(f.tech, f.id("mode"), 3.0) == ANTUMBRA_ERROR_OUT_OF_RANGE);
    // The message lists the enum's labels.
    CHECK(std::string(antumbra_get_error_message(f.lib.get())).find("2 = third") != std::string::npos);
}

TEST_CASE("a NEEDS_RECREATE parameter rebuilds the instance at the next call, keeping the others", "[technique]") {
    ProbeFixture f;
    CHECK(f.creations() == 1);
    REQUIRE(antumbra_technique_set_param(f.tech, f.id("level"), 0.5) == ANTUMBRA_OK);
    REQUIRE(antumbra_technique_set_param(f.tech, f.id("size"), 1024) == ANTUMBRA_OK);
    CHECK(f.creations() == 1);  // lazily, not inside set_param
    REQUIRE(f.render(f.registered->lights()[0]) == ANTUMBRA_OK);
    CHECK(f.creations() == 2);
    const std::vector<float> out = read_red_float(f.egl.gl(), f.gbuffer.visibility(), 16, 16);
    CHECK(out[0] == 0.5f);
    double size = 0;
    REQUIRE(antumbra_technique_get_param(f.tech, f.id("size"), &size) == ANTUMBRA_OK);
    CHECK(size == 1024);
}

TEST_CASE("a light type the technique does not declare is refused", "[technique]") {
    ProbeFixture f;
    CHECK(f.render(f.registered->lights()[1]) == ANTUMBRA_ERROR_UNSUPPORTED);
    CHECK(std::string(antumbra_get_error_message(f.lib.get())).find("light type") != std::string::npos);
}

TEST_CASE("objects of another context are refused", "[technique]") {
    ProbeFixture f;
    Library other{0, kLogSilent};
    antumbra_scene* foreign = nullptr;
    REQUIRE(antumbra_scene_create(other.get(), &foreign) == ANTUMBRA_OK);
    antumbra_frame_desc frame = f.gbuffer.frame(f.camera);
    CHECK(antumbra_technique_render(f.tech, foreign, f.registered->lights()[0], &frame, nullptr) ==
          ANTUMBRA_ERROR_INVALID_STATE);
    antumbra_technique* t = nullptr;
    CHECK(antumbra_technique_create(other.get(), f.plugin, &t) == ANTUMBRA_ERROR_INVALID_STATE);
}

TEST_CASE("a plugin with a malformed parameter table is refused at load", "[technique]") {
    test_gl();
    Library lib{0, kLogSilent};
    antumbra_plugin* p = nullptr;
    const std::string path = test_plugin_dir() + "/bad_table.so";
    CHECK(antumbra_plugin_load(lib.get(), path.c_str(), &p) == ANTUMBRA_ERROR_PLUGIN);
    CHECK(std::string(antumbra_get_error_message(lib.get())).find("resolution") != std::string::npos);
}
