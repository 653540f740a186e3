// Moved to lib/plugin/frame_math.hpp (the screen frame and the plugin-owned targets are not
// shadow-map code). These names stay for the plugins that still spell them shadow::
// (arealight, pcss, hybrid, ssao, lib/volumes, edited on other branches now); new code
// includes "plugin/frame_math.hpp". Remove once every user says plugin::.
#pragma once

#include "plugin/frame_math.hpp"

namespace antumbra::shadow {

using plugin::is_orthographic;
using plugin::is_reversed_depth;
using plugin::set_uniform;
using plugin::to_dmat4;

}  // namespace antumbra::shadow
