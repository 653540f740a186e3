// The built-in default scene (so `make demo` needs no argument) and the asset folder.
#pragma once

#include "host/scene.hpp"

#include <string>

namespace antumbra::host {

// The folder of the project's test models: $ANTUMBRA_ASSET_DIR, else the source tree's
// assets/models (compiled in), else the installed share/antumbra/models.
std::string asset_dir();
// asset_dir() + "/" + relative; throws std::runtime_error naming the path when missing.
std::string asset_path(const std::string& relative);

// A ground plane with Spot (the cow) and a tilted torus standing on it, and one
// directional light: two closed models, their shadows on the ground and on each other.
Scene default_scene();

}  // namespace antumbra::host
