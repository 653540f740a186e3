// The planner object behind antumbra_planner (planner.h): its model, the current plan with
// the reasons in words, and the technique instances it runs the plan with.
#pragma once

#include "core/internal.hpp"
#include "core/plan_model.hpp"

#include <antumbra/planner.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace antumbra::core::plan {

struct PlannedEntry {
    antumbra_plan_entry entry{};
    std::string why;                                         // the decision in words
    std::vector<std::pair<std::string, double>> params;      // by name, as planned
    uint64_t reuse_key = 0;                                  // what the cached result depends on
    uint32_t light_type = 0;
    bool target_met = true;
};

}  // namespace antumbra::core::plan

struct antumbra_planner {
    antumbra_context* context = nullptr;
    antumbra::core::plan::Model model;
    antumbra_plan_policy policy{};
    antumbra_scene* scene = nullptr;     // the scene of the current plan
    bool planned = false;
    std::vector<antumbra::core::plan::PlannedEntry> plan;
    // One technique per (light id, plugin): each light keeps its own cached result.
    std::map<std::pair<uint32_t, antumbra_plugin*>, antumbra_technique*> techniques;
    std::map<uint32_t, uint64_t> executed_keys;  // light id -> reuse key at its last execute
    // (light id, output texture) -> what that output was last written with (KEEP_OUTPUTS)
    std::map<std::pair<uint32_t, uint32_t>, uint64_t> output_keys;
    uint64_t kept_generation = 0;                // geometry at the last execute (for AO)
    std::string report;
};

namespace antumbra::core::plan {

// The JSON plan report (antumbra_plan_report).
std::string report_json(const antumbra_planner& planner);

}  // namespace antumbra::core::plan
