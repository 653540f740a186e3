#include "volumes/frame_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace antumbra::volumes {

DepthConvention depth_convention(const antumbra_plugin_frame& frame) {
    DepthConvention d;
    d.zero_to_one = frame.depth_range == ANTUMBRA_DEPTH_ZERO_TO_ONE;
    d.reversed = plugin::is_reversed_depth(to_dmat4(frame.projection));
    d.background = d.reversed ? 0.0f : 1.0f;
    d.far_ndc = d.reversed ? (d.zero_to_one ? 0.0f : -1.0f) : 1.0f;
    d.near_ndc = d.reversed ? 1.0f : (d.zero_to_one ? 0.0f : -1.0f);
    return d;
}

EyeRegion eye_region(const glm::dmat4& view, const glm::dmat4& projection, const DepthConvention& depth) {
    const glm::dmat4 clip_to_world = glm::inverse(projection * view);
    glm::dvec3 points[5];
    int n = 0;
    for (int corner = 0; corner < 4; ++corner) {
        const glm::dvec4 ndc((corner & 1) ? 1.0 : -1.0, (corner & 2) ? 1.0 : -1.0, double(depth.near_ndc), 1.0);
        const glm::dvec4 w = clip_to_world * ndc;
        points[n++] = glm::dvec3(w) / w.w;
    }
    if (!is_orthographic(projection)) points[n++] = glm::dvec3(glm::inverse(view)[3]);
    EyeRegion r;
    for (int i = 0; i < n; ++i) r.center += points[i] / double(n);
    for (int i = 0; i < n; ++i) r.radius = std::max(r.radius, glm::length(points[i] - r.center));
    return r;
}

namespace {

// Whether the segment a -> b meets the box (slab test in double; touching counts).
bool segment_meets_box(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& lo, const glm::dvec3& hi) {
    double t0 = 0.0, t1 = 1.0;
    const glm::dvec3 d = b - a;
    for (int k = 0; k < 3; ++k) {
        if (d[k] == 0.0) {
            if (a[k] < lo[k] || a[k] > hi[k]) return false;
            continue;
        }
        double ta = (lo[k] - a[k]) / d[k], tb = (hi[k] - a[k]) / d[k];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1) return false;
    }
    return true;
}

// A margin that dwarfs double rounding at the scale of the numbers involved.
double margin_for(const glm::dvec3& a, const glm::dvec3& lo, const glm::dvec3& hi) {
    const double scale = std::max({glm::length(a), glm::length(lo), glm::length(hi), 1.0});
    return scale * 1e-9;
}

glm::dvec3 position_of(const antumbra_plugin_light_desc& l) { return {l.position[0], l.position[1], l.position[2]}; }
glm::dvec3 direction_of(const antumbra_plugin_light_desc& l) { return {l.direction[0], l.direction[1], l.direction[2]}; }

}  // namespace

bool eye_may_be_in_shadow_of(const EyeRegion& eye, const antumbra_plugin_light_desc& light, const glm::dvec3& box_min,
                             const glm::dvec3& box_max) {
    // The shadow of anything in the box is the set of points whose segment to the light meets
    // the box; the eye region is inside a sphere, so grow the box by the radius and ask
    // whether the segment from the sphere's centre to the light meets the grown box.
    const double grow = eye.radius + margin_for(eye.center, box_min, box_max);
    const glm::dvec3 lo = box_min - glm::dvec3(grow), hi = box_max + glm::dvec3(grow);
    glm::dvec3 toward_light_end;
    if (light.type == ANTUMBRA_LIGHT_DIRECTIONAL) {
        // Far enough toward the light to have passed every point of the grown box.
        const double reach = glm::length(eye.center - 0.5 * (lo + hi)) + glm::length(hi - lo) + 1.0;
        toward_light_end = eye.center - direction_of(light) * reach;
    } else {
        toward_light_end = position_of(light);
    }
    return segment_meets_box(eye.center, toward_light_end, lo, hi);
}

bool light_may_be_inside(const antumbra_plugin_light_desc& light, const glm::dvec3& box_min, const glm::dvec3& box_max) {
    if (light.type == ANTUMBRA_LIGHT_DIRECTIONAL) return false;
    const glm::dvec3 p = position_of(light);
    const double m = margin_for(p, box_min, box_max);
    for (int k = 0; k < 3; ++k)
        if (p[k] < box_min[k] - m || p[k] > box_max[k] + m) return false;
    return true;
}

glm::vec4 light_in_object_space(const antumbra_plugin_light_desc& light, const glm::dmat4& model) {
    const glm::dmat4 world_to_object = glm::inverse(model);
    if (light.type == ANTUMBRA_LIGHT_DIRECTIONAL)
        return glm::vec4(glm::dvec3(world_to_object * glm::dvec4(direction_of(light), 0.0)), 0.0f);
    return glm::vec4(glm::dvec3(world_to_object * glm::dvec4(position_of(light), 1.0)), 1.0f);
}

double finite_extrusion_length(const glm::dmat4& model, const double scene_min[3], const double scene_max[3]) {
    const glm::dvec3 diagonal(scene_max[0] - scene_min[0], scene_max[1] - scene_min[1], scene_max[2] - scene_min[2]);
    // Twice the diagonal in world space leaves the box from any point inside it; an object
    // length L moves at least L / ||M^-1|| in world space, and the Frobenius norm bounds that.
    const glm::dmat3 inverse_linear = glm::inverse(glm::dmat3(model));
    double frobenius = 0.0;
    for (int c = 0; c < 3; ++c) frobenius += glm::dot(inverse_linear[c], inverse_linear[c]);
    return (2.0 * glm::length(diagonal) + 1.0) * std::sqrt(frobenius);
}

uint32_t counting_bits(uint32_t stencil_mask) {
    const uint32_t lowest_missing = ~stencil_mask & (stencil_mask + 1u);
    return lowest_missing - 1u;  // all ones below the first bit not granted (wraps for 0xFFFFFFFF)
}

}  // namespace antumbra::volumes
