// One ImGui widget per technique parameter, generated from its description alone: a
// checkbox for bool, a combo of the enum labels, a slider over [min, max] (logarithmic
// where the plugin flags LOG_SCALE), the description as tooltip.
#pragma once

#include "technique_set.hpp"

#include <string>

namespace viewer {

// The widget a description calls for: what parameter_widgets draws and --print-widgets
// prints (so tests can hold it against the plugin's declarations read another way).
struct WidgetChoice {
    enum Kind { checkbox, combo, slider_int, slider_float } kind = slider_float;
    bool logarithmic = false;
    double min = 0.0, max = 1.0;
    std::string describe() const;  // "slider_int 128..8192 log"
};
WidgetChoice widget_for(const antumbra_param_info& param);

// Draws every parameter of `technique`; returns true when one changed. A value the
// library refuses stays unchanged and its message is kept in technique.last_error.
bool parameter_widgets(TechniqueEntry& technique, antumbra_context* context);

}  // namespace viewer
