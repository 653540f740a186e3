#include "param_widgets.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace viewer {

namespace {

bool set_value(TechniqueEntry& t, antumbra_context* context, const antumbra_param_info& p, double value) {
    if (antumbra_technique_set_param(t.handle, p.id, value) != ANTUMBRA_OK) {
        t.last_error = std::string(p.name) + ": " + antumbra_get_error_message(context);
        return false;
    }
    t.last_error.clear();
    return true;
}

void tooltip(const antumbra_param_info& p) {
    if (!ImGui::IsItemHovered()) return;
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 24.0f);
    ImGui::TextUnformatted(p.description && *p.description ? p.description : p.name);
    ImGui::TextDisabled("range %g .. %g, default %g%s", p.min_value, p.max_value, p.default_value,
                        (p.flags & ANTUMBRA_PARAM_NEEDS_RECREATE) ? "; a change rebuilds GL resources" : "");
    ImGui::TextDisabled("right-click: reset to default");
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
}

// Right-click on the widget resets it.
bool reset_menu(TechniqueEntry& t, antumbra_context* context, const antumbra_param_info& p) {
    bool changed = false;
    if (ImGui::BeginPopupContextItem()) {
        if (ImGui::MenuItem("reset to default")) changed = set_value(t, context, p, p.default_value);
        ImGui::EndPopup();
    }
    return changed;
}

bool one_widget(TechniqueEntry& t, antumbra_context* context, const antumbra_param_info& p) {
    const double current = t.param_value(p.id);
    const bool log_scale = (p.flags & ANTUMBRA_PARAM_LOG_SCALE) != 0;
    const ImGuiSliderFlags slider_flags = ImGuiSliderFlags_AlwaysClamp | (log_scale ? ImGuiSliderFlags_Logarithmic : 0);
    bool changed = false;
    switch (p.type) {
    case ANTUMBRA_PARAM_BOOL: {
        bool v = current != 0.0;
        if (ImGui::Checkbox(p.name, &v)) changed = set_value(t, context, p, v ? 1.0 : 0.0);
        break;
    }
    case ANTUMBRA_PARAM_ENUM: {
        const int v = int(current);
        const char* preview = v >= 0 && uint32_t(v) < p.enum_count ? p.enum_labels[v] : "?";
        if (ImGui::BeginCombo(p.name, preview)) {
            for (uint32_t i = 0; i < p.enum_count; ++i) {
                if (ImGui::Selectable(p.enum_labels[i], int(i) == v)) changed = set_value(t, context, p, double(i));
                if (int(i) == v) ImGui::SetItemDefaultFocus();
            }
            ImGui::EndCombo();
        }
        break;
    }
    case ANTUMBRA_PARAM_INT: {
        // ImGui's int slider is 32-bit: clamp a description's wider range to what it can show.
        const int lo = int(std::max(p.min_value, -2147483647.0));
        const int hi = int(std::min(p.max_value, 2147483647.0));
        int v = int(current);
        if (ImGui::SliderInt(p.name, &v, lo, hi, "%d", slider_flags)) changed = set_value(t, context, p, double(v));
        break;
    }
    default: {
        double v = current;
        if (ImGui::SliderScalar(p.name, ImGuiDataType_Double, &v, &p.min_value, &p.max_value, "%.4g", slider_flags))
            changed = set_value(t, context, p, v);
        break;
    }
    }
    tooltip(p);
    return reset_menu(t, context, p) || changed;
}

}  // namespace

bool parameter_widgets(TechniqueEntry& t, antumbra_context* context) {
    bool changed = false;
    ImGui::PushID(t.info.name);
    for (const antumbra_param_info& p : t.params) {
        ImGui::PushID(int(p.id));
        changed = one_widget(t, context, p) || changed;
        ImGui::PopID();
    }
    if (t.params.empty()) ImGui::TextDisabled("no parameters");
    ImGui::PopID();
    return changed;
}

}  // namespace viewer
