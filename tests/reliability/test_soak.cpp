// A bounded soak (issue 17): every plugin renders a few hundred frames of a moving light
// while lights and instances come and go; resident memory stays flat and the GPU memory
// the scene and each technique report stays constant.
#include <catch2/catch.hpp>

#include "fixture.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <fstream>

using namespace reliability;

namespace {

// Resident set size of this process in KiB (/proc/self/status VmRSS).
long rss_kib() {
    std::ifstream status("/proc/self/status");
    std::string key;
    while (status >> key) {
        if (key == "VmRSS:") {
            long kib = 0;
            status >> kib;
            return kib;
        }
        std::getline(status, key);
    }
    return -1;
}

// RSS is read after kWarmup renders and again at the end. The warm-up must outlast the
// driver's own high-water marks: with the split resolve (two draws into a plugin-owned
// depth buffer, lib/plugin/screen_split) llvmpipe's RSS rises in steps of about 1 MB over
// the first 100 to 500 renders of a moving light, the step points differing from run to run
// (thread timing), and then stays flat to at least 7900 renders (measured, session 7). A
// leak of 1 KiB a render still fails the 2 MiB bound below over the 2000 measured renders.
constexpr int kWarmup = 1000;
constexpr int kRendersPerPlugin = kWarmup + 2000;
constexpr int kCycles = 100000;

// Under AddressSanitizer freed memory waits in a quarantine (up to 256 MB) before reuse, so
// RSS grows with every free and says nothing about leaks; there LeakSanitizer checks them.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kRssMeaningful = false;
#else
constexpr bool kRssMeaningful = true;
#endif

}  // namespace

TEST_CASE("soak: moving lights and churning scene objects keep memory flat", "[soak]") {
    BoxScene f;
    antumbra_scene* scene = f.registered->get();
    const uint64_t scene_bytes = antumbra_scene_gpu_memory(scene);

    // Light and instance churn, no GL: handles recycle nothing, memory must not grow.
    const antumbra_light_desc spot = f.scene.lights[0];
    antumbra_instance_desc inst{};
    inst.struct_size = sizeof inst;
    const long rss_before_churn = rss_kib();
    for (int i = 0; i < kCycles; ++i) {
        antumbra_light l{};
        REQUIRE(antumbra_light_create(scene, &spot, &l) == ANTUMBRA_OK);
        REQUIRE(antumbra_light_destroy(scene, l) == ANTUMBRA_OK);
    }
    const long rss_after_churn = rss_kib();
    INFO("RSS " << rss_before_churn << " -> " << rss_after_churn << " KiB over " << kCycles << " light cycles");
    if (kRssMeaningful) CHECK(rss_after_churn - rss_before_churn < 1024);

    for (const char* name : {"none", "shadowmap", "cubemap", "volumes"}) {
        antumbra_technique* t = f.make(name);
        uint32_t resolution = 0;
        if (antumbra_plugin_find_param(f.lib.plugin(name), "resolution", &resolution) == ANTUMBRA_OK)
            REQUIRE(antumbra_technique_set_param(t, resolution, 256) == ANTUMBRA_OK);  // time, not coverage
        const bool point = std::string(name) == "cubemap";
        antumbra_light_desc light = f.scene.lights[point ? 1 : 0];
        antumbra_light handle{};
        REQUIRE(antumbra_light_create(scene, &light, &handle) == ANTUMBRA_OK);
        antumbra_frame_desc frame = f.gbuffer.frame(f.camera);
        antumbra_stats stats{};
        stats.struct_size = sizeof stats;
        long rss_warm = 0;
        uint64_t gpu_warm = 0;
        for (int i = 0; i < kRendersPerPlugin; ++i) {
            // The light moves every frame, so every frame re-renders what it prepared.
            const double a = 0.01 * i;
            if (point) {
                light.position[0] = f.scene.lights[1].position[0] + 0.2 * std::sin(a);
            } else {
                light.direction[0] = f.scene.lights[0].direction[0] + 0.1 * std::sin(a);
            }
            REQUIRE(antumbra_light_update(scene, handle, &light) == ANTUMBRA_OK);
            // And an instance comes and goes (scene geometry changes too).
            antumbra_instance extra{};
            inst.mesh = f.registered->meshes()[0];
            REQUIRE(antumbra_instance_create(scene, &inst, &extra) == ANTUMBRA_OK);
            REQUIRE(antumbra_instance_destroy(scene, extra) == ANTUMBRA_OK);
            REQUIRE(antumbra_technique_render(t, scene, handle, &frame, &stats) == ANTUMBRA_OK);
            if (i == kWarmup) {
                f.egl.gl().Finish();
                rss_warm = rss_kib();
                gpu_warm = stats.gpu_memory_bytes;
            }
            if (i > kWarmup) REQUIRE(stats.gpu_memory_bytes == gpu_warm);
        }
        f.egl.gl().Finish();
        const long rss_end = rss_kib();
        INFO(name << ": RSS " << rss_warm << " -> " << rss_end << " KiB over " << kRendersPerPlugin - kWarmup
                  << " renders; GPU memory " << gpu_warm << " bytes");
        if (kRssMeaningful) CHECK(rss_end - rss_warm < 2048);
        CHECK(antumbra_scene_gpu_memory(scene) == scene_bytes);
        CHECK(f.egl.gl().GetError() == GL_NO_ERROR);
        REQUIRE(antumbra_light_destroy(scene, handle) == ANTUMBRA_OK);
        antumbra_technique_destroy(t);
    }
}
