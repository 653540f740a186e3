// What the shadow tests share: one GL context and library with the shadow plugins loaded,
// a host scene registered with it, techniques with parameters set by name, and a frame
// rendered into a G-buffer and read back with every pixel's world position.
#pragma once

#include "host/antumbra_bridge.hpp"
#include "host/camera.hpp"
#include "host/egl_context.hpp"
#include "host/gbuffer.hpp"
#include "host/scene.hpp"

#include "light_desc.hpp"

#include "shadow/light_space.hpp"
#include "shadow/params.hpp"
#include "shadow/shadow_scene.hpp"

#include <antumbra/antumbra.h>

#include <glm/glm.hpp>

#include <memory>
#include <string>
#include <vector>

namespace shadowtest {

using antumbra::host::Camera;
using antumbra::host::Scene;

// The process-wide GL context and library (plugins loaded from the build tree).
struct Gl {
    static Gl& get();
    const GladGLContext& gl() const { return egl.gl(); }
    antumbra_plugin* plugin(const std::string& name) const { return library->plugin(name); }
    antumbra_context* context() const { return library->get(); }

    antumbra::host::EglContext egl{false};
    std::unique_ptr<antumbra::host::Library> library;

private:
    Gl();
};

// A host scene registered with antumbra, and a renderer for its G-buffer.
class World {
public:
    explicit World(Scene scene);
    const Scene& scene() const { return scene_; }
    antumbra_scene* handle() const { return registered_->get(); }
    antumbra_light light(size_t i = 0) const { return registered_->lights().at(i); }
    void update_light(size_t i, const antumbra_light_desc& desc);
    void update_instance(size_t i, const glm::dmat4& model, uint32_t flags);
    // The bounds the plugins fit their frusta to, computed from the host scene like the
    // library computes them (the transformed mesh bounds of each instance).
    antumbra::shadow::ShadowScene shadow_scene() const;
    const antumbra::host::SceneRenderer& renderer() const { return *renderer_; }

private:
    Scene scene_;
    std::unique_ptr<antumbra::host::RegisteredScene> registered_;
    std::unique_ptr<antumbra::host::SceneRenderer> renderer_;
};

// A technique of a loaded plugin, destroyed with the object.
class Technique {
public:
    explicit Technique(const std::string& plugin);
    ~Technique();
    Technique(const Technique&) = delete;
    Technique& operator=(const Technique&) = delete;
    antumbra_technique* get() const { return t_; }
    Technique& set(const std::string& param, double value);
    double param(const std::string& name) const;

private:
    antumbra_plugin* plugin_ = nullptr;
    antumbra_technique* t_ = nullptr;
};

struct Frame {
    int width = 0, height = 0;
    std::vector<float> visibility;     // the technique's output, row 0 at the bottom
    std::vector<float> depth;
    std::vector<int> instance;         // -1 = background
    std::vector<int> primitive;
    std::vector<glm::dvec3> world;     // reconstructed in double from depth
    std::vector<glm::vec3> normal;     // the G-buffer's world normal (facing the camera)
    antumbra_stats stats{};            // of the render call
    antumbra_stats prepare_stats{};    // of the prepare call (RenderOptions::prepare_first)
    std::vector<std::string> state_changes;  // GL state the calls changed (RenderOptions::check_state)
    size_t index(int x, int y) const { return size_t(y) * size_t(width) + size_t(x); }
    bool background(size_t i) const { return instance[i] < 0; }
};

struct RenderOptions {
    bool with_normals = true;          // hand frame.normal_texture to the technique
    bool prepare_first = false;        // call prepare, then render
    bool check_state = false;          // record the GL state the technique's calls changed
    uint32_t stats_flags = 0;          // antumbra_stats::flags of the render call (ANTUMBRA_STATS_*)
};

// A 6 x 6 ground (6 x 6 quads) with three 0.6 boxes standing on it at (0, 0), (2.5, 1) and
// (-2, -2.5), no lights: the reach-bound and split-resolve tests add their own.
Scene ground_with_three_boxes();

// The draw calls of the statistics pass named `name` in `f` (0 when there is none).
uint32_t pass_draws(const Frame& f, const char* name);

// Draws the G-buffer for `camera`, renders the technique's mask and reads everything back.
// Throws with the library's message when a call fails.
Frame render(World& world, Technique& technique, antumbra_light light, const Camera& camera,
             const RenderOptions& options = {});

// Renders `lights` in one batch (antumbra_technique_render_lights) into the layers of one
// R32F array over a G-buffer drawn for `camera`, and returns per light how many pixels
// differ bit for bit from `singles[l].visibility` (each light's own single render, same
// camera and size). Throws with the library's message when the batch call fails.
std::vector<size_t> batch_differs_from_singles(World& world, Technique& batched,
                                               const std::vector<antumbra_light>& lights, const Camera& camera,
                                               const std::vector<Frame>& singles);

// The host's own bindings where a batch binds its own (storage slots 0-2, the indirect
// buffer, a vertex array, and a cube-map array on texture unit 2, where the batch reads its
// maps), made and bound for a state comparison around a call; unbound and deleted after.
struct HostBindings {
    HostBindings();
    ~HostBindings();
    HostBindings(const HostBindings&) = delete;
    HostBindings& operator=(const HostBindings&) = delete;
    GLuint buffers[4] = {};
    GLuint vao = 0, cube_array = 0;
};

// What a batch renders into: a G-buffer drawn for `camera`, its frame (output_texture 0)
// and one R32F 2D texture per light, cleared to `sentinel` (so a pixel the batch does not
// write shows), handed over as `out`. The textures are deleted with it.
struct BatchTargets {
    BatchTargets(World& world, const Camera& camera, size_t count, float sentinel = -7.0f);
    ~BatchTargets();
    BatchTargets(const BatchTargets&) = delete;
    BatchTargets& operator=(const BatchTargets&) = delete;
    std::vector<float> read(size_t i) const;  // output i's red channel
    antumbra::host::GBuffer gbuffer;
    antumbra_frame_desc frame{};
    std::vector<GLuint> outputs;
    antumbra_light_outputs out{};
    int width, height;
};

// What the technique's per-light cache holds now (antumbra_technique_get_cache_info).
antumbra_cache_info cache_info(const Technique& t);

// A camera looking from `eye` at `target`, square, with a finite far plane.
Camera look_camera(const glm::dvec3& eye, const glm::dvec3& target, int size, double fovy = 0.8,
                   double near_plane = 0.05, double far_plane = 100.0, const glm::dvec3& up = {0, 1, 0});

// The same camera conventions less common in tests: an orthographic one (half-width
// `half_width`, near 0.1, far 60) and a reversed-Z one with an infinite far plane ([0, 1]
// depth, fovy 0.9), both square.
Camera orthographic_camera(const glm::dvec3& eye, const glm::dvec3& target, int size, double half_width);
Camera reversed_infinite_camera(const glm::dvec3& eye, const glm::dvec3& target, int size);

// A host light as a plugin sees it (the fields lib/shadow reads: type, position,
// direction, range, spot angle).
antumbra_plugin_light_desc plugin_light_desc(const antumbra_light_desc& d);

using antumbra::test_support::directional_light;
using antumbra::test_support::point_light;
using antumbra::test_support::spot_light;

// The frustum the shadowmap plugin fits for this directional light, camera and settings
// (the same lib/shadow code with the same inputs).
antumbra::shadow::LightSpace directional_fit(const World& world, const glm::dvec3& direction, const Camera& camera,
                                             const antumbra::shadow::MapSettings& settings);
// The settings a technique's parameters currently say.
antumbra::shadow::MapSettings settings_of(const Technique& technique);

// Writes a mask as a PNG under $ANTUMBRA_TEST_OUT (when set), for looking at failures.
void save_mask(const std::string& name, const Frame& frame);

}  // namespace shadowtest
