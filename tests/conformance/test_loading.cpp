// Rules 1-3 of docs/design.md: one exported symbol, negotiation by range, a sound table.
#include <catch2/catch.hpp>

#include "elf_exports.hpp"
#include "fixture.hpp"

#include <antumbra/plugin.h>

#include <dlfcn.h>

using namespace conformance;

TEST_CASE("the plugin exports exactly one symbol, antumbra_plugin_entry", "[loading]") {
    const std::vector<std::string> symbols = exported_symbols(plugin_path());
    INFO("exported: " << [&] {
        std::string s;
        for (const auto& n : symbols) s += n + " ";
        return s;
    }());
    REQUIRE(symbols.size() == 1);
    CHECK(symbols[0] == ANTUMBRA_PLUGIN_ENTRY_NAME);
}

TEST_CASE("the library loads the plugin and negotiates a version in range", "[loading]") {
    const antumbra_technique_info& info = Fixture::get().info();
    CHECK(info.interface_version >= ANTUMBRA_PLUGIN_INTERFACE_MIN);
    CHECK(info.interface_version <= ANTUMBRA_PLUGIN_INTERFACE_CURRENT);
    CHECK(std::string(info.name).size() > 0);
    CHECK(info.light_types != 0);
    CHECK((info.output == ANTUMBRA_OUTPUT_VISIBILITY || info.output == ANTUMBRA_OUTPUT_AMBIENT_OCCLUSION));
}

TEST_CASE("the entry point refuses interface ranges it does not speak", "[loading]") {
    void* lib = dlopen(plugin_path().c_str(), RTLD_NOW | RTLD_LOCAL);
    REQUIRE(lib != nullptr);
    auto entry = reinterpret_cast<antumbra_plugin_entry_fn>(dlsym(lib, ANTUMBRA_PLUGIN_ENTRY_NAME));
    REQUIRE(entry != nullptr);
    struct Range { uint32_t lo, hi; };
    for (Range r : {Range{0, 0}, Range{ANTUMBRA_PLUGIN_INTERFACE_CURRENT + 100, ANTUMBRA_PLUGIN_INTERFACE_CURRENT + 200}}) {
        antumbra_loader_info loader{};
        loader.struct_size = sizeof loader;
        loader.min_interface_version = r.lo;
        loader.max_interface_version = r.hi;
        loader.library_version = antumbra_library_version();
        antumbra_plugin_api api{};
        api.struct_size = sizeof api;
        INFO("loader speaks " << r.lo << ".." << r.hi);
        CHECK(entry(&loader, &api) == ANTUMBRA_ERROR_INCOMPATIBLE);
    }
    // And it answers a compatible loader every time it is asked (init is repeatable), with
    // a version inside the range and the same one each time.
    uint32_t first_answer = 0;
    for (int i = 0; i < 2; ++i) {
        antumbra_loader_info loader{};
        loader.struct_size = sizeof loader;
        loader.min_interface_version = ANTUMBRA_PLUGIN_INTERFACE_MIN;
        loader.max_interface_version = ANTUMBRA_PLUGIN_INTERFACE_CURRENT;
        antumbra_plugin_api api{};
        api.struct_size = sizeof api;
        CHECK(entry(&loader, &api) == ANTUMBRA_OK);
        CHECK(api.interface_version >= ANTUMBRA_PLUGIN_INTERFACE_MIN);
        CHECK(api.interface_version <= ANTUMBRA_PLUGIN_INTERFACE_CURRENT);
        if (i == 0) first_answer = api.interface_version;
        CHECK(api.interface_version == first_answer);
    }
    dlclose(lib);
}
