// Loading glTF 2.0 (.glb or .gltf) into a host Scene with tinygltf: triangle primitives,
// the node hierarchy in double precision, and KHR_lights_punctual lights.
#pragma once

#include "host/scene.hpp"

#include <string>

namespace antumbra::host {

// Adds the file's default scene (or scene 0) to `scene`. Normals are computed where the
// file has none (smooth, see compute_normals). Throws std::runtime_error naming the file
// and the problem when it cannot be read.
void load_gltf(const std::string& path, Scene& scene);

}  // namespace antumbra::host
