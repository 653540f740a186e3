#include "reference/ray_queries.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "reference/robust_offset.hpp"

namespace antumbra::reference {
namespace {

// Converting a double beyond float's range to float is undefined; beyond it means "no
// limit" to Embree anyway.
float ray_limit(double t) {
    return t >= double(std::numeric_limits<float>::max()) ? std::numeric_limits<float>::infinity() : float(t);
}

double max_abs(const glm::dvec3& v) { return std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)}); }

RTCRay make_ray(const glm::dvec3& origin, const glm::dvec3& direction, double t_far, unsigned mask) {
    RTCRay ray{};
    ray.org_x = float(origin.x);
    ray.org_y = float(origin.y);
    ray.org_z = float(origin.z);
    ray.dir_x = float(direction.x);
    ray.dir_y = float(direction.y);
    ray.dir_z = float(direction.z);
    ray.tnear = 0.0f;
    ray.tfar = ray_limit(t_far);
    ray.mask = mask;
    ray.flags = 0;
    ray.time = 0.0f;
    return ray;
}

bool occluded(RTCScene scene, RTCRay ray) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    rtcOccluded1(scene, &context, &ray);
    // Embree marks an occluded ray by setting tfar to -infinity.
    return ray.tfar < 0.0f;
}

}  // namespace

SurfaceHit RayQueries::nearest_surface(const PrimaryRay& ray) const {
    SurfaceHit hit;
    if (!ray.valid) return hit;
    RTCRayHit query{};
    query.ray = make_ray(scene_.to_local(ray.origin), ray.direction, ray.t_max, EmbreeScene::kMaskSeen);
    query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    rtcIntersect1(scene_.handle(), &context, &query);
    if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;

    // The point from the triangle's own double vertices, not origin + t * direction: t
    // carries float error proportional to the distance travelled, the barycentrics only
    // a relative error within the triangle, so the point lies on the surface.
    const auto triangle = scene_.world_triangle(query.hit.geomID, query.hit.primID);
    const double u = query.hit.u;
    const double v = query.hit.v;
    const glm::dvec3 position = (1.0 - u - v) * triangle[0] + u * triangle[1] + v * triangle[2];
    glm::dvec3 normal = glm::cross(triangle[1] - triangle[0], triangle[2] - triangle[0]);
    const double length = glm::length(normal);
    normal = (length > 0.0 && std::isfinite(length)) ? normal / length : -ray.direction;
    if (glm::dot(normal, ray.direction) > 0.0) normal = -normal;
    return finish_hit(query.hit.geomID, query.hit.primID, position, normal);
}

SurfaceHit RayQueries::surface_at(int32_t instance, uint32_t triangle, const glm::dvec3& position,
                                  const glm::dvec3& normal) const {
    if (instance < 0) return {};
    if (!scene_.has_triangle(uint32_t(instance), triangle))
        throw std::invalid_argument("reference: a surface image pixel names a triangle this scene does not have");
    return finish_hit(uint32_t(instance), triangle, position, normal);
}

SurfaceHit RayQueries::finish_hit(uint32_t instance, uint32_t triangle, const glm::dvec3& position,
                                  const glm::dvec3& normal_towards_camera) const {
    SurfaceHit hit;
    hit.covered = true;
    hit.instance = instance;
    hit.triangle = triangle;
    hit.position = position;
    hit.normal = normal_towards_camera;
    const glm::dvec3 local = scene_.to_local(position);
    const double magnitude = std::max(max_abs(local), scene_.local_magnitude(instance, triangle));
    hit.ray_start = local + surface_offset(magnitude, scene_.extent()) * normal_towards_camera;
    return hit;
}

bool RayQueries::blocked_towards(const glm::dvec3& ray_start, const glm::dvec3& world_target, unsigned mask) const {
    const glm::dvec3 target = scene_.to_local(world_target);
    const glm::dvec3 to_target = target - ray_start;
    const double distance = glm::length(to_target);
    const double t_far = distance - surface_offset(max_abs(target), scene_.extent());
    if (!(t_far > 0.0)) return false;
    return occluded(scene_.handle(), make_ray(ray_start, to_target / distance, t_far, mask));
}

bool RayQueries::blocked_along(const glm::dvec3& ray_start, const glm::dvec3& direction, double t_far,
                               unsigned mask) const {
    return occluded(scene_.handle(), make_ray(ray_start, direction, t_far, mask));
}

}  // namespace antumbra::reference
