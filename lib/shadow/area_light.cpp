#include "shadow/area_light.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace antumbra::shadow {

namespace {

constexpr double kPi = 3.14159265358979323846;

glm::dvec3 vec3_of(const double v[3]) { return glm::dvec3(v[0], v[1], v[2]); }

// splitmix64: a well-mixed 64-bit hash, so nearby seeds and cells give unrelated jitter.
uint64_t mix64(uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}
double unit_of(uint64_t h) { return double(h >> 11) * (1.0 / 9007199254740992.0); }

double radical_inverse(uint32_t i, uint32_t base) {
    double inv = 1.0 / double(base), f = inv, r = 0.0;
    while (i > 0) {
        r += f * double(i % base);
        i /= base;
        f *= inv;
    }
    return r;
}

int grid_rows(int count) {
    int rows = 1;
    for (int r = 1; r * r <= count; ++r)
        if (count % r == 0) rows = r;
    return rows;
}

// Shirley and Chiu's concentric map of [0,1)^2 onto the unit disc.
glm::dvec2 concentric_disc(const glm::dvec2& u) {
    const double a = 2.0 * u.x - 1.0, b = 2.0 * u.y - 1.0;
    if (a == 0.0 && b == 0.0) return glm::dvec2(0.0);
    double r, phi;
    if (std::abs(a) > std::abs(b)) {
        r = a;
        phi = (kPi / 4.0) * (b / a);
    } else {
        r = b;
        phi = (kPi / 2.0) - (kPi / 4.0) * (a / b);
    }
    return r * glm::dvec2(std::cos(phi), std::sin(phi));
}

}  // namespace

AreaLight AreaLight::from(const antumbra_plugin_light_desc& d) {
    AreaLight l;
    l.type = d.type;
    l.centre = vec3_of(d.position);
    l.range = d.range;
    if (d.type == ANTUMBRA_LIGHT_AREA_SPHERE) {
        l.radius = d.size[0];
        return l;
    }
    l.normal = glm::normalize(vec3_of(d.direction));
    // The ABI's rule for the in-plane frame: `up` (rects only) made perpendicular to the
    // normal, else world +Y, or +Z when the normal is nearly along Y.
    glm::dvec3 up = d.type == ANTUMBRA_LIGHT_AREA_RECT ? vec3_of(d.up) : glm::dvec3(0.0);
    up -= l.normal * glm::dot(up, l.normal);
    if (!(glm::dot(up, up) > 1e-24)) {
        up = std::abs(l.normal.y) > 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
        up -= l.normal * glm::dot(up, l.normal);
    }
    l.up = glm::normalize(up);
    l.right = glm::cross(l.up, l.normal);
    if (d.type == ANTUMBRA_LIGHT_AREA_RECT) {
        l.width = d.size[0];
        l.height = d.size[1];
    } else {
        l.radius = d.size[0];
    }
    return l;
}

double AreaLight::extent() const {
    return type == ANTUMBRA_LIGHT_AREA_RECT ? 0.5 * std::sqrt(width * width + height * height) : radius;
}

Box AreaLight::bounds() const {
    Box b;
    b.add(centre - glm::dvec3(extent()));
    b.add(centre + glm::dvec3(extent()));
    return b;
}

std::vector<glm::dvec2> unit_square_points(SamplePattern pattern, int count, uint32_t seed) {
    std::vector<glm::dvec2> out;
    if (count <= 0) return out;
    out.reserve(size_t(count));
    if (pattern == SamplePattern::halton) {
        const glm::dvec2 shift = seed == 0 ? glm::dvec2(0.0)
                                           : glm::dvec2(unit_of(mix64(uint64_t(seed) * 2 + 0)),
                                                        unit_of(mix64(uint64_t(seed) * 2 + 1)));
        for (int i = 0; i < count; ++i) {
            glm::dvec2 p(radical_inverse(uint32_t(i + 1), 2), radical_inverse(uint32_t(i + 1), 3));
            p = glm::fract(p + shift);
            out.push_back(p);
        }
        return out;
    }
    const int rows = grid_rows(count), cols = count / rows;
    // The longer side of the grid runs along u (the rect's width).
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            glm::dvec2 jitter(0.5);
            if (pattern == SamplePattern::stratified) {
                const uint64_t h = mix64((uint64_t(seed) << 32) ^ uint64_t(r * cols + c));
                jitter = glm::dvec2(unit_of(h), unit_of(mix64(h)));
            }
            out.emplace_back((double(c) + jitter.x) / double(cols), (double(r) + jitter.y) / double(rows));
        }
    return out;
}

