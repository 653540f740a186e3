#include "reference/embree_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace antumbra::reference {
namespace {

constexpr uint32_t kKnownInstanceFlags =
    ANTUMBRA_INSTANCE_NO_CAST | ANTUMBRA_INSTANCE_NO_RECEIVE | ANTUMBRA_INSTANCE_HIDDEN;

[[noreturn]] void refuse(const std::string& why) { throw std::invalid_argument("reference scene: " + why); }

bool all_finite(const glm::dmat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

std::vector<uint32_t> checked_indices(const Mesh& mesh, size_t mesh_index) {
    const std::string which = "mesh " + std::to_string(mesh_index) + ": ";
    if (mesh.positions.size() % 3 != 0) refuse(which + "positions is not a multiple of 3 floats");
    for (float p : mesh.positions)
        if (!std::isfinite(p)) refuse(which + "a position is NaN or Inf");
    const size_t vertex_count = mesh.positions.size() / 3;
    if (vertex_count > std::numeric_limits<uint32_t>::max()) refuse(which + "too many vertices");
    if (mesh.indices.empty()) {
        if (vertex_count % 3 != 0) refuse(which + "a non-indexed mesh needs a multiple of 3 vertices");
        std::vector<uint32_t> implicit(vertex_count);
        std::iota(implicit.begin(), implicit.end(), 0u);
        return implicit;
    }
    if (mesh.indices.size() % 3 != 0) refuse(which + "indices is not a multiple of 3");
    for (uint32_t index : mesh.indices)
        if (index >= vertex_count) refuse(which + "index " + std::to_string(index) + " >= vertex count");
    return mesh.indices;
}

void report_embree_error(void* user, RTCError code, const char* message) {
    auto* first_error = static_cast<std::string*>(user);
    if (first_error->empty())
        *first_error = "Embree error " + std::to_string(int(code)) + ": " + (message ? message : "");
}

}  // namespace

EmbreeScene::EmbreeScene(const Scene& scene) {
    mesh_indices_.reserve(scene.meshes.size());
    for (size_t m = 0; m < scene.meshes.size(); ++m) mesh_indices_.push_back(checked_indices(scene.meshes[m], m));

    glm::dvec3 low(std::numeric_limits<double>::infinity());
    glm::dvec3 high(-std::numeric_limits<double>::infinity());
    instances_.resize(scene.instances.size());
    for (size_t i = 0; i < scene.instances.size(); ++i) {
        const Instance& instance = scene.instances[i];
        const std::string which = "instance " + std::to_string(i) + ": ";
        if (instance.mesh >= scene.meshes.size()) refuse(which + "mesh " + std::to_string(instance.mesh) + " does not exist");
        if (instance.flags & ~kKnownInstanceFlags) refuse(which + "unknown bits in flags");
        if (!all_finite(instance.model)) refuse(which + "the model matrix has NaN or Inf");
        if (instance.flags & ANTUMBRA_INSTANCE_HIDDEN) continue;
        const std::vector<float>& positions = scene.meshes[instance.mesh].positions;
        FlatInstance& flat = instances_[i];
        flat.indices = &mesh_indices_[instance.mesh];
        flat.world_vertices.resize(positions.size() / 3);
        for (size_t v = 0; v < flat.world_vertices.size(); ++v) {
            const glm::dvec4 p = instance.model * glm::dvec4(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2], 1.0);
            if (!(p.w != 0.0)) refuse(which + "the model matrix sends a vertex to infinity");
            flat.world_vertices[v] = glm::dvec3(p) / p.w;
        }
        if (flat.indices->empty()) continue;
        for (const glm::dvec3& p : flat.world_vertices) {
            low = glm::min(low, p);
            high = glm::max(high, p);
        }
    }
    if (low.x <= high.x) {
        origin_ = 0.5 * (low + high);
        const glm::dvec3 size = high - low;
        extent_ = std::max({size.x, size.y, size.z});
        if (!(extent_ > 0.0)) extent_ = std::max(1.0, std::max({std::fabs(low.x), std::fabs(low.y), std::fabs(low.z)}));
    }

    std::string first_error;
    device_ = rtcNewDevice(nullptr);
    if (!device_) throw std::runtime_error("reference scene: rtcNewDevice failed");
    rtcSetDeviceErrorFunction(device_, report_embree_error, &first_error);
    try {
        scene_ = rtcNewScene(device_);
        // A reference is worth the slower, exact-arithmetic path and the better tree.
        rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
        rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
        for (size_t i = 0; i < scene.instances.size(); ++i) {
            const FlatInstance& flat = instances_[i];
            if (!flat.indices || flat.indices->empty()) continue;
            RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
            auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
                geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), flat.world_vertices.size()));
            auto* indices = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
                geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), flat.indices->size() / 3));
            if (!vertices || !indices) {
                rtcReleaseGeometry(geometry);
                throw std::runtime_error("reference scene: " + first_error);
            }
            for (size_t v = 0; v < flat.world_vertices.size(); ++v) {
                const glm::dvec3 local = to_local(flat.world_vertices[v]);
                vertices[3 * v] = float(local.x);
                vertices[3 * v + 1] = float(local.y);
                vertices[3 * v + 2] = float(local.z);
            }
            std::copy(flat.indices->begin(), flat.indices->end(), indices);
            const bool casts = (scene.instances[i].flags & ANTUMBRA_INSTANCE_NO_CAST) == 0;
            rtcSetGeometryMask(geometry, casts ? (kMaskSeen | kMaskCasts) : kMaskSeen);
            rtcSetGeometryBuildQuality(geometry, RTC_BUILD_QUALITY_HIGH);
            rtcCommitGeometry(geometry);
            rtcAttachGeometryByID(scene_, geometry, unsigned(i));
            rtcReleaseGeometry(geometry);
        }
        rtcCommitScene(scene_);
        if (!first_error.empty()) throw std::runtime_error("reference scene: " + first_error);
    } catch (...) {
        if (scene_) rtcReleaseScene(scene_);
        rtcReleaseDevice(device_);
        throw;
    }
    rtcSetDeviceErrorFunction(device_, nullptr, nullptr);
}

EmbreeScene::~EmbreeScene() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
}

bool EmbreeScene::has_triangle(uint32_t instance, uint32_t triangle) const {
    return instance < instances_.size() && instances_[instance].indices &&
           size_t(triangle) < instances_[instance].indices->size() / 3;
}

std::array<glm::dvec3, 3> EmbreeScene::world_triangle(uint32_t instance, uint32_t triangle) const {
    const FlatInstance& flat = instances_[instance];
    const std::vector<uint32_t>& indices = *flat.indices;
    return {flat.world_vertices[indices[3 * size_t(triangle)]], flat.world_vertices[indices[3 * size_t(triangle) + 1]],
            flat.world_vertices[indices[3 * size_t(triangle) + 2]]};
}

double EmbreeScene::local_magnitude(uint32_t instance, uint32_t triangle) const {
    double magnitude = 0.0;
    for (const glm::dvec3& vertex : world_triangle(instance, triangle)) {
        const glm::dvec3 local = to_local(vertex);
        magnitude = std::max({magnitude, std::fabs(local.x), std::fabs(local.y), std::fabs(local.z)});
    }
    return magnitude;
}

}  // namespace antumbra::reference
