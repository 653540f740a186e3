// antumbra-bench --plan-check: the planner's promise checked against the ray-traced
// reference. On every scene of the bench (the built-in scene or the --scene files, and the
// many_lights city) and every view, the MAX_ERROR plan is made and executed, and each
// light's mask is measured: a hard light's misclassified fraction must be within the
// policy's max_misclassified, an area light's MAE within its max_mae. One record per scene,
// view and light. The exit status is 1 when a light the planner predicted within its target
// measures over it (MISS: the model is wrong for this scene). A light over its target for
// which the planner predicted that no known configuration is within it (it then takes the
// most accurate, as planner.h says) is listed as UNMET and does not fail the check.
#pragma once

#include "options.hpp"

#include "host/antumbra_bridge.hpp"
#include "host/egl_context.hpp"
#include "host/scene.hpp"

#include <vector>

namespace bench {

// `scenes` carry their lights.
int run_plan_check(const Options& o, antumbra::host::Library& lib, const antumbra::host::EglContext& egl,
                   const std::vector<antumbra::host::Scene>& scenes);

}  // namespace bench
