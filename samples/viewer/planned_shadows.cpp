#include "planned_shadows.hpp"

#include "technique_set.hpp"

#include <imgui.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace viewer {

namespace {

const char* action_name(antumbra_plan_action a) {
    switch (a) {
    case ANTUMBRA_PLAN_RUN: return "run";
    case ANTUMBRA_PLAN_REUSE: return "reuse";
    default: return "skip";
    }
}

// "resolution=1024" for a planned parameter: the id's name from the plugin's declarations.
std::string param_text(const antumbra_plugin* plugin, uint32_t id, double value) {
    antumbra_technique_info info{};
    info.struct_size = sizeof info;
    if (antumbra_plugin_get_info(plugin, &info) == ANTUMBRA_OK)
        for (uint32_t i = 0; i < info.param_count; ++i) {
            antumbra_param_info p{};
            p.struct_size = sizeof p;
            if (antumbra_plugin_get_param_info(plugin, i, &p) != ANTUMBRA_OK || p.id != id) continue;
            char text[160];
            if (p.type == ANTUMBRA_PARAM_ENUM && value >= 0 && value < double(p.enum_count))
                std::snprintf(text, sizeof text, "%s=%s", p.name, p.enum_labels[size_t(value)]);
            else
                std::snprintf(text, sizeof text, "%s=%g", p.name, value);
            return text;
        }
    return "param " + std::to_string(id) + "=" + std::to_string(value);
}

}  // namespace

PlannedShadows::PlannedShadows(antumbra_context* context) : context_(context) {
    policy_.struct_size = sizeof policy_;
    policy_.kind = ANTUMBRA_POLICY_EXACT;
    antumbra_planner_desc desc{};
    desc.struct_size = sizeof desc;  // calibration: $ANTUMBRA_CALIBRATION, else the defaults
    if (antumbra_planner_create(context, &desc, &planner_) != ANTUMBRA_OK) {
        error_ = std::string("planner: ") + antumbra_get_error_message(context);
        planner_ = nullptr;
    }
}

PlannedShadows::~PlannedShadows() { antumbra_planner_destroy(planner_); }

void PlannedShadows::set_policy(const std::string& text) {
    const size_t colon = text.find(':');
    const std::string kind = text.substr(0, colon);
    const std::string value = colon == std::string::npos ? "" : text.substr(colon + 1);
    char* end = nullptr;
    const double v = value.empty() ? 0.0 : std::strtod(value.c_str(), &end);
    if (!value.empty() && (*end != '\0' || !(v > 0.0)))
        throw std::runtime_error("--at plan: '" + value + "' is not a positive number");
    antumbra_plan_policy p = policy_;
    p.max_misclassified = p.max_mae = p.budget_ms = 0.0;
    if (kind == "exact") {
        p.kind = ANTUMBRA_POLICY_EXACT;
    } else if (kind == "max_error") {
        p.kind = ANTUMBRA_POLICY_MAX_ERROR;
        p.max_misclassified = v;  // 0: the planner's default
    } else if (kind == "budget_ms") {
        p.kind = ANTUMBRA_POLICY_BUDGET_MS;
        p.budget_ms = value.empty() ? 4.0 : v;
    } else {
        throw std::runtime_error("--at plan: unknown policy '" + kind + "' (exact, max_error[:FRACTION], budget_ms[:MS])");
    }
    policy_ = p;
}

std::string PlannedShadows::policy_text() const {
    char text[64];
    switch (policy_.kind) {
    case ANTUMBRA_POLICY_MAX_ERROR:
        std::snprintf(text, sizeof text, "max_error %g", policy_.max_misclassified > 0 ? policy_.max_misclassified : 0.001);
        return text;
    case ANTUMBRA_POLICY_BUDGET_MS: std::snprintf(text, sizeof text, "budget_ms %g", policy_.budget_ms); return text;
    default: return "exact";
    }
}

bool PlannedShadows::render(antumbra_scene* scene, const std::vector<ViewerLight>& lights,
                            const antumbra_frame_desc& frame, LightMasks& masks, bool measure, TechniqueCost& cost) {
    rows_.clear();
    if (!planner_) return false;
    std::vector<antumbra_light> handles;
    std::vector<size_t> index_of;
    for (size_t i = 0; i < lights.size(); ++i) {
        masks.mark(i, false);
        if (!lights[i].enabled) continue;
        handles.push_back(lights[i].handle);
        index_of.push_back(i);
    }
    if (handles.empty()) return true;
    // Lights no loaded technique handles make antumbra_plan fail (UNSUPPORTED): the message
    // names the type, and the panel shows it.
    if (antumbra_plan(planner_, scene, handles.data(), uint32_t(handles.size()), &frame, &policy_) != ANTUMBRA_OK) {
        error_ = std::string("plan: ") + antumbra_get_error_message(context_);
        for (size_t i : index_of) masks.fill_lit(i);
        return false;
    }
    std::vector<uint32_t> outputs;
    for (size_t i : index_of) outputs.push_back(masks.mask(i));
    if (antumbra_plan_execute(planner_, scene, &frame, outputs.data(), measure ? ANTUMBRA_STATS_GPU_TIME : 0) !=
        ANTUMBRA_OK) {
        error_ = std::string("plan execute: ") + antumbra_get_error_message(context_);
        for (size_t i : index_of) masks.fill_lit(i);
        return false;
    }
    error_.clear();
    const uint32_t count = antumbra_plan_entry_count(planner_);
    for (uint32_t e = 0; e < count && e < index_of.size(); ++e) {
        Row row;
        row.light_index = index_of[e];
        row.type = lights[index_of[e]].desc.type;
        row.entry.struct_size = sizeof row.entry;
        if (antumbra_plan_get_entry(planner_, e, &row.entry) != ANTUMBRA_OK) continue;
        antumbra_technique_info info{};
        info.struct_size = sizeof info;
        if (row.entry.plugin && antumbra_plugin_get_info(row.entry.plugin, &info) == ANTUMBRA_OK) row.technique = info.name;
        masks.mark(row.light_index, row.entry.executed != 0);
        ++cost.calls;
        cost.gpu_ms += row.entry.gpu_ms;
        cost.passes += row.entry.pass_count;
        rows_.push_back(std::move(row));
    }
    return true;
}

