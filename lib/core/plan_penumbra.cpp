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

}  // namespace

double penumbra_pixels_bound(const antumbra_scene_data& scene, const antumbra_plugin_light_desc& light,
                             const LightCull& cull, const double view[16], const double projection[16],
                             int viewport_height) {
    double size = 0.0, radius = 0.0;
    switch (light.type) {
    case ANTUMBRA_LIGHT_AREA_RECT:
        size = std::hypot(light.size[0], light.size[1]);
        radius = 0.5 * size;
        break;
    case ANTUMBRA_LIGHT_AREA_DISC:
    case ANTUMBRA_LIGHT_AREA_SPHERE:
        size = 2.0 * light.size[0];
        radius = light.size[0];
        break;
    default: return -1.0;
    }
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
