#include "reference/camera_rays.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace antumbra::reference {
namespace {

bool all_finite(const glm::dmat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

double max_abs(const glm::dvec3& v) { return std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)}); }

// A homogeneous point whose w is zero or negative relative to its size lies at (or, for
// a projection whose far end is nudged past infinity, beyond) infinity. Comparing w with
// zero alone is not enough: inverting an infinite-far projection leaves w = +-1e-17 noise,
// and dividing by that noise would put the far point on the wrong side of the camera.
bool at_infinity(const glm::dvec4& p) { return p.w <= 1e-14 * max_abs(glm::dvec3(p)); }

double encode_depth(double ndc_z, uint32_t depth_range) {
    const double depth = depth_range == ANTUMBRA_DEPTH_ZERO_TO_ONE ? ndc_z : 0.5 * ndc_z + 0.5;
    return std::clamp(depth, 0.0, 1.0);
}

}  // namespace

CameraRays::CameraRays(const Camera& camera)
    : view_(camera.view), projection_(camera.projection), depth_range_(camera.depth_range),
      width_(camera.width), height_(camera.height) {
    if (!all_finite(camera.view) || !all_finite(camera.projection))
        throw std::invalid_argument("reference camera: a view or projection element is NaN or Inf");
    if (camera.width <= 0 || camera.height <= 0)
        throw std::invalid_argument("reference camera: width and height must be > 0");
    if (camera.depth_range != ANTUMBRA_DEPTH_NEGATIVE_ONE_TO_ONE && camera.depth_range != ANTUMBRA_DEPTH_ZERO_TO_ONE)
        throw std::invalid_argument("reference camera: depth_range is not an ANTUMBRA_DEPTH_* value");
    const glm::dmat4 clip_from_world = camera.projection * camera.view;
    const double det = glm::determinant(clip_from_world);
    if (!std::isfinite(det) || det == 0.0)
        throw std::invalid_argument("reference camera: projection * view is singular");
    world_from_ndc_ = glm::inverse(clip_from_world);

    // The clip volume's depth ends; which of them is the near plane depends on the matrix
    // (reversed depth maps near to 1), so decide it from where the ends lie, once: every
    // pixel line of a projective camera orders them the same way.
    const double low = camera.depth_range == ANTUMBRA_DEPTH_ZERO_TO_ONE ? 0.0 : -1.0;
    const double high = 1.0;
    const glm::dvec4 low_point = world_from_ndc_ * glm::dvec4(0.0, 0.0, low, 1.0);
    const glm::dvec4 high_point = world_from_ndc_ * glm::dvec4(0.0, 0.0, high, 1.0);
    const bool low_infinite = at_infinity(low_point);
    const bool high_infinite = at_infinity(high_point);
    if (low_infinite && high_infinite)
        throw std::invalid_argument("reference camera: both depth ends of the frustum lie at infinity");
    bool low_is_near;
    if (low_infinite || high_infinite) {
        low_is_near = high_infinite;
    } else {
        // Nearer means larger eye-space z: GL cameras look down -z, for every projection.
        const double low_eye_z = (camera.view * glm::dvec4(glm::dvec3(low_point) / low_point.w, 1.0)).z;
        const double high_eye_z = (camera.view * glm::dvec4(glm::dvec3(high_point) / high_point.w, 1.0)).z;
        low_is_near = low_eye_z >= high_eye_z;
    }
    near_ndc_z_ = low_is_near ? low : high;
    far_ndc_z_ = low_is_near ? high : low;
    far_at_infinity_ = low_is_near ? high_infinite : low_infinite;
    background_depth_ = encode_depth(far_ndc_z_, camera.depth_range);
}

PrimaryRay CameraRays::pixel_ray(int x, int y) const {
    const double ndc_x = 2.0 * (x + 0.5) / width_ - 1.0;
    const double ndc_y = 2.0 * (y + 0.5) / height_ - 1.0;
    const glm::dvec4 near_point = world_from_ndc_ * glm::dvec4(ndc_x, ndc_y, near_ndc_z_, 1.0);
    const glm::dvec4 far_point = world_from_ndc_ * glm::dvec4(ndc_x, ndc_y, far_ndc_z_, 1.0);
    PrimaryRay ray;
    if (at_infinity(near_point)) return ray;
    ray.origin = glm::dvec3(near_point) / near_point.w;
    // Along the pixel line, NDC depth is linear in the homogeneous mix (1-s) near + s far,
    // and its Euclidean point moves from the near point along this direction for as long
    // as w stays positive. Unlike far - near it is right when the far point has w = 0 or
    // w slightly below 0 (infinite far plane), where dividing by w would flip it.
    const glm::dvec3 direction = glm::dvec3(far_point) * near_point.w - glm::dvec3(near_point) * far_point.w;
    const double length = glm::length(direction);
    if (!(length > 0.0) || !std::isfinite(length)) return ray;
    ray.direction = direction / length;
    if (at_infinity(far_point)) {
        ray.t_max = std::numeric_limits<double>::infinity();
    } else {
        ray.t_max = glm::length(glm::dvec3(far_point) / far_point.w - ray.origin);
    }
    ray.valid = true;
    return ray;
}

double CameraRays::window_depth(const glm::dvec3& world) const {
    // View first, then projection: the large terms of a far-from-origin camera cancel in
    // the view transform, before the projection scales anything.
    const glm::dvec4 clip = projection_ * (view_ * glm::dvec4(world, 1.0));
    return encode_depth(clip.z / clip.w, depth_range_);
}

}  // namespace antumbra::reference
