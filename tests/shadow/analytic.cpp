#include "analytic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shadowtest {

Occluders Occluders::grown(double margin) const {
    Occluders o = *this;
    for (auto& b : o.boxes) {
        b.min -= glm::dvec3(margin);
        b.max += glm::dvec3(margin);
    }
    for (auto& s : o.spheres) s.radius = std::max(s.radius + margin, 0.0);
    return o;
}

namespace {
bool hits_box(const antumbra::shadow::Box& b, const glm::dvec3& o, const glm::dvec3& d, double t0, double t1) {
    if (b.empty()) return false;
    for (int k = 0; k < 3; ++k) {
        if (std::abs(d[k]) < 1e-300) {
            if (o[k] < b.min[k] || o[k] > b.max[k]) return false;
            continue;
        }
        double a = (b.min[k] - o[k]) / d[k], c = (b.max[k] - o[k]) / d[k];
        if (a > c) std::swap(a, c);
        t0 = std::max(t0, a);
        t1 = std::min(t1, c);
        if (t0 > t1) return false;
    }
    return true;
}

bool hits_sphere(const Sphere& s, const glm::dvec3& o, const glm::dvec3& d, double t0, double t1) {
    const glm::dvec3 oc = o - s.center;
    const double b = glm::dot(oc, d), c = glm::dot(oc, oc) - s.radius * s.radius;
    const double disc = b * b - c;
    if (disc < 0) return false;
    const double r = std::sqrt(disc);
    const double ta = -b - r, tb = -b + r;
    return tb > t0 && ta < t1;
}
}  // namespace

bool blocked(const Occluders& occ, const glm::dvec3& p, const antumbra_light_desc& light, double start) {
    glm::dvec3 d;
    double end = std::numeric_limits<double>::infinity();
    if (light.type == ANTUMBRA_LIGHT_DIRECTIONAL) {
        d = -glm::normalize(glm::dvec3(light.direction[0], light.direction[1], light.direction[2]));
    } else {
        const glm::dvec3 to = glm::dvec3(light.position[0], light.position[1], light.position[2]) - p;
        end = glm::length(to);
        d = to / end;
    }
    for (const auto& b : occ.boxes)
        if (hits_box(b, p, d, start, end)) return true;
    for (const auto& s : occ.spheres)
        if (hits_sphere(s, p, d, start, end)) return true;
    return false;
}

double distance_to_convex(const glm::dvec2& p, const std::vector<glm::dvec2>& poly) {
    bool inside = true;
    double best = std::numeric_limits<double>::infinity();
    double orientation = 0;
    for (size_t i = 0; i < poly.size(); ++i) {
        const glm::dvec2 a = poly[i], b = poly[(i + 1) % poly.size()];
        const glm::dvec2 e = b - a;
        const double cr = e.x * (p.y - a.y) - e.y * (p.x - a.x);
        if (orientation == 0 && cr != 0) orientation = cr > 0 ? 1 : -1;
        if (cr * orientation < 0) inside = false;
        const double t = std::clamp(glm::dot(p - a, e) / std::max(glm::dot(e, e), 1e-300), 0.0, 1.0);
        best = std::min(best, glm::length(p - (a + e * t)));
    }
    return inside ? 0.0 : best;
}

}  // namespace shadowtest
