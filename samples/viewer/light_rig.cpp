#include "light_rig.hpp"

#include <imgui.h>

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>

namespace viewer {

namespace host = antumbra::host;

namespace {

glm::dvec3 vec(const double v[3]) { return {v[0], v[1], v[2]}; }
void store(double out[3], const glm::dvec3& v) {
    out[0] = v.x;
    out[1] = v.y;
    out[2] = v.z;
}
bool has_position(antumbra_light_type t) { return t != ANTUMBRA_LIGHT_DIRECTIONAL; }
bool has_direction(antumbra_light_type t) {
    return t == ANTUMBRA_LIGHT_DIRECTIONAL || t == ANTUMBRA_LIGHT_SPOT || t == ANTUMBRA_LIGHT_AREA_RECT ||
           t == ANTUMBRA_LIGHT_AREA_DISC;
}

}  // namespace

LightRig::LightRig(antumbra_context* context, antumbra_scene* scene, const host::Bounds& bounds)
    : context_(context), scene_(scene), bounds_(bounds) {}

antumbra_light_desc LightRig::placed(antumbra_light_type type) const {
    switch (type) {
    case ANTUMBRA_LIGHT_DIRECTIONAL: return host::directional_light_for(bounds_);
    case ANTUMBRA_LIGHT_SPOT: return host::spot_light_for(bounds_);
    case ANTUMBRA_LIGHT_POINT: return host::point_light_for(bounds_);
    default: return host::area_light_for(bounds_, type);
    }
}

bool LightRig::add(const antumbra_light_desc& desc) {
    if (lights_.size() >= kMaxLights) {
        message_ = "at most " + std::to_string(kMaxLights) + " lights (one mask texture each in the shading pass)";
        return false;
    }
    ViewerLight l;
    l.desc = desc;
    // Later lights start dimmer, so one light's shadow still shows under the others.
    l.intensity = lights_.empty() ? 1.0f : 0.5f;
    if (antumbra_light_create(scene_, &desc, &l.handle) != ANTUMBRA_OK) {
        message_ = std::string("light refused: ") + antumbra_get_error_message(context_);
        return false;
    }
    lights_.push_back(l);
    selected_ = int(lights_.size() - 1);
    message_.clear();
    ++revision_;
    return true;
}

void LightRig::remove(size_t index) {
    if (index >= lights_.size()) return;
    antumbra_light_destroy(scene_, lights_[index].handle);
    lights_.erase(lights_.begin() + std::ptrdiff_t(index));
    selected_ = std::clamp(selected_, 0, std::max(0, int(lights_.size()) - 1));
    ++revision_;
}

bool LightRig::update(size_t index, const antumbra_light_desc& desc) {
    if (index >= lights_.size()) return false;
    if (antumbra_light_update(scene_, lights_[index].handle, &desc) != ANTUMBRA_OK) {
        message_ = std::string("light refused: ") + antumbra_get_error_message(context_);
        return false;
    }
    lights_[index].desc = desc;
    message_.clear();
    ++revision_;
    return true;
}

bool LightRig::light_editor(ViewerLight& light, antumbra_light_desc& d) {
    bool changed = false;
    int type = int(d.type);
    if (ImGui::BeginCombo("type", light_type_label(d.type))) {
        for (int t = ANTUMBRA_LIGHT_DIRECTIONAL; t < int(ANTUMBRA_LIGHT_TYPE_COUNT); ++t)
            if (ImGui::Selectable(light_type_label(antumbra_light_type(t)), t == type) && t != type) {
                // Keep where the light is; take the new type's shape from its placed default.
                antumbra_light_desc n = placed(antumbra_light_type(t));
                if (has_position(d.type) && has_position(n.type)) store(n.position, vec(d.position));
                n.flags = d.flags;
                d = n;
                changed = true;
            }
        ImGui::EndCombo();
    }
    if (has_position(d.type)) {
        float p[3] = {float(d.position[0]), float(d.position[1]), float(d.position[2])};
        if (ImGui::DragFloat3("position", p, float(bounds_.radius()) * 0.005f)) {
            store(d.position, glm::dvec3(p[0], p[1], p[2]));
            changed = true;
        }
    }
    if (has_direction(d.type)) {
        float v[3] = {float(d.direction[0]), float(d.direction[1]), float(d.direction[2])};
        if (ImGui::DragFloat3("direction", v, 0.01f) && glm::length(glm::vec3(v[0], v[1], v[2])) > 1e-4f) {
            store(d.direction, glm::normalize(glm::dvec3(v[0], v[1], v[2])));
            changed = true;
        }
    }
    if (d.type == ANTUMBRA_LIGHT_SPOT) {
        float deg = float(d.spot_angle * 180.0 / M_PI);
        if (ImGui::SliderFloat("cone half-angle", &deg, 1.0f, 89.0f, "%.1f deg")) {
            d.spot_angle = double(deg) * M_PI / 180.0;
            changed = true;
        }
    }
    const float size_speed = float(bounds_.radius()) * 0.005f;
    if (d.type == ANTUMBRA_LIGHT_AREA_RECT) {
        float s[2] = {float(d.size[0]), float(d.size[1])};
        if (ImGui::DragFloat2("width, height", s, size_speed, 1e-4f, 1e4f)) {
            d.size[0] = std::max(1e-4, double(s[0]));
            d.size[1] = std::max(1e-4, double(s[1]));
            changed = true;
        }
    } else if (d.type == ANTUMBRA_LIGHT_AREA_DISC || d.type == ANTUMBRA_LIGHT_AREA_SPHERE) {
        float r = float(d.size[0]);
        if (ImGui::DragFloat("radius", &r, size_speed, 1e-4f, 1e4f)) {
            d.size[0] = std::max(1e-4, double(r));
            changed = true;
        }
    }
    if (has_position(d.type)) {
        float range = float(d.range);
        if (ImGui::DragFloat("range (0 = unlimited)", &range, size_speed, 0.0f, 1e6f)) {
            d.range = std::max(0.0, double(range));
            changed = true;
        }
    }
    bool casts = (d.flags & ANTUMBRA_LIGHT_NO_SHADOWS) == 0;
    if (ImGui::Checkbox("casts shadows", &casts)) {
        d.flags = casts ? d.flags & ~uint32_t(ANTUMBRA_LIGHT_NO_SHADOWS) : d.flags | ANTUMBRA_LIGHT_NO_SHADOWS;
        changed = true;
    }
    ImGui::SameLine();
    ImGui::Checkbox("on", &light.enabled);
    ImGui::ColorEdit3("colour", glm::value_ptr(light.color), ImGuiColorEditFlags_NoInputs);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7);
    ImGui::SliderFloat("intensity", &light.intensity, 0.0f, 4.0f);
    return changed;
}

