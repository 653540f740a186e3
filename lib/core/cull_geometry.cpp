// Conservative culling geometry (see cull_geometry.hpp). Tolerances are relative to the
// magnitudes involved, so huge world coordinates and tiny scenes cull alike.
#include "core/cull_geometry.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>

namespace antumbra::core::cull {

namespace {

using V3 = std::array<double, 3>;

double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double length(const V3& a) { return std::sqrt(dot(a, a)); }
V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V3 v3(const double p[3]) { return {p[0], p[1], p[2]}; }

// Slack for a plane test at the scale of the box and the plane's offset.
double slack(const Box& b, const Plane& p) {
    double scale = std::abs(p.d);
    for (int k = 0; k < 3; ++k) scale += std::abs(p.n[k]) * std::max(std::abs(b.lo[k]), std::abs(b.hi[k]));
    return 1e-9 * scale;
}

std::array<V3, 8> corners(const Box& b) {
    std::array<V3, 8> c{};
    for (int i = 0; i < 8; ++i) c[i] = {(i & 1) ? b.hi[0] : b.lo[0], (i & 2) ? b.hi[1] : b.lo[1], (i & 4) ? b.hi[2] : b.lo[2]};
    return c;
}

// The radius of the sphere around an area light's emitter (0 for punctual lights).
double emitter_radius(const antumbra_plugin_light_desc& l) {
    switch (l.type) {
    case ANTUMBRA_LIGHT_AREA_RECT: return 0.5 * std::hypot(l.size[0], l.size[1]);
    case ANTUMBRA_LIGHT_AREA_DISC:
    case ANTUMBRA_LIGHT_AREA_SPHERE: return l.size[0];
    default: return 0.0;
    }
}

Box sphere_box(const V3& c, double r) {
    Box b;
    for (int k = 0; k < 3; ++k) {
        b.lo[k] = c[k] - r;
        b.hi[k] = c[k] + r;
    }
    return b;
}

double distance_to_box(const V3& p, const Box& b) {
    double s = 0.0;
    for (int k = 0; k < 3; ++k) {
        const double e = std::max({b.lo[k] - p[k], 0.0, p[k] - b.hi[k]});
        s += e * e;
    }
    return std::sqrt(s);
}

}  // namespace

Box Box::of(const double lo_[3], const double hi_[3]) {
    Box b;
    for (int k = 0; k < 3; ++k) {
        b.lo[k] = lo_[k];
        b.hi[k] = hi_[k];
    }
    return b;
}

Box Box::point(const double p[3]) { return of(p, p); }

void Box::add(const V3& p) {
    if (empty()) {
        lo = hi = p;
        return;
    }
    for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
    }
}

void Box::add(const Box& b) {
    if (b.empty()) return;
    add(b.lo);
    add(b.hi);
}

Box Box::clipped(const Box& b) const {
    Box r;
    for (int k = 0; k < 3; ++k) {
        r.lo[k] = std::max(lo[k], b.lo[k]);
        r.hi[k] = std::min(hi[k], b.hi[k]);
    }
    if (r.empty() || empty() || b.empty()) return Box{};
    return r;
}

bool Box::meets(const Box& b) const {
    if (empty() || b.empty()) return false;
    for (int k = 0; k < 3; ++k) {
        const double eps = 1e-9 * std::max({std::abs(lo[k]), std::abs(hi[k]), std::abs(b.lo[k]), std::abs(b.hi[k])});
        if (b.hi[k] < lo[k] - eps || b.lo[k] > hi[k] + eps) return false;
    }
    return true;
}

V3 Box::centre() const { return {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])}; }

double Box::diagonal() const { return empty() ? 0.0 : length(sub(hi, lo)); }

bool box_inside_or_crossing(const Box& b, const Plane& p) {
    // The corner furthest inside: if even it is outside, the whole box is.
    double nearest = 0.0;
    for (int k = 0; k < 3; ++k) nearest += p.n[k] * (p.n[k] > 0 ? b.lo[k] : b.hi[k]);
    return nearest <= p.d + slack(b, p);
}

