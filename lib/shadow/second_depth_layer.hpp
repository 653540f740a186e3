// Moved to lib/plugin/second_depth_layer.hpp (the screen frame and the plugin-owned targets are not
// shadow-map code). These names stay for the plugins that still spell them shadow::
// (arealight, pcss, hybrid, ssao, lib/volumes, edited on other branches now); new code
// includes "plugin/second_depth_layer.hpp". Remove once every user says plugin::.
#pragma once

#include "plugin/second_depth_layer.hpp"

namespace antumbra::shadow {

using plugin::SecondDepthLayer;

}  // namespace antumbra::shadow
