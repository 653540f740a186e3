// The light frustum of a 2D map for a call's light: fitted to what the camera sees for a
// directional light, the cone for a spot. Shared by every technique with a 2D map.
#pragma once

#include "shadow/light_space.hpp"
#include "shadow/shadow_scene.hpp"

#include <antumbra/plugin.h>

namespace antumbra::shadow {

// call.light is directional or spot; `min_near_ratio` bounds a spot's near plane (the
// depth format's precision, depth_format_info(format).min_near_ratio). `previous`: this
// light's last fit, which a directional light keeps while it still serves (fit_directional).
LightSpace fit_map_light(const antumbra_call& call, const ShadowScene& scene, const MapLayout& layout,
                         double min_near_ratio, const LightSpace* previous = nullptr);

}  // namespace antumbra::shadow
