// What a shadow pass draws: the casting instances, with lib/plugin's SceneGeometry.
#pragma once

#include "plugin/scene_geometry.hpp"

#include <antumbra/plugin.h>

namespace antumbra::shadow {

using CasterGeometry = plugin::SceneGeometry;

// True for instances a shadow pass draws: casting, and with triangles.
bool casts_shadow(const antumbra_scene_data& scene, const antumbra_instance_data& instance);

}  // namespace antumbra::shadow
