// One headless GL context for the whole test binary (made on first use).
#pragma once

#include "host/egl_context.hpp"

#include <cstdlib>
#include <string>

inline antumbra::host::EglContext& test_gl() {
    static antumbra::host::EglContext context(true);
    return context;
}

inline std::string env_or(const char* name, const char* fallback) {
    const char* v = std::getenv(name);
    return v && *v ? v : fallback;
}
inline std::string test_plugin_dir() { return env_or("ANTUMBRA_TEST_PLUGIN_DIR", "build/test-plugins"); }
inline std::string build_plugin_dir() { return env_or("ANTUMBRA_BUILD_PLUGIN_DIR", "build/plugins"); }