std::string PlannedShadows::describe(const Row& r, bool with_measured) const {
    const antumbra_plan_entry& e = r.entry;
    std::string text = std::string(action_name(e.action)) + " " + (r.technique.empty() ? "-" : r.technique);
    if (e.action == ANTUMBRA_PLAN_SKIP) text += std::string(" (") + antumbra_skip_reason_name(e.skip_reason) + ")";
    if (e.hard_by_penumbra) {
        char b[64];
        std::snprintf(b, sizeof b, " (hard: penumbra <= %.2f px)", e.penumbra_pixels);
        text += b;
    }
    for (uint32_t k = 0; k < e.param_count && k < ANTUMBRA_PLAN_MAX_PARAMS; ++k)
        text += " " + param_text(e.plugin, e.param_ids[k], e.param_values[k]);
    char b[96];
    std::snprintf(b, sizeof b, " predicted %.3f ms", e.predicted_ms);
    text += b;
    if (with_measured) {
        std::snprintf(b, sizeof b, ", %u passes%s", e.pass_count, e.cached ? ", cached" : "");
        text += b;
    }
    return text;
}

void PlannedShadows::print_when_changed() {
    std::string lines;
    for (const Row& r : rows_)
        lines += "plan: light " + std::to_string(r.light_index) + " (" + light_type_label(r.type) +
                 "): " + describe(r, true) + "\n";
    if (!error_.empty()) lines = "plan: error: " + error_ + "\n";
    if (lines == printed_) return;
    printed_ = lines;
    std::printf("plan: policy %s\n%s", policy_text().c_str(), lines.c_str());
    std::fflush(stdout);
}

void PlannedShadows::panel(const std::vector<ViewerLight>& lights) {
    if (!planner_) {
        ImGui::TextColored(ImVec4(1, 0.45f, 0.35f, 1), "%s", error_.c_str());
        return;
    }
    int kind = int(policy_.kind);
    ImGui::RadioButton("exact", &kind, ANTUMBRA_POLICY_EXACT);
    ImGui::SameLine();
    ImGui::RadioButton("max error", &kind, ANTUMBRA_POLICY_MAX_ERROR);
    ImGui::SameLine();
    ImGui::RadioButton("budget", &kind, ANTUMBRA_POLICY_BUDGET_MS);
    if (kind != int(policy_.kind)) {
        policy_.kind = antumbra_plan_policy_kind(kind);
        if (kind == ANTUMBRA_POLICY_BUDGET_MS && !(policy_.budget_ms > 0.0)) policy_.budget_ms = 4.0;
    }
    if (policy_.kind == ANTUMBRA_POLICY_MAX_ERROR) {
        float percent = float(100.0 * (policy_.max_misclassified > 0 ? policy_.max_misclassified : 0.001));
        if (ImGui::SliderFloat("misclassified %", &percent, 0.001f, 5.0f, "%.3f", ImGuiSliderFlags_Logarithmic))
            policy_.max_misclassified = double(percent) / 100.0;
        float mae = float(policy_.max_mae > 0 ? policy_.max_mae : 0.01);
        if (ImGui::SliderFloat("MAE (soft)", &mae, 0.0005f, 0.1f, "%.4f", ImGuiSliderFlags_Logarithmic))
            policy_.max_mae = double(mae);
    } else if (policy_.kind == ANTUMBRA_POLICY_BUDGET_MS) {
        float ms = float(policy_.budget_ms);
        if (ImGui::SliderFloat("ms per frame", &ms, 0.05f, 100.0f, "%.2f", ImGuiSliderFlags_Logarithmic))
            policy_.budget_ms = double(ms);
    }
    bool culling = (policy_.flags & ANTUMBRA_PLAN_NO_CULLING) == 0;
    if (ImGui::Checkbox("skip lights that cannot shadow what is seen", &culling))
        policy_.flags = culling ? policy_.flags & ~uint32_t(ANTUMBRA_PLAN_NO_CULLING) : policy_.flags | ANTUMBRA_PLAN_NO_CULLING;
    if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.45f, 0.35f, 1), "%s", error_.c_str());
    if (rows_.empty()) {
        ImGui::TextDisabled(lights.empty() ? "no light to plan" : "no enabled light");
        return;
    }
    for (const Row& r : rows_) {
        const antumbra_plan_entry& e = r.entry;
        const ImVec4 colour = e.action == ANTUMBRA_PLAN_SKIP    ? ImVec4(0.6f, 0.6f, 0.65f, 1)
                              : e.action == ANTUMBRA_PLAN_REUSE ? ImVec4(0.55f, 0.85f, 0.55f, 1)
                                                                : ImVec4(1, 0.9f, 0.6f, 1);
        ImGui::TextColored(colour, "light %zu (%s): %s %s", r.light_index, light_type_label(r.type),
                           action_name(e.action), r.technique.empty() ? "-" : r.technique.c_str());
        ImGui::Indent();
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        ImGui::TextWrapped("%s", describe(r, true).c_str());
        if (e.gpu_ms > 0.0) ImGui::Text("measured %.3f ms", e.gpu_ms);
        ImGui::PopStyleColor();
        ImGui::Unindent();
    }
}

}  // namespace viewer
