// Interface versions: a plugin built against the frozen version-1 header (v1/v1_level.c)
// loads, negotiates version 1 and is driven with the version-1 call layout; plugins built
// on lib/plugin negotiate version 2; extensions answer NULL for ids nobody offers.
#include <catch2/catch.hpp>

#include "one_box_fixture.hpp"

#include <cstring>

using namespace antumbra::host;

namespace {
struct VersionFixture : OneBoxFixture {
    explicit VersionFixture(const std::string& path) : OneBoxFixture(path) {}
    uint32_t interface_version() const {
        antumbra_technique_info info{};
        info.struct_size = sizeof info;
        REQUIRE(antumbra_plugin_get_info(plugin, &info) == ANTUMBRA_OK);
        return info.interface_version;
    }
    antumbra_status render(antumbra_stats* stats = nullptr) {
        return OneBoxFixture::render(registered->lights()[0], stats);
    }
};
}  // namespace

TEST_CASE("a version-1 plugin loads, gets version-1 structs and parameter values, and reports stats",
          "[interface]") {
    VersionFixture f(test_plugin_dir() + "/v1_level.so");
    CHECK(f.interface_version() == 1);
    uint32_t level = 0;
    REQUIRE(antumbra_plugin_find_param(f.plugin, "level", &level) == ANTUMBRA_OK);
    REQUIRE(antumbra_technique_set_param(f.tech, level, 0.375) == ANTUMBRA_OK);
    antumbra_stats stats{};
    stats.struct_size = sizeof stats;
    // The plugin refuses (ANTUMBRA_ERROR_PLUGIN, naming the struct) any struct whose size is
    // not the one it was compiled against.
    REQUIRE(f.render(&stats) == ANTUMBRA_OK);
    INFO(antumbra_get_error_message(f.lib.get()));
    const std::vector<float> out = read_red_float(f.egl.gl(), f.gbuffer.visibility(), 16, 16);
    CHECK(out[0] == 0.375f);
    CHECK(out[16 * 16 - 1] == 0.375f);
    CHECK(stats.pass_count == 1);
    CHECK(stats.draw_calls == 1);
    CHECK(std::string(stats.passes[0].name) == "clear");
    void* instance = nullptr;
    CHECK(antumbra_technique_get_extension(f.tech, "antumbra.shadow_map_export/1", &instance) == nullptr);
    CHECK(instance == nullptr);
}

TEST_CASE("plugins built on lib/plugin negotiate interface version 2", "[interface]") {
    VersionFixture f(test_plugin_dir() + "/probe.so");
    CHECK(f.interface_version() == 2);
    REQUIRE(f.render() == ANTUMBRA_OK);
    void* instance = nullptr;
    CHECK(antumbra_technique_get_extension(f.tech, "antumbra.no_such_extension/1", &instance) == nullptr);
    CHECK(instance == nullptr);
    CHECK(antumbra_technique_get_extension(nullptr, "antumbra.no_such_extension/1", &instance) == nullptr);
    CHECK(antumbra_technique_get_extension(f.tech, nullptr, &instance) == nullptr);
}
