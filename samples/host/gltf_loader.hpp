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

// The same from bytes in memory (a .glb when they start with "glTF", else glTF JSON), with
// no file access: external buffer URIs fail. `name` stands for the file in messages.
// For the fuzz target (tests/fuzz) and hosts that read files themselves.
void load_gltf_memory(const unsigned char* data, size_t size, const std::string& name, Scene& scene);

}  // namespace antumbra::host
