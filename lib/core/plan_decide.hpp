// The planner's choices (planner.h states the rules): the candidate configurations for a
// light type, and the one a policy picks for each light.
#pragma once

#include "core/internal.hpp"
#include "core/plan_model.hpp"

#include <antumbra/planner.h>

#include <string>
#include <vector>

namespace antumbra::core::plan {

struct Candidate {
    antumbra_plugin* plugin = nullptr;
    ModelEntry entry;
    double cost_ms = 0.0;     // added frame time
    double cached_ms = 0.0;   // added frame time with its result cached
    double error = 1.0;       // in the light type's metric; 1 (worst) when unknown
    bool exact = false;       // the plugin declares ANTUMBRA_TECHNIQUE_EXACT
    // Declares nothing to tune and no exactness: a lit-everything control like `none`. It
    // writes 1 even beyond the light's reach and draws no shadow, so it is never the
    // "cheapest" technique while another handles the light, however well its (measured)
    // error is known.
    bool control = false;
    // The defaults moved along a sample count (plan_model.hpp default_entries): chosen by a
    // policy on its predicted error, never as the "cheapest" hard shadow or reach-only call.
    bool extrapolated = false;
};

// Whether a light type is judged by misclassified pixels (hard) or by MAE (soft, AO).
bool hard_metric(uint32_t light_type);

// Every loaded plugin's configurations for `light_type`: its calibrated entries, or its
// default entries (default_entries: the declared defaults, and along a sample count) when
// it has none. Entries of one configuration measured on lights of
// different penumbra widths (penumbra_screen) are one candidate: for a soft light of
// `penumbra_screen` (>= 0) its error is soft_error_at of their points; -1 for hard lights.
std::vector<Candidate> candidates_for(const antumbra_context& ctx, const Model& model, uint32_t light_type,
                                      double penumbra_screen);

// A soft configuration's MAE on a light whose penumbrae cover a fraction p of the view,
// from where it was measured: (coverage, MAE per unit of coverage of the worst view) points,
// each standing for the error coverage x density at its coverage. Between the measured
// coverages the error is interpolated on log-log axes (a power law: over sizes 0.3-3 of the
// bench's area lights it grows like coverage^0.4-0.6, not in proportion), over an envelope
// made non-decreasing in coverage; beyond the widest it grows in proportion (the density no
// smaller than measured there); below the narrowest it is the narrowest's (what does not
// shrink with the penumbra, bias and edges, is not known to shrink below it). The worst
// view's density, not the mean: the plan check showed a mean carried over from the built-in
// scene's views predicting the city's rect panel within its target when it was not.
double soft_error_at(const std::vector<std::pair<double, double>>& points, double p);

struct Choice {
    size_t candidate = 0;
    bool target_met = true;
    std::string why;
};

// One light's choice under EXACT or MAX_ERROR (or the cheapest, for hard_by_penumbra).
Choice choose(const std::vector<Candidate>& c, const antumbra_plan_policy& policy, uint32_t light_type,
              bool hard_by_penumbra);

// BUDGET_MS over all lights at once: the cheapest for each, then upgrades by error gained
// per millisecond while the sum fits. `reuse[i]`: light i's cost is its cached cost.
std::vector<Choice> choose_within_budget(const std::vector<std::vector<Candidate>>& per_light,
                                         const std::vector<bool>& reuse, double budget_ms);

// The smallest cost among a light's candidates that are no control, preferring those with a
// known error (for SKIP entries' technique, whose reach-only call must write the reach
// mask, and for hard-by-penumbra lights, which need a shadow); a control only when nothing
// else handles the light.
size_t cheapest(const std::vector<Candidate>& c);

}  // namespace antumbra::core::plan
