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
// per unit of penumbra coverage (penumbra_screen_fraction). Re-derived in session 5 (the
// silhouette-traced coverage, the current techniques) the way a calibration is: the worst
// view of the shipped fractional techniques at their default parameters on the built-in
// bench scene's rect and sphere lights (a quarter of the scene's radius, 160x96, two views):
// pcss 0.133 on the rect, arealight 0.141 on the sphere (docs/planner.md). It stands at
// the rect light's mean coverage, 0.216 (0.233 front, 0.199 side), so the default MAE there
// is 0.03; below it the error is not known to shrink, beyond it it grows in proportion.
constexpr double kDefaultMaePerCoverage = 0.14;
constexpr double kDefaultPenumbraScreen = 0.216;

// The entry a technique gets without calibration, from its declared flags (the numbers
// are docs/planner.md's "defaults" table).
ModelEntry default_entry(const antumbra_plugin_api& api, uint32_t light_type);

// "directional", "spot", "point", "rect", "disc", "sphere", "ao" <-> ANTUMBRA_LIGHT_*.
bool light_type_from_name(const std::string& name, uint32_t& type);
const char* light_type_key(uint32_t type);

}  // namespace antumbra::core::plan
