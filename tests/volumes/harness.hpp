// The host the volumes tests drive: one headless GL context with the library and the
// volumes plugin, a host scene registered once, its G-buffer, and one call that renders a
// camera and light with given parameters and reads back what a test looks at (the mask,
// the stencil the count was left in, the surfaces the rasterizer saw).
#pragma once

#include "host/antumbra_bridge.hpp"
#include "host/camera.hpp"
#include "host/egl_context.hpp"
#include "host/gbuffer.hpp"
#include "host/scene.hpp"

#include <antumbra/antumbra.h>

#include <memory>
#include <string>
#include <vector>

namespace volumes_test {

// Parameter values of the plugin (its enums, by value).
enum Construction { kPerTriangle = 0, kSilhouette = 1 };
enum Counting { kZPass = 0, kZFail = 1, kAutomatic = 2 };
const char* construction_name(int c);
const char* counting_name(int c);

// The process-wide GL context, library and plugin.
class World {
public:
    static World& get();
    const GladGLContext& gl() const { return egl_.gl(); }
    antumbra_context* context() const { return library_->get(); }
    antumbra_plugin* plugin() const { return plugin_; }
    uint32_t param_id(const char* name) const;

private:
    World();
    antumbra::host::EglContext egl_{false};
    std::unique_ptr<antumbra::host::Library> library_;
    antumbra_plugin* plugin_ = nullptr;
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
};

// A host scene registered with the library, with a G-buffer of its own.
class SceneUnderTest {
public:
    SceneUnderTest(antumbra::host::Scene scene, int width, int height,
                   antumbra::host::GBufferOptions options = {});
    const antumbra::host::Scene& scene() const { return scene_; }
    antumbra::host::RegisteredScene& registered() { return *registered_; }
    const antumbra::host::GBuffer& gbuffer() const { return *gbuffer_; }
    int width() const { return width_; }
    int height() const { return height_; }

    // Draws the G-buffer for `camera`, renders the volumes with `options`, reads back.
    Frame render(const antumbra::host::Camera& camera, const RenderOptions& options = {});

private:
    antumbra::host::Scene scene_;
    int width_, height_;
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
