#include "param_widgets.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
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
    const WidgetChoice w = widget_for(p);
    const ImGuiSliderFlags slider_flags = ImGuiSliderFlags_AlwaysClamp | (w.logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
    bool changed = false;
    switch (w.kind) {
    case WidgetChoice::checkbox: {
        bool v = current != 0.0;
        if (ImGui::Checkbox(p.name, &v)) changed = set_value(t, context, p, v ? 1.0 : 0.0);
        break;
    }
    case WidgetChoice::combo: {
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
    case WidgetChoice::slider_int: {
        int v = int(current);
        if (ImGui::SliderInt(p.name, &v, int(w.min), int(w.max), "%d", slider_flags))
            changed = set_value(t, context, p, double(v));
        break;
    }
    case WidgetChoice::slider_float: {
        double v = current;
        if (ImGui::SliderScalar(p.name, ImGuiDataType_Double, &v, &w.min, &w.max, "%.4g", slider_flags))
            changed = set_value(t, context, p, v);
        break;
    }
    }
    tooltip(p);
    return reset_menu(t, context, p) || changed;
}

}  // namespace

WidgetChoice widget_for(const antumbra_param_info& p) {
    WidgetChoice w;
    w.min = p.min_value;
    w.max = p.max_value;
    switch (p.type) {
    case ANTUMBRA_PARAM_BOOL: w.kind = WidgetChoice::checkbox; break;
    case ANTUMBRA_PARAM_ENUM: w.kind = WidgetChoice::combo; break;
    case ANTUMBRA_PARAM_INT:
        w.kind = WidgetChoice::slider_int;
        // ImGui's int slider is 32-bit: a wider declared range is clamped to what it can show.
        w.min = std::max(p.min_value, -2147483647.0);
        w.max = std::min(p.max_value, 2147483647.0);
        break;
    default: w.kind = WidgetChoice::slider_float; break;
    }
    w.logarithmic = (w.kind == WidgetChoice::slider_int || w.kind == WidgetChoice::slider_float) &&
                    (p.flags & ANTUMBRA_PARAM_LOG_SCALE) != 0;
    return w;
}

std::string WidgetChoice::describe() const {
    static const char* const names[] = {"checkbox", "combo", "slider_int", "slider_float"};
    char range[96] = "";
    if (kind == slider_int || kind == slider_float) std::snprintf(range, sizeof range, " %.9g..%.9g", min, max);
    return std::string(names[kind]) + range + (logarithmic ? " log" : "");
}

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
