// Moved to lib/plugin/screen_frame.hpp (the screen frame and the plugin-owned targets are not
// shadow-map code). These names stay for the plugins that still spell them shadow::
// (arealight, pcss, hybrid, ssao, lib/volumes, edited on other branches now); new code
// includes "plugin/screen_frame.hpp". Remove once every user says plugin::.
#pragma once

#include "plugin/screen_frame.hpp"

namespace antumbra::shadow {

using plugin::kGlslScreenFrame;
using plugin::kUnitSceneDepth;
using plugin::kUnitSceneNormals;
using plugin::ScreenFrame;

}  // namespace antumbra::shadow
