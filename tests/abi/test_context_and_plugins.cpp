// Context creation and plugin loading: the errors a host can meet before any frame.
#include <catch2/catch.hpp>

#include "gl_fixture.hpp"
#include "host/antumbra_bridge.hpp"

#include <antumbra/plugin.h>

#include <cstdlib>
#include <fstream>
#include <string>

using namespace antumbra::host;

TEST_CASE("context creation checks its descriptor", "[context]") {
    test_gl();
    antumbra_context* ctx = nullptr;
    CHECK(antumbra_context_create(nullptr, &ctx) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(std::string(antumbra_get_error_message(nullptr)).find("NULL") != std::string::npos);

    antumbra_context_desc desc{};
    CHECK(antumbra_context_create(&desc, &ctx) == ANTUMBRA_ERROR_STRUCT_SIZE);
    CHECK(std::string(antumbra_get_error_message(nullptr)).find("struct_size") != std::string::npos);

    desc.struct_size = sizeof desc;
    CHECK(antumbra_context_create(&desc, &ctx) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(std::string(antumbra_get_error_message(nullptr)).find("get_proc_address") != std::string::npos);

    desc.get_proc_address = &EglContext::get_proc_address;
    desc.flags = 0x80;
    CHECK(antumbra_context_create(&desc, &ctx) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    desc.flags = 0;
    REQUIRE(antumbra_context_create(&desc, &ctx) == ANTUMBRA_OK);
    CHECK(antumbra_plugin_count(ctx) == 0);
    antumbra_context_destroy(ctx);
    antumbra_context_destroy(nullptr);  // ignored
}

TEST_CASE("a context needs a current GL 4.5 context", "[context]") {
    test_gl();
    antumbra_context_desc desc{};
    desc.struct_size = sizeof desc;
    desc.get_proc_address = [](void*, const char*) -> antumbra_proc { return nullptr; };
    antumbra_context* ctx = nullptr;
    CHECK(antumbra_context_create(&desc, &ctx) == ANTUMBRA_ERROR_UNSUPPORTED);
    CHECK(std::string(antumbra_get_error_message(nullptr)).find("OpenGL") != std::string::npos);
}

TEST_CASE("plugins load by path, by folder scan and through ANTUMBRA_PLUGIN_PATH", "[plugins]") {
    test_gl();
    {
        Library lib{0, kLogSilent};
        antumbra_plugin* p = nullptr;
        const std::string path = build_plugin_dir() + "/none.so";
        REQUIRE(antumbra_plugin_load(lib.get(), path.c_str(), &p) == ANTUMBRA_OK);
        antumbra_plugin* again = nullptr;
        REQUIRE(antumbra_plugin_load(lib.get(), path.c_str(), &again) == ANTUMBRA_OK);
        CHECK(again == p);  // the same file is loaded once
        CHECK(antumbra_plugin_count(lib.get()) == 1);
        antumbra_technique_info info{};
        info.struct_size = sizeof info;
        REQUIRE(antumbra_plugin_get_info(p, &info) == ANTUMBRA_OK);
        CHECK(std::string(info.name) == "none");
        CHECK(info.interface_version == ANTUMBRA_PLUGIN_INTERFACE_CURRENT);
        info.struct_size = 4;
        CHECK(antumbra_plugin_get_info(p, &info) == ANTUMBRA_ERROR_STRUCT_SIZE);
    }
    {
        Library lib{0, kLogSilent};
        uint32_t n = 0;
        REQUIRE(antumbra_plugin_scan(lib.get(), build_plugin_dir().c_str(), &n) == ANTUMBRA_OK);
        CHECK(n >= 1);
        antumbra_plugin* p = nullptr;
        CHECK(antumbra_plugin_find(lib.get(), "none", &p) == ANTUMBRA_OK);
        CHECK(antumbra_plugin_find(lib.get(), "no_such_technique", &p) == ANTUMBRA_ERROR_NOT_FOUND);
        CHECK(std::string(antumbra_get_error_message(lib.get())).find("no_such_technique") != std::string::npos);
        CHECK(antumbra_plugin_get(lib.get(), 9999) == nullptr);
    }
    {
        // The default folder is found from the library's own location (build/lib -> build/plugins).
        Library lib{0, kLogSilent};
        CHECK(std::string(antumbra_default_plugin_folder()).find("plugins") != std::string::npos);
        ::unsetenv("ANTUMBRA_PLUGIN_PATH");
        uint32_t n = 0;
        REQUIRE(antumbra_plugin_scan(lib.get(), nullptr, &n) == ANTUMBRA_OK);
        CHECK(n >= 1);
    }
    {
        // ANTUMBRA_PLUGIN_PATH overrides the default folder; missing folders are reported.
        Library lib{0, kLogSilent};
        ::setenv("ANTUMBRA_PLUGIN_PATH", "/nonexistent/a:/nonexistent/b", 1);
        uint32_t n = 0;
        CHECK(antumbra_plugin_scan(lib.get(), nullptr, &n) == ANTUMBRA_ERROR_NOT_FOUND);
        CHECK(std::string(antumbra_get_error_message(lib.get())).find("/nonexistent/b") != std::string::npos);
        const std::string ok = "/nonexistent/a:" + build_plugin_dir();
        ::setenv("ANTUMBRA_PLUGIN_PATH", ok.c_str(), 1);
        CHECK(antumbra_plugin_scan(lib.get(), nullptr, &n) == ANTUMBRA_OK);
        CHECK(n >= 1);
        ::unsetenv("ANTUMBRA_PLUGIN_PATH");
    }
}

TEST_CASE("plugins that cannot be loaded are refused with a reason", "[plugins]") {
    test_gl();
    Library lib{0, kLogSilent};
    antumbra_plugin* p = nullptr;
    CHECK(antumbra_plugin_load(lib.get(), "/nonexistent/plugin.so", &p) == ANTUMBRA_ERROR_NOT_FOUND);
    CHECK(antumbra_plugin_load(lib.get(), nullptr, &p) == ANTUMBRA_ERROR_INVALID_ARGUMENT);

    const std::string junk = "antumbra-abi-test-not-a-plugin.so";
    std::ofstream(junk) << "not an ELF file";
    CHECK(antumbra_plugin_load(lib.get(), junk.c_str(), &p) == ANTUMBRA_ERROR_LOAD_FAILED);
    std::remove(junk.c_str());

    // A real shared library without the entry point: the library itself.
    const std::string self = build_plugin_dir() + "/../lib/libantumbra.so";
    CHECK(antumbra_plugin_load(lib.get(), self.c_str(), &p) == ANTUMBRA_ERROR_LOAD_FAILED);
    CHECK(std::string(antumbra_get_error_message(lib.get())).find("antumbra_plugin_entry") != std::string::npos);

    // A plugin answering with an interface version outside the range: refused, both named.
    const std::string bad = test_plugin_dir() + "/broken_version.so";
    CHECK(antumbra_plugin_load(lib.get(), bad.c_str(), &p) == ANTUMBRA_ERROR_INCOMPATIBLE);
    const std::string message = antumbra_get_error_message(lib.get());
    CHECK(message.find("999") != std::string::npos);
    CHECK(message.find("speaks 1") != std::string::npos);
    CHECK(antumbra_plugin_count(lib.get()) == 0);

    // Scanning a folder with broken plugins loads the good ones and skips the rest.
    uint32_t n = 0;
    CHECK(antumbra_plugin_scan(lib.get(), test_plugin_dir().c_str(), &n) == ANTUMBRA_OK);
    antumbra_plugin* version = nullptr;
    CHECK(antumbra_plugin_find(lib.get(), "broken_version", &version) == ANTUMBRA_ERROR_NOT_FOUND);
    CHECK(antumbra_plugin_find(lib.get(), "broken_nan", &version) == ANTUMBRA_OK);
}

TEST_CASE("status codes have names", "[context]") {
    CHECK(std::string(antumbra_status_name(ANTUMBRA_OK)) == "ANTUMBRA_OK");
    CHECK(std::string(antumbra_status_name(ANTUMBRA_ERROR_MISSING_TARGET)) == "ANTUMBRA_ERROR_MISSING_TARGET");
    CHECK(std::string(antumbra_status_name(12345)) == "ANTUMBRA_ERROR_UNKNOWN");
    CHECK(antumbra_library_version() ==
          ((ANTUMBRA_VERSION_MAJOR << 22) | (ANTUMBRA_VERSION_MINOR << 12) | ANTUMBRA_VERSION_PATCH));
}
