#include "shadow/caster_geometry.hpp"

namespace antumbra::shadow {

bool casts_shadow(const antumbra_scene_data& scene, const antumbra_instance_data& instance) {
    if (instance.flags & (ANTUMBRA_INSTANCE_NO_CAST | ANTUMBRA_INSTANCE_HIDDEN)) return false;
    return instance.mesh_index < scene.mesh_count && scene.meshes[instance.mesh_index].triangle_count > 0;
}

}  // namespace antumbra::shadow