Frustum Frustum::of(const double view[16], const double projection[16], bool zero_to_one) {
    const glm::dmat4 clip = glm::make_mat4(projection) * glm::make_mat4(view);
    auto row = [&](int r) { return glm::dvec4(clip[0][r], clip[1][r], clip[2][r], clip[3][r]); };
    const glm::dvec4 x = row(0), y = row(1), z = row(2), w = row(3);
    // Clip-space conditions c . (p, 1) >= 0.
    const glm::dvec4 conditions[6] = {w + x, w - x, w + y, w - y, zero_to_one ? z : w + z, w - z};
    Frustum f;
    bool degenerate = false;
    for (const glm::dvec4& c : conditions) {
        const double n = glm::length(glm::dvec3(c));
        const double scale = n + std::abs(c.w);
        if (!(n > 1e-12 * scale)) {  // an infinite far plane: (0, 0, 0, positive)
            degenerate = true;
            continue;
        }
        f.planes.push_back(Plane{{-c.x, -c.y, -c.z}, c.w});
    }
    if (!degenerate) {
        const glm::dmat4 inverse = glm::inverse(clip);
        bool finite = true;
        for (int i = 0; i < 8; ++i) {
            const glm::dvec4 ndc((i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : (zero_to_one ? 0.0 : -1.0), 1.0);
            const glm::dvec4 p = inverse * ndc;
            if (!(std::abs(p.w) > 0.0) || !std::isfinite(p.x / p.w) || !std::isfinite(p.y / p.w) || !std::isfinite(p.z / p.w)) {
                finite = false;
                break;
            }
            f.bounds.add(V3{p.x / p.w, p.y / p.w, p.z / p.w});
        }
        f.bounded = finite;
        if (!finite) f.bounds = Box{};
    }
    return f;
}

bool Frustum::meets(const Box& b) const {
    if (b.empty()) return false;
    if (bounded && !bounds.meets(b)) return false;
    for (const Plane& p : planes)
        if (!box_inside_or_crossing(b, p)) return false;
    return true;
}

Reach Reach::of(const antumbra_plugin_light_desc& light, const Box& world) {
    Reach r;
    r.light = light;
    if (light.type != ANTUMBRA_LIGHT_DIRECTIONAL && light.range > 0.0) {
        r.bounds = sphere_box(v3(light.position), light.range + emitter_radius(light));
        r.bounded = true;
    } else {
        r.bounds = world;
    }
    return r;
}

bool Reach::meets(const Box& b) const {
    if (b.empty()) return false;
    if (light.type == ANTUMBRA_LIGHT_DIRECTIONAL) return true;
    const V3 centre = v3(light.position);
    const double radius = emitter_radius(light);
    if (light.range > 0.0) {
        const double d = distance_to_box(centre, b);
        if (d > (light.range + radius) * (1.0 + 1e-9)) return false;
    }
    if (light.type == ANTUMBRA_LIGHT_SPOT) {
        // The box's bounding sphere against the cone (apex, axis, half-angle).
        const V3 c = b.centre();
        const double R = 0.5 * b.diagonal();
        const V3 v = sub(c, centre);
        const double dist = length(v);
        if (dist <= R * (1.0 + 1e-9)) return true;
        const double cos_to_axis = std::clamp(dot(v, v3(light.direction)) / (dist * length(v3(light.direction))), -1.0, 1.0);
        const double angle = std::acos(cos_to_axis) - std::asin(std::min(1.0, R / dist));
        return angle <= light.spot_angle + 1e-9;
    }
    if (light.type == ANTUMBRA_LIGHT_AREA_RECT || light.type == ANTUMBRA_LIGHT_AREA_DISC) {
        // One-sided emitters light only the half-space their face looks into.
        const Plane behind{{-light.direction[0], -light.direction[1], -light.direction[2]}, -dot(v3(light.direction), centre)};
        return box_inside_or_crossing(b, behind);
    }
    return true;
}

Box Reach::source(const Box& world) const {
    if (light.type == ANTUMBRA_LIGHT_DIRECTIONAL) {
        // Far enough against the light's travel that every ray through `world` starts in it.
        const double len = length(v3(light.direction));
        const double away = 1.5 * world.diagonal() + 1.0;
        Box s;
        for (int k = 0; k < 3; ++k) {
            s.lo[k] = world.lo[k] - light.direction[k] / len * away;
            s.hi[k] = world.hi[k] - light.direction[k] / len * away;
        }
        return s;
    }
    return sphere_box(v3(light.position), emitter_radius(light));
}

Shaft Shaft::between(const Box& a, const Box& b) {
    Shaft s;
    s.bounds = a;
    s.bounds.add(b);
    std::array<V3, 16> points{};
    const auto ca = corners(a), cb = corners(b);
    std::copy(ca.begin(), ca.end(), points.begin());
    std::copy(cb.begin(), cb.end(), points.begin() + 8);
    // Each candidate plane holds one edge of each box parallel to the third axis; it bounds
    // the hull when every corner of both boxes lies on one side of it.
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j)
            for (int side = 0; side < 4; ++side) {
                const double ai = (side & 1) ? a.hi[i] : a.lo[i], aj = (side & 2) ? a.hi[j] : a.lo[j];
                const double bi = (side & 1) ? b.hi[i] : b.lo[i], bj = (side & 2) ? b.hi[j] : b.lo[j];
                const double ui = bi - ai, uj = bj - aj;
                if (ui == 0.0 && uj == 0.0) continue;
                Plane p;
                p.n[i] = uj;
                p.n[j] = -ui;
                p.d = p.n[i] * ai + p.n[j] * aj;
                Box all = a;
                all.add(b);
                const double eps = slack(all, p);
                bool inside = true, outside = true;
                for (const V3& q : points) {
                    const double e = dot(p.n, q) - p.d;
                    inside = inside && e <= eps;
                    outside = outside && e >= -eps;
                }
                if (!inside && !outside) continue;  // corners on both sides: not a bounding plane
                if (inside && outside) continue;    // every corner on the plane: it bounds nothing
                if (!inside) {
                    for (double& n : p.n) n = -n;
                    p.d = -p.d;
                }
                s.planes.push_back(p);
            }
    return s;
}

bool Shaft::meets(const Box& c) const {
    if (!bounds.meets(c)) return false;
    for (const Plane& p : planes)
        if (!box_inside_or_crossing(c, p)) return false;
    return true;
}

}  // namespace antumbra::core::cull
