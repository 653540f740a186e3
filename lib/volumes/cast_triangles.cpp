#include "volumes/cast_triangles.hpp"

#include <algorithm>
#include <set>
#include <vector>

namespace antumbra::volumes {

const CastTriangles::List& CastTriangles::get(const GladGLContext& context, uint64_t scene_uid,
                                              const antumbra_mesh_data& mesh, bool* built) {
    if (built) *built = false;
    const auto key = std::make_pair(scene_uid, mesh.id);
    auto found = lists_.find(key);
    if (found != lists_.end()) return found->second;

    std::vector<uint8_t> listed(mesh.triangle_count, 0);
    for (uint32_t i = 0; i < mesh.edge_face_count; ++i) listed[mesh.edge_faces[i] >> 1] = 1;
    std::vector<uint32_t> ids;
    ids.reserve(mesh.triangle_count - mesh.degenerate_triangle_count);
    for (uint32_t t = 0; t < mesh.triangle_count; ++t)
        if (listed[t]) ids.push_back(t);

    List list;
    list.count = static_cast<uint32_t>(ids.size());
    list.bytes = std::max<uint64_t>(ids.size(), 1) * 4;
    list.triangles = gl::make_buffer(context);
    context.NamedBufferStorage(list.triangles.get(), GLsizeiptr(list.bytes), ids.empty() ? nullptr : ids.data(), 0);
    if (built) *built = true;
    return lists_.emplace(key, std::move(list)).first->second;
}

void CastTriangles::forget_missing(uint64_t scene_uid, const antumbra_scene_data& scene) {
    std::set<uint32_t> present;
    for (uint32_t m = 0; m < scene.mesh_count; ++m) present.insert(scene.meshes[m].id);
    for (auto it = lists_.begin(); it != lists_.end();) {
        if (it->first.first == scene_uid && !present.count(it->first.second))
            it = lists_.erase(it);
        else
            ++it;
    }
}

uint64_t CastTriangles::gpu_bytes() const {
    uint64_t total = 0;
    for (const auto& entry : lists_) total += entry.second.bytes;
    return total;
}

}  // namespace antumbra::volumes
