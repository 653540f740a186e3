#include "shadow/reach_rect.hpp"

#include "plugin/frame_math.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace antumbra::shadow {

namespace {

// How much the bound is widened beyond the exact reach: relative to the range and to the
// coordinates' magnitude, some thousand times float rounding, so a pixel the GLSL's float
// test puts inside the reach is inside the bound.
constexpr double kRelativeMargin = 1e-4;
// A cone wider than this is bounded by its range's box alone (the pyramid around it would
// be wider still).
constexpr double kMaxPyramidAngle = 1.2;

struct Bounds {
    bool unbounded = false;  // a point of the reach projects through infinity
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
};

// Window-space bounds of the convex hull of `view_points`, clipped at the near plane.
// Clipping a hull by a half-space keeps the hull of its inside points and of the
// crossings of the segments between any two points, so every pair is tried.
Bounds project_hull(const antumbra_plugin_frame& frame, const std::vector<glm::dvec3>& view_points) {
    const glm::dmat4 projection = plugin::to_dmat4(frame.projection);
    const bool reversed = plugin::is_reversed_depth(projection);
    const bool zero_to_one = frame.depth_range == ANTUMBRA_DEPTH_ZERO_TO_ONE;
    // >= 0 on the visible side of the near plane (window depth 0, or 1 when reversed).
    auto near_side = [&](const glm::dvec4& c) { return reversed ? c.w - c.z : zero_to_one ? c.z : c.z + c.w; };

    std::vector<glm::dvec4> clip;
    clip.reserve(view_points.size());
    for (const glm::dvec3& p : view_points) clip.push_back(projection * glm::dvec4(p, 1.0));
    std::vector<glm::dvec4> kept;
    for (size_t i = 0; i < clip.size(); ++i) {
        const double gi = near_side(clip[i]);
        if (gi >= 0.0) kept.push_back(clip[i]);
        for (size_t j = i + 1; j < clip.size(); ++j) {
            const double gj = near_side(clip[j]);
            if ((gi >= 0.0) != (gj >= 0.0)) kept.push_back(clip[i] + (clip[j] - clip[i]) * (gi / (gi - gj)));
        }
    }
    Bounds b;
    const int32_t* vp = frame.viewport;
    for (const glm::dvec4& c : kept) {
        if (!(c.w > 0.0)) {
            b.unbounded = true;  // a projection whose near side reaches w <= 0
            return b;
        }
        const double x = vp[0] + (c.x / c.w + 1.0) * 0.5 * vp[2];
        const double y = vp[1] + (c.y / c.w + 1.0) * 0.5 * vp[3];
        if (!std::isfinite(x) || !std::isfinite(y)) {
            b.unbounded = true;
            return b;
        }
        b.x0 = std::min(b.x0, x);
        b.y0 = std::min(b.y0, y);
        b.x1 = std::max(b.x1, x);
        b.y1 = std::max(b.y1, y);
    }
    return b;
}

void intersect(Bounds& a, const Bounds& b) {
    if (b.unbounded) return;
    if (a.unbounded) {
        a = b;
        return;
    }
    a.x0 = std::max(a.x0, b.x0);
    a.y0 = std::max(a.y0, b.y0);
    a.x1 = std::min(a.x1, b.x1);
    a.y1 = std::min(a.y1, b.y1);
}

// The corners of the box of half-size `half` around `centre` along `axes`, in view space.
void add_box(std::vector<glm::dvec3>& out, const glm::dvec3& centre, const glm::dmat3& axes, double half) {
    for (int k = 0; k < 8; ++k)
        out.push_back(centre + axes * (half * glm::dvec3(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1)));
}

}  // namespace

bool has_finite_reach(const antumbra_plugin_light_desc& light) {
    return (light.type == ANTUMBRA_LIGHT_SPOT || light.type == ANTUMBRA_LIGHT_POINT) && light.range > 0.0 &&
           std::isfinite(light.range);
}

std::optional<PixelRect> reach_rect(const antumbra_plugin_frame& frame, const antumbra_plugin_light_desc& light) {
    const bool spot = light.type == ANTUMBRA_LIGHT_SPOT;
    if (!has_finite_reach(light)) return std::nullopt;
    const glm::dmat4 view = plugin::to_dmat4(frame.view);
    const glm::dvec3 world_position(light.position[0], light.position[1], light.position[2]);
    const glm::dvec3 position = glm::dvec3(view * glm::dvec4(world_position, 1.0));
    const double range =
        light.range * (1.0 + kRelativeMargin) + kRelativeMargin * (glm::length(position) + glm::length(world_position));

    Bounds bounds;
    bounds.unbounded = true;
    std::vector<glm::dvec3> points;
    if (spot) {
        // The resolve tests the cone and the range in camera view space (resolve_pass.cpp):
        // the range's ball there is inside the view-aligned box around the light.
        add_box(points, position, glm::dmat3(1.0), range);
        intersect(bounds, project_hull(frame, points));
        const double angle = light.spot_angle + kRelativeMargin;
        const glm::dvec3 d(light.direction[0], light.direction[1], light.direction[2]);
        const glm::dvec3 axis = glm::normalize(glm::dmat3(view) * d);
        if (angle < kMaxPyramidAngle && std::isfinite(axis.x)) {
            // A point of the cone within the range, at t along the axis, lies within
            // t tan(angle) of it sideways and, being within the range, within range
            // sin(angle): the pyramid from the apex to t = range cos(angle), then the prism
            // of that half-width out to t = range.
            const glm::dvec3 helper = std::abs(axis.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
            const glm::dvec3 u = glm::normalize(glm::cross(axis, helper));
            const glm::dvec3 v = glm::cross(axis, u);
            const double half = range * std::sin(angle) * (1.0 + kRelativeMargin);
            points.assign(1, position);
            for (const double t : {range * std::cos(angle), range})
                for (int k = 0; k < 4; ++k)
                    points.push_back(position + axis * t + u * (k & 1 ? half : -half) + v * (k & 2 ? half : -half));
            intersect(bounds, project_hull(frame, points));
        }
    } else {
        // The resolve measures the range in world space relative to the light
        // (cube_resolve.cpp): the world box around it, carried into view space.
        add_box(points, position, glm::dmat3(view), range);
        intersect(bounds, project_hull(frame, points));
    }
    if (bounds.unbounded) return std::nullopt;

    const int32_t* vp = frame.viewport;
    PixelRect rect;
    if (bounds.x0 > bounds.x1 || bounds.y0 > bounds.y1) return rect;  // no point in front of the camera
    // A pixel's centre reconstructs to a point projecting onto it: pixels whose centre is in
    // the bounds, and one more on every side.
    const double x0 = std::max(std::floor(bounds.x0) - 1.0, double(vp[0]));
    const double y0 = std::max(std::floor(bounds.y0) - 1.0, double(vp[1]));
    const double x1 = std::min(std::ceil(bounds.x1) + 1.0, double(vp[0]) + vp[2]);
    const double y1 = std::min(std::ceil(bounds.y1) + 1.0, double(vp[1]) + vp[3]);
    if (!(x1 > x0) || !(y1 > y0)) return rect;
    rect = {int(x0), int(y0), int(x1 - x0), int(y1 - y0)};
    if (rect == PixelRect{vp[0], vp[1], vp[2], vp[3]}) return std::nullopt;
    return rect;
}

}  // namespace antumbra::shadow
