// libFuzzer target: the glTF loading path of the samples, bytes -> tinygltf -> host Scene ->
// registration with the library (meshes, instances, lights) on a real GL context. A file
// may be refused (an exception with a message); anything else a sanitizer sees is a bug.
#include "host/antumbra_bridge.hpp"
#include "host/egl_context.hpp"
#include "host/gltf_loader.hpp"

#include <cstdint>
#include <memory>

namespace {
antumbra::host::EglContext* g_gl = nullptr;
antumbra::host::Library* g_lib = nullptr;
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    g_gl = new antumbra::host::EglContext(false);
    g_lib = new antumbra::host::Library(0, antumbra::host::kLogSilent);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    antumbra::host::Scene scene;
    try {
        antumbra::host::load_gltf_memory(data, size, "fuzz input", scene);
    } catch (const std::exception&) {
        return 0;  // refused with a message: what a bad file should get
    }
    // Keep each input cheap: a huge (valid) mesh says nothing new about robustness.
    if (scene.triangle_count() > 200000) return 0;
    try {
        antumbra::host::RegisteredScene registered(g_lib->get(), scene);
    } catch (const antumbra::host::AntumbraError&) {
        // The library refused something (e.g. NaN positions, singular matrices): fine.
    }
    return 0;
}