void order_coarse_first(const AreaLight& light, std::vector<glm::dvec2>& points) {
    const size_t n = points.size();
    if (n < 3) return;
    std::vector<glm::dvec3> on_light(n);
    for (size_t i = 0; i < n; ++i) on_light[i] = light_point(light, points[i]).position;
    std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
    size_t first = 0;
    for (size_t i = 1; i < n; ++i)
        if (glm::length(points[i] - glm::dvec2(0.5)) < glm::length(points[first] - glm::dvec2(0.5))) first = i;
    std::swap(points[0], points[first]);
    std::swap(on_light[0], on_light[first]);
    for (size_t k = 1; k < n; ++k) {
        size_t best = k;
        for (size_t i = k; i < n; ++i) {
            const glm::dvec3 d = on_light[i] - on_light[k - 1];
            nearest[i] = std::min(nearest[i], glm::dot(d, d));
            if (nearest[i] > nearest[best]) best = i;
        }
        std::swap(points[k], points[best]);
        std::swap(on_light[k], on_light[best]);
        std::swap(nearest[k], nearest[best]);
    }
}

LightPoint light_point(const AreaLight& l, const glm::dvec2& u) {
    LightPoint p;
    switch (l.type) {
    case ANTUMBRA_LIGHT_AREA_SPHERE: {
        const double z = 1.0 - 2.0 * u.x, phi = 2.0 * kPi * u.y;
        const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
        p.normal = glm::dvec3(s * std::cos(phi), s * std::sin(phi), z);
        p.position = l.centre + l.radius * p.normal;
        return p;
    }
    case ANTUMBRA_LIGHT_AREA_DISC: {
        const glm::dvec2 d = concentric_disc(u) * l.radius;
        p.position = l.centre + d.x * l.right + d.y * l.up;
        p.normal = l.normal;
        return p;
    }
    default:
        p.position = l.centre + (u.x - 0.5) * l.width * l.right + (u.y - 0.5) * l.height * l.up;
        p.normal = l.normal;
        return p;
    }
}

LightSpace fit_hemisphere(const ShadowScene& scene, const glm::dvec3& origin, const glm::dvec3& facing, double range,
                          const MapLayout& layout, double min_near_ratio) {
    const bool one_sided = glm::dot(facing, facing) > 0.0;
    std::vector<glm::dvec3> directions;
    for (const InstanceBounds& ib : scene.instances) {
        if (!ib.receives) continue;
        if (range > 0.0 && ib.box.distance(origin) > range) continue;
        bool in_front = !one_sided;
        const auto corners = ib.box.corners();
        for (const glm::dvec3& c : corners) in_front = in_front || glm::dot(facing, c - origin) > 0.0;
        if (!in_front) continue;
        for (const glm::dvec3& c : corners) {
            glm::dvec3 d = c - origin;
            if (one_sided && glm::dot(facing, d) <= 0.0) d -= facing * glm::dot(facing, d);  // onto the plane
            const double len = glm::length(d);
            if (len > 0.0) directions.push_back(d / len);
        }
    }
    if (directions.empty()) {
        LightSpace empty = fit_spot(scene, origin, one_sided ? facing : glm::dvec3(0, -1, 0), 0.5, range, layout,
                                    min_near_ratio);
        empty.empty = true;
        return empty;
    }
    glm::dvec3 axis(0.0);
    for (const glm::dvec3& d : directions) axis += d;
    if (one_sided) axis += facing * 1e-6 * double(directions.size());
    axis = glm::dot(axis, axis) > 1e-24 ? glm::normalize(axis) : (one_sided ? facing : glm::dvec3(0, -1, 0));
    double cos_min = 1.0;
    for (const glm::dvec3& d : directions) cos_min = std::min(cos_min, glm::dot(axis, d));
    // A little wider than the widest corner, so receivers on the cone's edge stay inside.
    const double half_angle = std::clamp(std::acos(std::clamp(cos_min, -1.0, 1.0)) * 1.02 + 1e-3, 1e-3, kMaxHalfAngle);
    return fit_spot(scene, origin, axis, half_angle, range, layout, min_near_ratio);
}

}  // namespace antumbra::shadow
