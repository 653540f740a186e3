// The scene the reference traces: the same meshes, instances and flags a host registers
// with antumbra_mesh_create / antumbra_instance_create, as plain C++ values.
#ifndef ANTUMBRA_REFERENCE_SCENE_HPP
#define ANTUMBRA_REFERENCE_SCENE_HPP

#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>

#include <antumbra/antumbra.h>

namespace antumbra::reference {

// A triangle list. positions holds x, y, z per vertex; indices holds three vertex indices
// per triangle, or is empty for a non-indexed mesh (positions.size() / 9 triangles), as
// antumbra_mesh_desc allows. Triangle i is the i-th triple, which is what gl_PrimitiveID
// reports when an instance is drawn with one glDrawElements of the whole index list.
struct Mesh {
    std::vector<float> positions;
    std::vector<uint32_t> indices;
};

// One placed mesh. flags are ANTUMBRA_INSTANCE_*: NO_CAST instances are seen by the camera
// but transparent to shadow rays; HIDDEN instances are ignored entirely; NO_RECEIVE is
// advisory in the ABI and changes nothing here.
struct Instance {
    uint32_t mesh = 0;
    glm::dmat4 model{1.0};  // object to world
    uint32_t flags = 0;
};

// Instance i of `instances` is what the images call instance index i.
struct Scene {
    std::vector<Mesh> meshes;
    std::vector<Instance> instances;
};

// A column-major double[16] as the ABI passes matrices; all zeros means identity, the
// ABI's default for antumbra_instance_desc.model.
glm::dmat4 matrix_from_abi(const double column_major[16]);

}  // namespace antumbra::reference

#endif
