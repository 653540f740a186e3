// One ImGui widget per technique parameter, generated from its description alone: a
// checkbox for bool, a combo of the enum labels, a slider over [min, max] (logarithmic
// where the plugin flags LOG_SCALE), the description as tooltip.
#pragma once

#include "technique_set.hpp"

namespace viewer {

// Draws every parameter of `technique`; returns true when one changed. A value the
// library refuses stays unchanged and its message is kept in technique.last_error.
bool parameter_widgets(TechniqueEntry& technique, antumbra_context* context);

}  // namespace viewer
