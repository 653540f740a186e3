// The viewer's shading: every light of the rig in one pass from the G-buffer, each light's
// direct term multiplied by its visibility mask, the ambient term by the ambient-occlusion
// mask; metallic-roughness (GGX) or Blinn-Phong. With a wipe, pixels left of the wipe line
// read the left technique's masks and pixels right of it the right technique's. Then the
// composition into the window: gamma, the accuracy overlay, the wipe line.
#pragma once

#include "light_masks.hpp"
#include "light_rig.hpp"

#include "host/camera.hpp"
#include "host/gbuffer.hpp"

#include "gl/objects.hpp"

namespace viewer {

enum class ShadingModel { metallic_roughness = 0, blinn_phong = 1 };

struct ShadingInputs {
    const antumbra::host::GBuffer* gbuffer = nullptr;
    GLuint material = 0;                     // RG8 metallic, roughness
    const antumbra::host::Camera* camera = nullptr;
    const std::vector<ViewerLight>* lights = nullptr;
    const LightMasks* left = nullptr;
    const LightMasks* right = nullptr;       // null: no wipe
    int wipe_x = 0;                          // pixels x < wipe_x read `left`
    GLuint ambient_left = 0, ambient_right = 0;  // AO masks, 0 = none
    ShadingModel model = ShadingModel::metallic_roughness;
    float ambient = 0.18f;
};

class Lighting {
public:
    explicit Lighting(const GladGLContext& gl);

    // Shades into color() (RGBA16F, the G-buffer's size). Leaves the GL state as the
    // viewer keeps it (no framebuffer, program or textures bound).
    void shade(const ShadingInputs& in);
    GLuint color() const { return color_.get(); }

    // Draws color() into the bound draw framebuffer at `viewport` (x, y, w, h: the view's
    // rectangle in the window), with `overlay` (RGBA8 of the same size, 0 = none) blended
    // at `opacity` over the left technique's side (the whole view without a wipe), a line
    // at wipe_x (< 0 = none), and radiance mapped by 1 - exp(-exposure * c) so that
    // several lights do not clip to white.
    void compose(const int viewport[4], GLuint overlay, float opacity, int wipe_x, float exposure) const;

private:
    const GladGLContext& gl_;
    antumbra::gl::Program shade_, compose_;
    antumbra::gl::VertexArray empty_vao_;
    antumbra::gl::Framebuffer fbo_;
    antumbra::gl::Texture color_;
    int width_ = 0, height_ = 0;
};

}  // namespace viewer