void LightRig::panel(const TechniqueEntry* shadowing) {
    for (size_t i = 0; i < lights_.size(); ++i) {
        const ViewerLight& l = lights_[i];
        const std::string reason = shadowing && !shadowing->ambient_occlusion() && !(l.desc.flags & ANTUMBRA_LIGHT_NO_SHADOWS)
                                       ? shadowing->unsupported_reason(l.desc.type)
                                       : "";
        const std::string label = std::to_string(i) + ": " + light_type_label(l.desc.type) +
                                  (l.enabled ? "" : " (off)") + (reason.empty() ? "" : " (unshadowed)");
        if (!reason.empty()) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        if (ImGui::Selectable(label.c_str(), selected_ == int(i))) selected_ = int(i);
        if (!reason.empty()) {
            ImGui::PopStyleColor();
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", reason.c_str());
        }
    }
    if (ImGui::BeginCombo("##add", "add a light", ImGuiComboFlags_None)) {
        for (int t = ANTUMBRA_LIGHT_DIRECTIONAL; t < int(ANTUMBRA_LIGHT_TYPE_COUNT); ++t)
            if (ImGui::Selectable(light_type_label(antumbra_light_type(t)))) add(placed(antumbra_light_type(t)));
        ImGui::EndCombo();
    }
    if (!lights_.empty()) {
        ImGui::SameLine();
        if (ImGui::Button("remove")) remove(size_t(selected_));
    }
    if (selected_ >= 0 && size_t(selected_) < lights_.size()) {
        ImGui::PushID(selected_);
        ViewerLight& l = lights_[size_t(selected_)];
        antumbra_light_desc d = l.desc;
        if (light_editor(l, d)) update(size_t(selected_), d);
        ImGui::PopID();
    }
    if (!message_.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.35f, 1.0f), "%s", message_.c_str());
}

