// The world the conformance suite runs a plugin in: a debug GL context, the library, the
// plugin under test, a small scene with every light type, a G-buffer whose viewport is
// offset inside larger targets (so writes outside the viewport show), and the host's own
// record of GL errors.
#pragma once

#include "host/antumbra_bridge.hpp"
#include "host/camera.hpp"
#include "host/egl_context.hpp"
#include "host/gbuffer.hpp"
#include "host/scene.hpp"

#include "gl/state.hpp"

#include <antumbra/antumbra.h>

#include <memory>
#include <string>
#include <vector>

namespace conformance {

// The plugin path given on the command line.
const std::string& plugin_path();
void set_plugin_path(const std::string& path);

// The suite's scene: a ground, a box standing on it and a sphere floating above it; with
// one light of each type (lights[type - 1]), placed so that every shadow falls in view.
antumbra::host::Scene conformance_scene_geometry();
antumbra::host::Scene conformance_scene();
// The camera the suite looks at that scene with.
antumbra::host::Camera conformance_camera(const antumbra::host::Scene& scene, int width, int height);

class Fixture {
public:
    static Fixture& get();

    const GladGLContext& gl() const { return egl_.gl(); }
    antumbra_context* context() const { return library_->get(); }
    antumbra_plugin* plugin() const { return plugin_; }
    const antumbra_technique_info& info() const { return info_; }
    antumbra_scene* scene() const { return registered_->get(); }
    antumbra::host::GBuffer& gbuffer() const { return *gbuffer_; }
    const antumbra::host::Camera& camera() const { return camera_; }
    const int* viewport() const { return viewport_; }

    bool is_ao() const { return info_.output == ANTUMBRA_OUTPUT_AMBIENT_OCCLUSION; }
    bool needs_stencil() const { return (info_.flags & ANTUMBRA_TECHNIQUE_NEEDS_STENCIL) != 0; }
    // The lights this technique handles ({0} alone for AO techniques), and their types.
    std::vector<antumbra_light> supported_lights() const;
    std::vector<antumbra_light_type> supported_light_types() const;
    // A light of a type the technique does not handle, or {0} when it handles every type.
    antumbra_light unsupported_light() const;
    const char* light_name(antumbra_light light) const;
    // The lights of the [batch] test: supported_lights() and, of the types the technique
    // handles, more lights of the same scene (a second directional light; two spots and
    // two point lights with ranges whose reaches overlap each other's and the first
    // light's), so a plugin that batches by light type resolves several lights of one
    // type together (the per-pixel light list of the shadow-map techniques), and one that
    // does not is driven by the library's per-light loop. The other tests use one light
    // per type.
    std::vector<antumbra_light> batch_lights() const;

    // A valid frame for the scene's camera with the given stencil grant.
    antumbra_frame_desc frame(uint32_t stencil_mask = 0x0F) const;

    // Re-draws the G-buffer (depth, normals; stencil 0) so a test starts from known content.
    void redraw_gbuffer() const;
    // Fills the output texture with `value` everywhere (inside and outside the viewport).
    void fill_output(float value) const;
    std::vector<float> read_output() const;

    // GL errors: the host's debug callback records errors; drained() also reads glGetError.
    std::vector<std::string> drain_gl_errors() const;

    // Every index of the GL state.
    antumbra::gl::StateSnapshot snapshot() const;

private:
    Fixture();
    static void GLAD_API_PTR on_debug(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                                      const GLchar* message, const void* user);

    antumbra::host::EglContext egl_{true};
    std::unique_ptr<antumbra::host::Library> library_;
    antumbra_plugin* plugin_ = nullptr;
    antumbra_technique_info info_{};
    antumbra::host::Scene scene_;
    std::unique_ptr<antumbra::host::RegisteredScene> registered_;
    std::unique_ptr<antumbra::host::SceneRenderer> renderer_;
    std::unique_ptr<antumbra::host::GBuffer> gbuffer_;
    antumbra::host::Camera camera_;
    int viewport_[4] = {5, 3, 96, 64};
    std::vector<antumbra_light_type> light_types_;  // parallel to registered_->lights()
    std::vector<std::string> light_names_;          // likewise
    size_t one_per_type_ = 0;  // lights [0, one_per_type_) are one per type; the rest batch_lights()'s
    mutable std::vector<std::string> gl_errors_;
};

// An owned technique of the plugin under test.
struct Technique {
    Technique();
    ~Technique();
    Technique(const Technique&) = delete;
    Technique& operator=(const Technique&) = delete;
    antumbra_technique* get() const { return t; }
    antumbra_technique* t = nullptr;
};

// Sets a deliberately unusual host state: bindings of every kind, blending, stencil,
// culling, scissor, odd viewport and depth range, clip control, polygon offset, pixel
// store, a bound pack buffer. Undo with the snapshot taken before.
struct HostState {
    explicit HostState(const GladGLContext& gl);
    ~HostState();
    void apply() const;
    const GladGLContext& gl;
    GLuint fbo = 0, color = 0, program = 0, vao = 0, buffer = 0, tex2d = 0, cube = 0, array = 0, sampler = 0;
};

// "ANTUMBRA_ERROR_OUT_OF_RANGE (3)".
std::string status_text(antumbra_status s);

}  // namespace conformance
