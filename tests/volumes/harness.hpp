// The host the volumes tests drive: one headless GL context with the library and the
// volumes plugin, a host scene registered once, its G-buffer, and one call that renders a
// camera and light with given parameters and reads back what a test looks at (the mask,
// the stencil the count was left in, the surfaces the rasterizer saw). The hybrid's tests
// drive their plugin through the same host (a SceneUnderTest names the plugin it renders).
#pragma once

#include "host/antumbra_bridge.hpp"
#include "host/camera.hpp"
#include "host/egl_context.hpp"
#include "host/gbuffer.hpp"
#include "host/scene.hpp"

#include <antumbra/antumbra.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace volumes_test {

// Parameter values of the plugin (its enums, by value).
enum Construction { kPerTriangle = 0, kSilhouette = 1 };
enum Counting { kZPass = 0, kZFail = 1, kAutomatic = 2 };
const char* construction_name(int c);
const char* counting_name(int c);

// The volumes plugin's file (the default plugin under test).
const char* volumes_plugin_path();

// The process-wide GL context, library and plugins (each loaded once, on first use).
class World {
public:
    static World& get();
    const GladGLContext& gl() const { return egl_.gl(); }
    antumbra_context* context() const { return library_->get(); }
    antumbra_plugin* plugin(const std::string& path = volumes_plugin_path());
    uint32_t param_id(const char* name, const std::string& path = volumes_plugin_path());
    // Whether the plugin has a parameter of that name.
    bool has_param(const char* name, const std::string& path);

private:
    World();
    antumbra::host::EglContext egl_{false};
    std::unique_ptr<antumbra::host::Library> library_;
    std::map<std::string, antumbra_plugin*> plugins_;
};

struct Frame {
    int width = 0, height = 0;
    std::vector<float> visibility;       // red channel, row 0 at the bottom
    std::vector<unsigned char> stencil;  // the host stencil after the call
    std::vector<float> depth;
    std::vector<int> instance, primitive;  // what the G-buffer saw (-1 = background)
    antumbra_stats stats{};
    antumbra_status status = ANTUMBRA_OK;
    std::string message;
};

struct RenderOptions {
    int construction = kSilhouette;
    int counting = kAutomatic;
    uint32_t stencil_mask = 0xFF;
    size_t light = 0;             // index into the host scene's lights
    bool stats = false;           // ask for GPU time and samples
    unsigned char stencil_before = 0;  // what the host's stencil holds before the call
    // Further parameters by name (construction and counting are set where the plugin has them).
    std::vector<std::pair<std::string, double>> params;
    // Render with this technique (the caller's, kept across calls; `params` are still set on
    // it) instead of a fresh one made and destroyed for the call.
    antumbra_technique* technique = nullptr;
};

// A host scene registered with the library, with a G-buffer of its own.
class SceneUnderTest {
public:
    SceneUnderTest(antumbra::host::Scene scene, int width, int height,
                   antumbra::host::GBufferOptions options = {}, std::string plugin_path = volumes_plugin_path());
    const antumbra::host::Scene& scene() const { return scene_; }
    antumbra::host::RegisteredScene& registered() { return *registered_; }
    const antumbra::host::GBuffer& gbuffer() const { return *gbuffer_; }
    int width() const { return width_; }
    int height() const { return height_; }

    // Draws the G-buffer for `camera`, renders the plugin with `options`, reads back.
    Frame render(const antumbra::host::Camera& camera, const RenderOptions& options = {});

private:
    antumbra::host::Scene scene_;
    int width_, height_;
    std::string plugin_path_;
    std::unique_ptr<antumbra::host::RegisteredScene> registered_;
    std::unique_ptr<antumbra::host::SceneRenderer> renderer_;
    std::unique_ptr<antumbra::host::GBuffer> gbuffer_;
};

// Prints one line to stdout when VOLUMES_TEST_VERBOSE is set (figures for the docs).
void report(const std::string& line);

// A camera at `eye` looking at `target`, with the host's perspective conventions.
antumbra::host::Camera camera_at(const glm::dvec3& eye, const glm::dvec3& target, int width, int height,
                                 double near_plane, double far_plane,
                                 uint32_t depth_range = ANTUMBRA_DEPTH_NEGATIVE_ONE_TO_ONE, double fovy = 0.9);

}  // namespace volumes_test