bool LightRig::handles(const host::Camera& camera, const ImVec2& origin, float pixels_per_unit) {
    const glm::dmat4 clip_from_world = camera.projection * camera.view;
    const glm::dmat4 world_from_clip = glm::inverse(clip_from_world);
    const double scale = pixels_per_unit > 0 ? pixels_per_unit : 1.0f;
    const glm::dvec3 centre = bounds_.center();
    const double reach = bounds_.radius();
    // Where each handle is in the world: a light's position (or, for a directional light, a
    // point up-light of the scene centre), and a point along its direction.
    auto handle_point = [&](const antumbra_light_desc& d, int kind) -> glm::dvec3 {
        const glm::dvec3 dir = vec(d.direction);
        if (d.type == ANTUMBRA_LIGHT_DIRECTIONAL) return kind == 0 ? centre - dir * (0.6 * reach) : centre;
        return kind == 0 ? vec(d.position) : vec(d.position) + dir * (0.35 * reach);
    };
    auto to_screen = [&](const glm::dvec3& w, double* ndc_z) -> ImVec2 {
        const glm::dvec4 c = clip_from_world * glm::dvec4(w, 1.0);
        if (c.w <= 1e-9) return ImVec2(-1e9f, -1e9f);
        if (ndc_z) *ndc_z = c.z / c.w;
        const double x = (c.x / c.w * 0.5 + 0.5) * camera.width / scale;
        const double y = (0.5 - c.y / c.w * 0.5) * camera.height / scale;
        return ImVec2(origin.x + float(x), origin.y + float(y));
    };
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    ImGuiIO& io = ImGui::GetIO();
    const float radius = 7.0f;
    int hover_light = -1, hover_kind = 0;
    double hover_z = 0.0;
    spots_.clear();
    // A handle outside the view is pinned to its edge (drawn hollow) so it can still be
    // grabbed: dragging it brings the light into view at its own depth.
    const ImVec2 lo(origin.x + radius + 2, origin.y + radius + 2);
    const ImVec2 hi(origin.x + float(camera.width / scale) - radius - 2, origin.y + float(camera.height / scale) - radius - 2);
    auto pin = [&](ImVec2 v, bool& outside) {
        const ImVec2 c(std::clamp(v.x, lo.x, std::max(lo.x, hi.x)), std::clamp(v.y, lo.y, std::max(lo.y, hi.y)));
        outside = c.x != v.x || c.y != v.y;
        return c;
    };
    for (size_t i = 0; i < lights_.size(); ++i) {
        const antumbra_light_desc& d = lights_[i].desc;
        double z0 = 0.0;
        const ImVec2 raw = to_screen(handle_point(d, 0), &z0);
        if (raw.x < -1e8f) continue;  // behind the camera
        bool outside = false;
        const ImVec2 p = pin(raw, outside);
        const ImU32 colour = ImGui::ColorConvertFloat4ToU32(
            ImVec4(lights_[i].color.r, lights_[i].color.g, lights_[i].color.b, lights_[i].enabled ? 1.0f : 0.35f));
        if (has_direction(d.type)) {
            double z1 = 0.0;
            const ImVec2 q_raw = to_screen(handle_point(d, 1), &z1);
            if (q_raw.x > -1e8f) {
                bool q_outside = false;
                const ImVec2 q = pin(q_raw, q_outside);
                draw->AddLine(p, q, IM_COL32(255, 220, 120, 200), 1.5f);
                spots_.push_back({int(i), 1, q.x, q.y});
                draw->AddCircle(q, radius * 0.7f, IM_COL32(255, 220, 120, 230), 12, 2.0f);
                if (std::hypot(io.MousePos.x - q.x, io.MousePos.y - q.y) < radius)
                    hover_light = int(i), hover_kind = 1, hover_z = z1;
            }
        }
        spots_.push_back({int(i), 0, p.x, p.y});
        if (outside)
            draw->AddCircle(p, radius, colour, 16, 3.0f);
        else
            draw->AddCircleFilled(p, radius, colour, 16);
        draw->AddCircle(p, radius + 1.5f, int(i) == selected_ ? IM_COL32(255, 255, 255, 255) : IM_COL32(0, 0, 0, 200), 16,
                        2.0f);
        const std::string label = std::to_string(i) + (outside ? " (off view)" : "");
        const float text_w = ImGui::CalcTextSize(label.c_str()).x;
        const float text_x = p.x + radius + 3 + text_w > hi.x + radius ? p.x - radius - 3 - text_w : p.x + radius + 3;
        draw->AddText(ImVec2(text_x, p.y - radius), IM_COL32(255, 255, 255, 230), label.c_str());
        if (std::hypot(io.MousePos.x - p.x, io.MousePos.y - p.y) < radius + 2) hover_light = int(i), hover_kind = 0, hover_z = z0;
    }
    if (drag_light_ < 0 && hover_light >= 0 && !io.WantCaptureMouse && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        drag_light_ = hover_light;
        drag_kind_ = hover_kind;
        drag_ndc_z_ = hover_z;
        selected_ = hover_light;
    }
    if (drag_light_ >= 0 && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) drag_light_ = -1;
    if (drag_light_ >= 0 && size_t(drag_light_) < lights_.size()) {
        // The mouse moves the handle in the plane parallel to the screen at its depth.
        const double x = (double(io.MousePos.x - origin.x) * scale / camera.width) * 2.0 - 1.0;
        const double y = 1.0 - (double(io.MousePos.y - origin.y) * scale / camera.height) * 2.0;
        const glm::dvec4 w = world_from_clip * glm::dvec4(x, y, drag_ndc_z_, 1.0);
        if (std::abs(w.w) > 1e-12) {
            const glm::dvec3 p = glm::dvec3(w) / w.w;
            antumbra_light_desc d = lights_[size_t(drag_light_)].desc;
            if (d.type == ANTUMBRA_LIGHT_DIRECTIONAL) {
                if (drag_kind_ == 0 && glm::length(centre - p) > 1e-9) store(d.direction, glm::normalize(centre - p));
            } else if (drag_kind_ == 0) {
                store(d.position, p);
            } else if (glm::length(p - vec(d.position)) > 1e-9) {
                store(d.direction, glm::normalize(p - vec(d.position)));
            }
            update(size_t(drag_light_), d);
        }
    }
    return drag_light_ >= 0;
}

}  // namespace viewer
