// The planner's cost and accuracy model: what each technique configuration costs (frame
// time over the unshadowed frame's) and how wrong it is, per light type. Read from a
// calibration file antumbra-bench measured on the user's machine (docs/planner.md has the
// format), or derived from what a plugin declares when it has no calibrated entry.
#pragma once

#include <antumbra/plugin.h>

#include <cstdint>
#include <string>
#include <vector>

namespace antumbra::core::plan {

struct ParamSetting {
    std::string name;
    double value = 0.0;
};

struct ModelEntry {
    std::string technique;            // the plugin's name
    uint32_t light_type = 0;          // ANTUMBRA_LIGHT_*; ANTUMBRA_LIGHT_NONE for AO
    std::vector<ParamSetting> params; // the others at their defaults
    double cost_ratio = 1.0;          // frame time / unshadowed frame time
    double cached_ratio = -1.0;       // the same with the technique's result cached; -1 unknown
    double misclassified = -1.0;      // fraction of compared pixels; -1 unknown
    double mae = -1.0;                // mean absolute error; -1 unknown
    // Area lights: the penumbra_screen_fraction of the light it was measured on (the mean
    // over the run's views); -1 unknown. Soft errors are predicted from it (plan_decide).
    double penumbra_screen = -1.0;
    double mae_per_coverage = -1.0;   // the worst view's MAE / penumbra_screen; -1: mae / penumbra_screen
    bool calibrated = false;          // false: a default from the declared flags
    // A default entry moved along a parameter flagged ANTUMBRA_PARAM_SAMPLE_COUNT: its numbers
    // are the documented scaling's, not a measurement's nor the plugin's own defaults.
    bool extrapolated = false;
};

struct Model {
    std::string source = "defaults";  // the calibration file's path, or "defaults"
    double unshadowed_ms = 1.0;       // the unshadowed frame the ratios are relative to
    std::vector<ModelEntry> entries;
};

// Reads a calibration file; returns "" or what is wrong with it ("techniques[3].cost_ratio
// is missing"). `not_found` is set when the file cannot be opened.
std::string load_calibration(const std::string& path, Model& out, bool& not_found);

// The defaults' soft error of a fractional technique on an area light, as a density: MAE
// per unit of penumbra coverage (penumbra_screen_fraction). Re-derived in session 6 (the
// coverage as a union over the screen, the regenerated calibration) the way a calibration
// is: the worst view of the shipped fractional techniques at their default parameters on
// the built-in bench scene's rect and sphere lights (size 1, 160x96, two views): pcss 0.221
// on the sphere, arealight 0.220 on the sphere, pcss 0.186 and arealight 0.116 on the rect
// (docs/planner.md). It stands at the rect light's mean coverage, 0.171 (0.204 front, 0.137
// side), so the default MAE there is 0.0375; below it the error is not known to shrink,
// beyond it it grows in proportion.
constexpr double kDefaultMaePerCoverage = 0.22;
constexpr double kDefaultPenumbraScreen = 0.171;

// The defaults along a sample count (a parameter the plugin flags ANTUMBRA_PARAM_SAMPLE_COUNT),
// for a value v against the declared default d: above d the error times (v / d)^-0.044,
// never below 0.91 of the default's, and the added cost (cost_ratio - 1) times v / d; below
// d the error times (d / v)^0.66 and the added cost times (v / d)^0.8. Derived in session 6
// from this machine's calibration (arealight's samples 1-256 against its default 16 on the
// bench's rect and sphere lights at sizes 0.3, 1 and 3; the worst view's MAE per unit of
// coverage, log-log; docs/planner.md), each the least favourable case: the gain of the
// first step up is the smallest seen (0.941 at 64, the narrow rect, whose error is in its
// edges, not its sampling), the floor the smallest gain at 256 (0.913, the same light), the
// loss below the steepest (6.2x at 1 sample, the wide rect); the costs as measured (4.0x
// and 16.3x above, 0.11x at 1 and 0.36x at 4: a fixed part does not shrink).
constexpr double kMoreSamplesErrorExponent = 0.044;
constexpr double kMoreSamplesErrorFloor = 0.91;
constexpr double kFewerSamplesErrorExponent = 0.66;
constexpr double kSampleCountCostExponent = 1.0;
constexpr double kFewerSamplesCostExponent = 0.8;

// The entry a technique gets without calibration, from its declared flags (the numbers
// are docs/planner.md's "defaults" table).
ModelEntry default_entry(const antumbra_plugin_api& api, uint32_t light_type);

// What a technique without calibration offers: default_entry, and for each parameter it
// flags ANTUMBRA_PARAM_SAMPLE_COUNT that entry at each other value the plugin declares
// (its sweep values, its minimum and maximum) scaled as above, the other parameters at
// their defaults. `extrapolated` is set on the scaled ones.
std::vector<ModelEntry> default_entries(const antumbra_plugin_api& api, uint32_t light_type);

// "directional", "spot", "point", "rect", "disc", "sphere", "ao" <-> ANTUMBRA_LIGHT_*.
bool light_type_from_name(const std::string& name, uint32_t& type);
const char* light_type_key(uint32_t type);

}  // namespace antumbra::core::plan
