// The planner object behind antumbra_planner (planner.h): its model, the current plan with
// the reasons in words, and the technique instances it runs the plan with.
#pragma once

#include "core/depth_bounds.hpp"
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
    // Every planned value that differs from the plugin's default, by id: what execute sets
    // and the reuse key holds. The public entry can show only ANTUMBRA_PLAN_MAX_PARAMS.
    std::vector<std::pair<uint32_t, double>> settings;
    uint64_t reuse_key = 0;                                  // what the cached result depends on
    uint32_t light_type = 0;
    bool target_met = true;
    double penumbra_screen = -1.0;  // penumbra_screen_fraction (plan_penumbra.hpp); -1 punctual
    // Skipped because its reach meets no tile of the host's depth (depth_bounds.hpp): the
    // library's render-path culling (frustum only) would not skip it, so execute forces it.
    bool hidden_by_depth = false;
};

// Everything antumbra_plan reads, compared field by field (no hash, so no collision can
// return a stale plan): equal inputs give the same plan, so a still frame returns it.
struct PlanInputs {
    const antumbra_scene* scene = nullptr;
    uint64_t scene_uid = 0;                                  // a new scene at a freed address differs
    uint64_t geometry_generation = 0;                        // instances and meshes
    std::vector<std::pair<uint32_t, uint64_t>> lights;       // (id, generation), in plan order
    double view[16] = {}, projection[16] = {};
    int32_t viewport[4] = {};
    uint32_t depth_range = 0;
    antumbra_plan_policy policy{};
    std::vector<const antumbra_plugin*> plugins;             // the candidates' source
    uint64_t executed_epoch = 0;                             // what REUSE is decided against
    bool operator==(const PlanInputs& o) const;
};

}  // namespace antumbra::core::plan

struct antumbra_planner {
    antumbra_context* context = nullptr;
    antumbra::core::DepthBounds depth_bounds;  // its GL objects go with the planner
    // The current plan's depth-buffer bounds (unbounded without ANTUMBRA_PLAN_DEPTH_BOUNDS),
    // handed to its renders at execute.
    antumbra::core::VisibleDepth visible_depth;
    antumbra::core::plan::Model model;
    antumbra_plan_policy policy{};
    antumbra_scene* scene = nullptr;     // the scene of the current plan
    bool planned = false;
    // Memoisation: the inputs of the current plan, and how many plans were made (a plan
    // returned memoised is not counted); both are in the report.
    antumbra::core::plan::PlanInputs planned_inputs;
    uint64_t plans_made = 0;
    bool memoised = false;
    // Bumped whenever execute changes what a light's last execute was (executed_keys), the
    // one planner state a plan depends on besides its inputs.
    uint64_t executed_epoch = 0;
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
