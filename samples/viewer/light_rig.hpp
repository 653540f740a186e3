// The lights a person places: every type the ABI has, registered with antumbra as they
// change, edited in the panel and dragged in the view (position handles, and aim handles
// for the direction of directional, spot, rect and disc lights).
#pragma once

#include "technique_set.hpp"

#include "host/camera.hpp"
#include "host/scene.hpp"

#include <glm/glm.hpp>

#include <string>
#include <vector>

struct ImVec2;

namespace viewer {

struct ViewerLight {
    antumbra_light_desc desc{};
    antumbra_light handle{};
    glm::vec3 color{1.0f};   // the viewer's shading only; antumbra needs no colour
    float intensity = 1.0f;
    bool enabled = true;
};

class LightRig {
public:
    // Lights are shaded in one pass with one mask texture each (lighting.hpp).
    static constexpr size_t kMaxLights = 8;

    LightRig(antumbra_context* context, antumbra_scene* scene, const antumbra::host::Bounds& bounds);

    std::vector<ViewerLight>& lights() { return lights_; }
    const std::vector<ViewerLight>& lights() const { return lights_; }
    // Registers a light; false (and message()) when antumbra refuses it or kMaxLights is reached.
    bool add(const antumbra_light_desc& desc);
    void remove(size_t index);
    // Replaces a light's description; a refused one leaves it as it was.
    bool update(size_t index, const antumbra_light_desc& desc);
    // A light of `type` placed from the scene bounds so its shadows fall in view.
    antumbra_light_desc placed(antumbra_light_type type) const;
    int selected() const { return selected_; }
    const std::string& message() const { return message_; }
    // Bumped whenever a light changes (the accuracy overlay goes stale).
    uint64_t revision() const { return revision_; }

    // The Lights panel; `shadowing` greys the lights it cannot shadow, with the reason.
    void panel(const TechniqueEntry* shadowing);
    // Draws the handles of every light over the view and lets the left mouse drag them.
    // view_origin: the view's top-left in ImGui coordinates; pixels_per_unit: framebuffer
    // pixels per ImGui unit (high-DPI). Returns true while a handle is held.
    bool handles(const antumbra::host::Camera& camera, const ImVec2& view_origin, float pixels_per_unit);

    // Where handles() drew each handle, in ImGui coordinates (scripted tests aim the mouse
    // with these): light index, 0 = position / 1 = aim, x, y.
    struct HandleSpot {
        int light = 0, kind = 0;
        float x = 0.0f, y = 0.0f;
    };
    const std::vector<HandleSpot>& handle_spots() const { return spots_; }

private:
    bool light_editor(ViewerLight& light, antumbra_light_desc& desc);

    antumbra_context* context_;
    antumbra_scene* scene_;
    antumbra::host::Bounds bounds_;
    std::vector<ViewerLight> lights_;
    int selected_ = 0;
    std::string message_;
    uint64_t revision_ = 0;
    // The handle being dragged: light index, 0 = position, 1 = aim; and its NDC depth.
    int drag_light_ = -1, drag_kind_ = 0;
    double drag_ndc_z_ = 0.0;
    std::vector<HandleSpot> spots_;
};

}  // namespace viewer
