// Which casters a light's map depends on: those in the light's reach. A per-light cache
// keyed on this signature re-makes a light's map when an instance enters, leaves or moves
// inside its reach, and keeps it when instances move elsewhere.
#pragma once

#include "shadow/light_space.hpp"

#include <antumbra/plugin.h>

#include <cstdint>

namespace antumbra::shadow {

// A 64-bit signature of every casting instance that is not outside the fitted light's
// side planes (and, for a spot light with a range, nearer than the range): instance id,
// mesh, mesh positions generation and model matrix. The reach is judged conservatively
// (a box touching it counts), so an instance that may cast into the map always counts.
uint64_t casters_in_reach(const antumbra_scene_data& scene, const antumbra_plugin_light& light,
                          const LightSpace& fitted);

}  // namespace antumbra::shadow
