// Moved to lib/plugin/render_target.hpp (the screen frame and the plugin-owned targets are not
// shadow-map code). These names stay for the plugins that still spell them shadow::
// (arealight, pcss, hybrid, ssao, lib/volumes, edited on other branches now); new code
// includes "plugin/render_target.hpp". Remove once every user says plugin::.
#pragma once

#include "plugin/render_target.hpp"

namespace antumbra::shadow {

using plugin::RenderTarget;

}  // namespace antumbra::shadow
