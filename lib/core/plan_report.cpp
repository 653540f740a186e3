// The plan report: every decision of the current plan, in JSON (antumbra_plan_report).
#include "core/planner_state.hpp"

#include <nlohmann/json.hpp>

namespace antumbra::core::plan {

namespace {

const char* action_name(antumbra_plan_action a) {
    switch (a) {
    case ANTUMBRA_PLAN_SKIP: return "skip";
    case ANTUMBRA_PLAN_RUN: return "run";
    case ANTUMBRA_PLAN_REUSE: return "reuse";
    default: return "unknown";
    }
}

const char* policy_name(antumbra_plan_policy_kind k) {
    switch (k) {
    case ANTUMBRA_POLICY_EXACT: return "exact";
    case ANTUMBRA_POLICY_MAX_ERROR: return "max_error";
    case ANTUMBRA_POLICY_BUDGET_MS: return "budget_ms";
    default: return "unknown";
    }
}

}  // namespace

std::string report_json(const antumbra_planner& planner) {
    nlohmann::json j;
    j["model"] = planner.model.source;
    j["unshadowed_ms"] = planner.model.unshadowed_ms;
    // Whether antumbra_plan returned the previous plan because nothing it reads changed.
    j["memoised"] = planner.memoised;
    j["plans_made"] = planner.plans_made;
    const antumbra_plan_policy& p = planner.policy;
    j["policy"] = {{"kind", policy_name(p.kind)},
                   {"max_misclassified", p.max_misclassified > 0 ? p.max_misclassified : 0.001},
                   {"max_mae", p.max_mae > 0 ? p.max_mae : 0.01},
                   {"budget_ms", p.budget_ms},
                   {"ambient_occlusion", (p.flags & ANTUMBRA_PLAN_AMBIENT_OCCLUSION) != 0},
                   {"culling", (p.flags & ANTUMBRA_PLAN_NO_CULLING) == 0},
                   {"reuse", (p.flags & ANTUMBRA_PLAN_NO_REUSE) == 0}};
    double predicted = 0.0;
    uint32_t skipped = 0, reused = 0;
    j["lights"] = nlohmann::json::array();
    for (const PlannedEntry& pe : planner.plan) {
        const antumbra_plan_entry& e = pe.entry;
        nlohmann::json l;
        l["light"] = e.light.id;
        l["type"] = light_type_key(pe.light_type);
        l["action"] = action_name(e.action);
        if (e.action == ANTUMBRA_PLAN_SKIP) l["skip_reason"] = antumbra_skip_reason_name(e.skip_reason);
        l["technique"] = e.plugin ? e.plugin->api.name : "";
        nlohmann::json params = nlohmann::json::object();
        for (const auto& [name, value] : pe.params) params[name] = value;
        l["params"] = params;
        l["why"] = pe.why;
        l["target_met"] = pe.target_met;
        l["predicted_ms"] = e.predicted_ms;
        l["predicted_error"] = e.predicted_error;
        if (e.penumbra_pixels >= 0.0) l["penumbra_pixels"] = e.penumbra_pixels;
        if (pe.penumbra_screen >= 0.0) l["penumbra_screen"] = pe.penumbra_screen;
        l["hard_by_penumbra"] = e.hard_by_penumbra != 0;
        l["executed"] = e.executed != 0;
        if (e.executed) {
            l["cached"] = e.cached != 0;
            l["passes"] = e.pass_count;
            l["gpu_ms"] = e.gpu_ms;
        }
        predicted += e.predicted_ms;
        skipped += e.action == ANTUMBRA_PLAN_SKIP;
        reused += e.action == ANTUMBRA_PLAN_REUSE;
        j["lights"].push_back(l);
    }
    j["predicted_ms"] = predicted;
    j["skipped"] = skipped;
    j["reused"] = reused;
    return j.dump(2);
}

}  // namespace antumbra::core::plan
