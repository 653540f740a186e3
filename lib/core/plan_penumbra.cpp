#include "core/plan_penumbra.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace antumbra::core::plan {

namespace {

double distance_to_box(const glm::dvec3& p, const cull::Box& b) {
    double s = 0.0;
    for (int k = 0; k < 3; ++k) {
        const double e = std::max({b.lo[k] - p[k], 0.0, p[k] - b.hi[k]});
        s += e * e;
    }
    return std::sqrt(s);
}

double farthest_in_box(const glm::dvec3& p, const cull::Box& b) {
    double s = 0.0;
    for (int k = 0; k < 3; ++k) {
        const double e = std::max(std::abs(b.lo[k] - p[k]), std::abs(b.hi[k] - p[k]));
        s += e * e;
    }
    return std::sqrt(s);
}

// The emitter's extent (the diagonal of a rect, the diameter of a disc or sphere) and the
// radius of the sphere around its centre that holds it; false for punctual lights.
bool emitter_size(const antumbra_plugin_light_desc& light, double& size, double& radius) {
    switch (light.type) {
    case ANTUMBRA_LIGHT_AREA_RECT:
        size = std::hypot(light.size[0], light.size[1]);
        radius = 0.5 * size;
        return true;
    case ANTUMBRA_LIGHT_AREA_DISC:
    case ANTUMBRA_LIGHT_AREA_SPHERE:
        size = 2.0 * light.size[0];
        radius = light.size[0];
        return true;
    default: return false;
    }
}

// Where the ray o + t d (d unit) is inside box b: [t_in, t_out]; false when it misses.
bool ray_box(const glm::dvec3& o, const glm::dvec3& d, const cull::Box& b, double& t_in, double& t_out) {
    t_in = -std::numeric_limits<double>::infinity();
    t_out = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
        if (std::abs(d[k]) < 1e-300) {
            if (o[k] < b.lo[k] || o[k] > b.hi[k]) return false;
            continue;
        }
        double a = (b.lo[k] - o[k]) / d[k], c = (b.hi[k] - o[k]) / d[k];
        if (a > c) std::swap(a, c);
        t_in = std::max(t_in, a);
        t_out = std::min(t_out, c);
    }
    return t_in <= t_out;
}

}  // namespace

double penumbra_screen_fraction(const antumbra_scene_data& scene, const antumbra_plugin_light_desc& light,
                                const LightCull& cull, const double view[16], const double projection[16]) {
    double size = 0.0, radius = 0.0;
    if (!emitter_size(light, size, radius)) return -1.0;
    const glm::dvec3 centre(light.position[0], light.position[1], light.position[2]);
    const glm::dmat4 v = glm::make_mat4(view);
    const glm::dmat4 p = glm::make_mat4(projection);
    const double focal = std::abs(p[1][1]);
    const double aspect = std::abs(p[0][0]) > 0.0 ? focal / std::abs(p[0][0]) : 1.0;  // width / height
    const bool orthographic = p[3][3] == 1.0 && p[2][3] == 0.0;
    if (!(focal > 0.0)) return 0.0;
    double covered = 0.0;
    int estimated = 0;
    for (uint32_t i : cull.shadowing) {
        const antumbra_instance_data& d = scene.instances[i];
        const cull::Box caster = cull::Box::of(d.world_min, d.world_max);
        const std::array<double, 3> c = caster.centre();
        glm::dvec3 dir = glm::dvec3(c[0], c[1], c[2]) - centre;
        const double length = glm::length(dir);
        if (!(length > 0.0)) continue;
        dir /= length;
        double c_in, c_out;
        if (!ray_box(centre, dir, caster, c_in, c_out)) continue;
        const double dc = std::max(c_in, 0.0);
        if (!(dc > radius)) continue;  // the emitter reaches into the caster's box: no estimate
        double dr = std::numeric_limits<double>::infinity();
        for (const cull::Box& r : cull.receiver_boxes) {
            double r_in, r_out;
            if (ray_box(centre, dir, r, r_in, r_out) && r_out >= c_out) dr = std::min(dr, std::max(r_in, c_out));
        }
        if (!std::isfinite(dr)) continue;
        // A shadow point behind the camera is not seen. One beside the view still counts:
        // its penumbra may reach into the view, and the ray samples one point of it only.
        const glm::dvec3 at = centre + dir * dr;
        const glm::dvec4 clip = p * v * glm::dvec4(at, 1.0);
        if (!(clip.w > 0.0) && !orthographic) continue;
        ++estimated;
        const double depth = -(v * glm::dvec4(at, 1.0)).z;  // view space looks down -z
        const double span = orthographic ? 2.0 / focal : 2.0 * std::max(depth, 1e-9) / focal;
        // The penumbra band: its width by similar triangles, its length the caster's outline
        // magnified onto the receiver; over the area the view spans there.
        const double width = size * (dr - dc) / dc;
        const double outline = caster.diagonal() * dr / dc;
        covered += std::min(1.0, width * outline / (span * span * aspect));
    }
    // Casters stand in visible receivers' shafts (the light is not skipped) but no ray gave
    // an estimate: the coverage is not known, so the worst (the plan check's city camera at
    // the end of the scenario's path had 0 here and pcss measured MAE 0.06).
    if (estimated == 0 && !cull.shadowing.empty() && !cull.receiver_boxes.empty()) return 1.0;
    return std::min(1.0, covered);
}

double penumbra_pixels_bound(const antumbra_scene_data& scene, const antumbra_plugin_light_desc& light,
                             const LightCull& cull, const double view[16], const double projection[16],
                             int viewport_height) {
    double size = 0.0, radius = 0.0;
    if (!emitter_size(light, size, radius)) return -1.0;
    if (cull.shadowing.empty() || cull.receiver_boxes.empty()) return 0.0;
    const glm::dvec3 centre(light.position[0], light.position[1], light.position[2]);
    double dc = std::numeric_limits<double>::infinity();
    for (uint32_t i : cull.shadowing) {
        const antumbra_instance_data& d = scene.instances[i];
        dc = std::min(dc, distance_to_box(centre, cull::Box::of(d.world_min, d.world_max)) - radius);
    }
    double dr = 0.0;
    const glm::dmat4 v = glm::make_mat4(view);
    const glm::dvec3 eye = glm::dvec3(glm::inverse(v)[3]);
    double nearest = std::numeric_limits<double>::infinity();
    for (const cull::Box& b : cull.receiver_boxes) {
        dr = std::max(dr, farthest_in_box(centre, b));
        nearest = std::min(nearest, distance_to_box(eye, b));
    }
    // A caster touching the emitter: the penumbra is unbounded.
    if (!(dc > 1e-9 * (dr + 1.0))) return std::numeric_limits<double>::infinity();
    const double width = size * std::max(0.0, dr - dc) / dc;
    const glm::dmat4 p = glm::make_mat4(projection);
    const double focal = std::abs(p[1][1]);  // 1 / tan(fovy / 2), or 2 / height for orthographic
    if (!(focal > 0.0) || viewport_height <= 0) return std::numeric_limits<double>::infinity();
    const bool orthographic = p[3][3] == 1.0 && p[2][3] == 0.0;
    // The world size of one pixel where it is smallest: at the nearest visible receiver (a
    // camera inside a receiver's box gets 0 there, so no bound: not planned as hard).
    const double pixel = orthographic ? 2.0 / (focal * viewport_height) : 2.0 * nearest / (focal * viewport_height);
    if (!(pixel > 0.0)) return std::numeric_limits<double>::infinity();
    return width / pixel;
}

}  // namespace antumbra::core::plan
