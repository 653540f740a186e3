// The scenes the accuracy tests (and the cost measurements in docs/shadowmap.md) use: the
// default scene, the project's models on a ground plane, a Cornell box with a model in
// it, models scattered around a point light.
#pragma once

#include "host/scene.hpp"

#include <string>

namespace shadowtest {

// A model from assets/models standing on a ground plane (host::stand_on_ground, as
// antumbra-bench --ground does), with a directional light (light 0) and a spot light
// (light 1) placed from its bounds.
antumbra::host::Scene model_on_ground(const std::string& asset, const std::string& name);
// Spot (the cow) standing in the Cornell box, a point light under the ceiling (light 0).
antumbra::host::Scene cornell_box_with_model();
// Models scattered on a ground plane around a point light at their height (light 0).
antumbra::host::Scene scattered_models();

}  // namespace shadowtest
