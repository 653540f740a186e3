// antumbra-conformance PLUGIN.so [Catch2 options and test names]
// Runs one plugin through the contract of docs/design.md. The plugin path may also come
// from --plugin PATH or $ANTUMBRA_CONFORMANCE_PLUGIN.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "fixture.hpp"

#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    std::vector<char*> rest{argv[0]};
    std::string plugin;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--plugin" && i + 1 < argc) {
            plugin = argv[++i];
        } else if (plugin.empty() && a.size() > 3 &&
                   (a.compare(a.size() - 3, 3, ".so") == 0 || a.find(".so.") != std::string::npos)) {
            plugin = a;
        } else {
            rest.push_back(argv[i]);
        }
    }
    if (plugin.empty())
        if (const char* env = std::getenv("ANTUMBRA_CONFORMANCE_PLUGIN")) plugin = env;
    if (plugin.empty()) {
        std::fprintf(stderr, "usage: antumbra-conformance PLUGIN.so [Catch2 options]\n");
        return 2;
    }
    conformance::set_plugin_path(plugin);
    std::printf("conformance: %s\n", plugin.c_str());
    Catch::Session session;
    if (int rc = session.applyCommandLine(int(rest.size()), rest.data())) return rc;
    return session.run();
}
