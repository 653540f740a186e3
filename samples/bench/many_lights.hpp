// antumbra-bench --scenario many_lights: the planner against the naive plan on a city of
// the shipped models under 32 point and spot lights, a sun and two area lights, with some
// instances moving and the camera flying a fixed path (docs/planner.md).
#pragma once

#include "options.hpp"

#include "host/antumbra_bridge.hpp"
#include "host/egl_context.hpp"
#include "host/scene.hpp"

namespace bench {

// The scenario's city with its lights, as the path's first frame has it.
antumbra::host::Scene many_lights_city();

int run_many_lights(const Options& o, antumbra::host::Library& lib, const antumbra::host::EglContext& egl);

}  // namespace bench
