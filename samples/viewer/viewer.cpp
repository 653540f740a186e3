// antumbra-viewer: a scene in a window with every technique found. Drag to orbit, scroll
// to zoom, Tab / Shift-Tab to switch technique, L to switch the light type, S to print the
// technique's statistics.
//
//   antumbra-viewer [--scene FILE.glb] [--frames N] [--screenshot FILE.png] [--technique NAME]
//
// --frames renders N frames and exits (with --screenshot, the last one is saved): that is
// how the tests run it under Xvfb.
#include "host/antumbra_bridge.hpp"
#include "host/camera.hpp"
#include "host/default_scene.hpp"
#include "host/gbuffer.hpp"
#include "host/gltf_loader.hpp"
#include "host/image_io.hpp"
#include "host/shading.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace antumbra::host;

namespace {

struct Orbit {
    double azimuth = 0.35, elevation = 0.45, zoom = 1.0;
    bool dragging = false;
    double last_x = 0, last_y = 0;
};

antumbra_proc glfw_proc(void*, const char* name) { return reinterpret_cast<antumbra_proc>(glfwGetProcAddress(name)); }

struct Technique {
    std::string name;
    antumbra_technique* handle;
    uint32_t light_types;
    bool ambient_occlusion;
};

}  // namespace

int main(int argc, char** argv) {
    std::string scene_file, screenshot, only;
    int frames = -1;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--scene" && i + 1 < argc) scene_file = argv[++i];
        else if (a == "--frames" && i + 1 < argc) frames = std::atoi(argv[++i]);
        else if (a == "--screenshot" && i + 1 < argc) screenshot = argv[++i];
        else if (a == "--technique" && i + 1 < argc) only = argv[++i];
        else {
            std::fprintf(stderr, "usage: antumbra-viewer [--scene FILE.glb] [--frames N] [--screenshot FILE.png] "
                                 "[--technique NAME]\n");
            return a == "--help" ? 0 : 2;
        }
    }
    if (!glfwInit()) {
        std::fprintf(stderr, "antumbra-viewer: glfwInit failed (no display? try xvfb-run)\n");
        return 1;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    const int width = 960, height = 540;
    GLFWwindow* window = glfwCreateWindow(width, height, "antumbra", nullptr, nullptr);
    if (!window) {
        std::fprintf(stderr, "antumbra-viewer: no OpenGL 4.5 core window\n");
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(frames < 0 ? 1 : 0);
    int code = 0;
    try {
        GladGLContext gl{};
        if (!gladLoadGLContext(&gl, reinterpret_cast<GLADloadfunc>(glfwGetProcAddress)))
            throw std::runtime_error("cannot load GL through GLFW");
        Scene scene;
        if (scene_file.empty()) scene = default_scene();
        else load_gltf(scene_file, scene);
        const Bounds bounds = scene.bounds();
        const std::vector<antumbra_light_desc> lights = {
            scene.lights.empty() ? directional_light_for(bounds) : scene.lights[0], spot_light_for(bounds),
            point_light_for(bounds), area_light_for(bounds, ANTUMBRA_LIGHT_AREA_RECT)};
        scene.lights = lights;

        // The library gets GLFW's loader, exactly as an engine would pass its own.
        antumbra_context_desc cd{};
        cd.struct_size = sizeof cd;
        cd.get_proc_address = glfw_proc;
        antumbra_context* ctx = nullptr;
        check(antumbra_context_create(&cd, &ctx), nullptr, "antumbra_context_create");
        check(antumbra_plugin_scan(ctx, nullptr, nullptr), ctx, "antumbra_plugin_scan");
        std::vector<Technique> techniques;
        for (uint32_t i = 0; i < antumbra_plugin_count(ctx); ++i) {
            antumbra_plugin* p = antumbra_plugin_get(ctx, i);
            antumbra_technique_info info{};
            info.struct_size = sizeof info;
            check(antumbra_plugin_get_info(p, &info), ctx, "antumbra_plugin_get_info");
            if (!only.empty() && only != info.name) continue;
            antumbra_technique* t = nullptr;
            check(antumbra_technique_create(ctx, p, &t), ctx, "antumbra_technique_create");
            techniques.push_back({info.name, t, info.light_types, info.output == ANTUMBRA_OUTPUT_AMBIENT_OCCLUSION});
        }
        if (techniques.empty()) throw std::runtime_error("no technique found");
        {
            RegisteredScene registered(ctx, scene);
            SceneRenderer renderer(gl, scene);
            GBuffer gbuffer(gl, width, height);
            Shader shader(gl);
            Orbit orbit;
            size_t current = 0, light = 0;
            glfwSetWindowUserPointer(window, &orbit);
            glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) {
                auto* o = static_cast<Orbit*>(glfwGetWindowUserPointer(w));
                o->zoom = std::clamp(o->zoom * std::pow(0.9, dy), 0.2, 4.0);
            });
            bool tab_down = false, l_down = false, s_down = false;
            std::printf("technique: %s, light: %s\n", techniques[current].name.c_str(), light_type_name(lights[light].type));
            for (int frame = 0; !glfwWindowShouldClose(window) && (frames < 0 || frame < frames); ++frame) {
                glfwPollEvents();
                double x, y;
                glfwGetCursorPos(window, &x, &y);
                const bool pressed = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
                if (pressed && orbit.dragging) {
                    orbit.azimuth -= (x - orbit.last_x) * 0.008;
                    orbit.elevation = std::clamp(orbit.elevation + (y - orbit.last_y) * 0.008, -1.4, 1.5);
                }
                orbit.dragging = pressed;
                orbit.last_x = x;
                orbit.last_y = y;
                const bool tab = glfwGetKey(window, GLFW_KEY_TAB) == GLFW_PRESS;
                const bool l = glfwGetKey(window, GLFW_KEY_L) == GLFW_PRESS;
                const bool s = glfwGetKey(window, GLFW_KEY_S) == GLFW_PRESS;
                if (tab && !tab_down) {
                    const bool back = glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS;
                    current = (current + (back ? techniques.size() - 1 : 1)) % techniques.size();
                }
                if (l && !l_down) light = (light + 1) % lights.size();
                if ((tab && !tab_down) || (l && !l_down))
                    std::printf("technique: %s, light: %s\n", techniques[current].name.c_str(),
                                light_type_name(lights[light].type));
                tab_down = tab;
                l_down = l;

                const Camera camera = orbit_camera(bounds, orbit.azimuth, orbit.elevation, width, height, orbit.zoom);
                renderer.draw_gbuffer(gbuffer, camera);
                const Technique& t = techniques[current];
                const bool handles = t.ambient_occlusion || (t.light_types & ANTUMBRA_LIGHT_BIT(lights[light].type));
                antumbra_frame_desc f = gbuffer.frame(camera);
                antumbra_stats stats{};
                stats.struct_size = sizeof stats;
                stats.flags = ANTUMBRA_STATS_GPU_TIME | ANTUMBRA_STATS_SAMPLES;
                const bool want_stats = s && !s_down;
                s_down = s;
                GLuint mask = 0;
                if (handles) {
                    const antumbra_light handle = t.ambient_occlusion ? antumbra_light{0} : registered.lights()[light];
                    check(antumbra_technique_render(t.handle, registered.get(), handle, &f, want_stats ? &stats : nullptr),
                          ctx, "antumbra_technique_render");
                    mask = gbuffer.visibility();
                }
                shader.shade(gbuffer, camera, lights[light], t.ambient_occlusion ? 0 : mask, t.ambient_occlusion ? mask : 0);
                if (want_stats) {
                    std::printf("%s: %u passes, %u draws, %.2f ms GPU, %llu fragments, %.1f MB\n", t.name.c_str(),
                                stats.pass_count, stats.draw_calls, stats.gpu_ms,
                                static_cast<unsigned long long>(stats.samples_passed),
                                double(stats.gpu_memory_bytes) / 1048576.0);
                }
                // Show the shaded image: blit it into the window's framebuffer.
                GLuint read = 0;
                gl.CreateFramebuffers(1, &read);
                gl.NamedFramebufferTexture(read, GL_COLOR_ATTACHMENT0, gbuffer.color(), 0);
                gl.BlitNamedFramebuffer(read, 0, 0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
                gl.DeleteFramebuffers(1, &read);
                if (!screenshot.empty() && frames > 0 && frame == frames - 1)
                    write_png(screenshot, width, height, 4, read_rgba8(gl, gbuffer.color(), width, height).data());
                glfwSwapBuffers(window);
            }
            for (Technique& t : techniques) antumbra_technique_destroy(t.handle);
        }
        antumbra_context_destroy(ctx);
        if (!screenshot.empty()) std::printf("screenshot: %s\n", screenshot.c_str());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "antumbra-viewer: %s\n", e.what());
        code = 1;
    }
    glfwDestroyWindow(window);
    glfwTerminate();
    return code;
}
