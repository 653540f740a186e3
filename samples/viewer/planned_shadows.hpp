// The planner as the viewer's shadow source: each frame, antumbra_plan over the rig's
// enabled lights with the policy chosen in the panel, then antumbra_plan_execute into the
// same per-light masks a single technique writes, so the shading does not change. The
// panel's "Plan" section shows every decision (run, reuse or skip, why, which technique
// with which parameters, predicted and measured cost); scripted runs print it whenever a
// decision changes, so a test can read what the planner chose.
#pragma once

#include "light_masks.hpp"
#include "light_rig.hpp"

#include <antumbra/planner.h>

#include <string>
#include <vector>

namespace viewer {

class PlannedShadows {
public:
    // A planner over the plugins loaded in `context`; its model is $ANTUMBRA_CALIBRATION's
    // file when set, else the documented defaults (planner.h). [no-gl]
    explicit PlannedShadows(antumbra_context* context);
    ~PlannedShadows();
    PlannedShadows(const PlannedShadows&) = delete;
    PlannedShadows& operator=(const PlannedShadows&) = delete;

    bool available() const { return planner_ != nullptr; }

    // Plans the frame for the enabled lights and runs the plan into masks (light i's mask
    // is masks.mask(i)). With `measure`, per-entry GPU time is queried. False with
    // error() set when planning or running failed (the masks then read lit). [gl]
    bool render(antumbra_scene* scene, const std::vector<ViewerLight>& lights, const antumbra_frame_desc& frame,
                LightMasks& masks, bool measure, TechniqueCost& cost);

    // `--at N:plan=exact|max_error|budget_ms[:VALUE]`: the policy, and for max_error the
    // misclassified fraction (the MAE target takes the planner's default), for budget_ms
    // the budget. Throws std::runtime_error on a bad text.
    void set_policy(const std::string& text);
    // A short text of the policy ("exact", "max_error 0.001", "budget_ms 2").
    std::string policy_text() const;

    // The panel: policy widgets and one row per planned light. [gl-free ImGui calls]
    void panel(const std::vector<ViewerLight>& lights);

    // One line per entry, "plan: light I (TYPE): ACTION TECHNIQUE ...", when the decisions
    // differ from the last printed ones (the scripted runs' record of what was chosen).
    void print_when_changed();

    const std::string& error() const { return error_; }

private:
    struct Row {
        size_t light_index = 0;          // into the rig's lights
        antumbra_light_type type = ANTUMBRA_LIGHT_NONE;
        antumbra_plan_entry entry{};
        std::string technique;           // the chosen plugin's name
    };
    std::string describe(const Row& row, bool with_measured) const;

    antumbra_context* context_ = nullptr;
    antumbra_planner* planner_ = nullptr;
    antumbra_plan_policy policy_{};
    std::vector<Row> rows_;
    std::string error_;
    std::string printed_;
};

}  // namespace viewer
