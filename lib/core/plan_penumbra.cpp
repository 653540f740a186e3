#include "core/plan_penumbra.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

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

// The view a coverage is measured against: the camera's matrices and how much of the view
// a world-space area at some depth spans.
struct ViewSpan {
    glm::dmat4 view{1.0}, view_projection{1.0};
    double focal = 0.0, aspect = 1.0;  // 1 / tan(fovy / 2) (2 / height when orthographic); width / height
    bool orthographic = false;

    // The world-space area the whole view spans at point `at`.
    double area_at(const glm::dvec3& at) const {
        const double depth = -(view * glm::dvec4(at, 1.0)).z;  // view space looks down -z
        const double span = orthographic ? 2.0 / focal : 2.0 * std::max(depth, 1e-9) / focal;
        return span * span * aspect;
    }

    // The part [t0, t1] of the segment a -> b inside the view's side planes and in front of
    // the camera (clip space: w > 0, |x| <= w, |y| <= w); false when none of it is.
    bool clip(const glm::dvec3& a, const glm::dvec3& b, double& t0, double& t1) const {
        const glm::dvec4 ca = view_projection * glm::dvec4(a, 1.0);
        const glm::dvec4 cb = view_projection * glm::dvec4(b, 1.0);
        t0 = 0.0;
        t1 = 1.0;
        // Each plane as f(c) >= 0, linear along the segment.
        const double fa[5] = {ca.w - 1e-9, ca.w - ca.x, ca.w + ca.x, ca.w - ca.y, ca.w + ca.y};
        const double fb[5] = {cb.w - 1e-9, cb.w - cb.x, cb.w + cb.x, cb.w - cb.y, cb.w + cb.y};
        for (int k = orthographic ? 1 : 0; k < 5; ++k) {
            if (fa[k] < 0.0 && fb[k] < 0.0) return false;
            if (fa[k] < 0.0) t0 = std::max(t0, fa[k] / (fa[k] - fb[k]));
            if (fb[k] < 0.0) t1 = std::min(t1, fa[k] / (fa[k] - fb[k]));
        }
        return t0 < t1;
    }

    // Normalised device coordinates of a point in front of the camera.
    glm::dvec2 ndc(const glm::dvec3& at) const {
        const glm::dvec4 c = view_projection * glm::dvec4(at, 1.0);
        const double w = std::abs(c.w) > 1e-12 ? c.w : 1e-12;
        return {c.x / w, c.y / w};
    }
};

// The penumbrae of one light as a union over the screen (session 6): a coarse grid over
// normalised device coordinates. Each band's area is splatted along its shadow segment on
// screen (squares about as wide as the band, so a band alone counts its own area, as the
// sum did); then per cell the bands are united as if placed independently within it,
// 1 - prod(1 - a_i) for the fractions a_i of the cell each covers. Bands of neighbouring
// casters (a city's blocks) that fall on the same part of the screen so count less than
// their sum, and never more than the cell.
class CoverageGrid {
public:
    static constexpr int kCells = 48;

    // A band covering `fraction` of the view along the screen segment p -> q.
    void add_band(const glm::dvec2& p, const glm::dvec2& q, double fraction) {
        if (!(fraction > 0.0)) return;
        const double area = 4.0 * fraction;  // the view is 2 x 2 in these coordinates
        const double length = glm::length(q - p);
        const double cell = 2.0 / kCells;
        const double thickness = length > 1e-12 ? area / length : std::sqrt(area);
        // Samples a cell apart (half a cell for a band thinner than that), each a square as
        // wide as the band carrying its share of the area: a thick band's squares overlap
        // to cover it once, a thin one's each fall in about one cell.
        const double spacing = std::clamp(thickness, 0.5 * cell, cell);
        const int samples = int(std::clamp(std::ceil(length / spacing), 1.0, 4096.0));
        band_.clear();
        for (int i = 0; i < samples; ++i) splat(p + (q - p) * ((i + 0.5) / samples), thickness, area / samples);
        // The band's parts within one cell add up (they do not overlap); bands unite.
        std::sort(band_.begin(), band_.end());
        for (size_t i = 0; i < band_.size();) {
            double a = 0.0;
            size_t j = i;
            for (; j < band_.size() && band_[j].first == band_[i].first; ++j) a += band_[j].second;
            double& c = cells_[band_[i].first];
            c = 1.0 - (1.0 - c) * (1.0 - std::min(1.0, a));
            i = j;
        }
    }

    double covered() const {
        double sum = 0.0;
        for (double c : cells_) sum += c;
        return sum / double(kCells * kCells);
    }

private:
    // Adds to band_ the fraction of each cell a square of `side` at `centre` carrying
    // `share` of the area covers.
    void splat(const glm::dvec2& centre, double side, double share) {
        const double cell = 2.0 / kCells;
        const double lo_x = centre.x - 0.5 * side, hi_x = centre.x + 0.5 * side;
        const double lo_y = centre.y - 0.5 * side, hi_y = centre.y + 0.5 * side;
        const int x0 = std::max(0, int(std::floor((lo_x + 1.0) / cell)));
        const int x1 = std::min(kCells - 1, int(std::floor((hi_x + 1.0) / cell)));
        const int y0 = std::max(0, int(std::floor((lo_y + 1.0) / cell)));
        const int y1 = std::min(kCells - 1, int(std::floor((hi_y + 1.0) / cell)));
        const double density = share / (side * side) / (cell * cell);  // cell areas per unit area
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const double ox = std::min(hi_x, -1.0 + (x + 1) * cell) - std::max(lo_x, -1.0 + x * cell);
                const double oy = std::min(hi_y, -1.0 + (y + 1) * cell) - std::max(lo_y, -1.0 + y * cell);
                if (ox > 0.0 && oy > 0.0) band_.push_back({size_t(y) * kCells + size_t(x), density * ox * oy});
            }
    }

    std::array<double, kCells * kCells> cells_{};
    std::vector<std::pair<size_t, double>> band_;  // the band being added: (cell, fraction)
};

// Where the ray from the light's centre through `through` (a point of a caster, at distance
// dc) first meets a visible receiver beyond that point: the shadow point and the penumbra
// width there, s (dr - dc) / dc. False when the ray meets none (the shadow falls on nothing
// the camera sees) or the emitter reaches the point (no finite width).
struct ShadowPoint {
    glm::dvec3 at{0.0};
    double width = 0.0;
};

bool shadow_point(const glm::dvec3& centre, const glm::dvec3& through, double size, double radius,
                  const std::vector<cull::Box>& receivers, double tolerance, ShadowPoint& out) {
    glm::dvec3 dir = through - centre;
    const double dc = glm::length(dir);
    if (!(dc > radius)) return false;
    dir /= dc;
    double dr = std::numeric_limits<double>::infinity();
    for (const cull::Box& r : receivers) {
        double r_in, r_out;
        // A receiver the ray only grazes at the point itself (the caster's own box through
        // its silhouette corner) holds no shadow beyond it.
        if (ray_box(centre, dir, r, r_in, r_out) && r_out > dc + tolerance) dr = std::min(dr, std::max(r_in, dc));
    }
    if (!std::isfinite(dr)) return false;
    out.at = centre + dir * dr;
    out.width = size * (dr - dc) / dc;
    return true;
}

// The caster box's silhouette as the light's centre sees it: the corners on the convex hull
// of their central projection onto a plane across the light-to-box axis, in hull order.
// Empty when a corner is not in front of the light along that axis (the light beside or
// inside the box: no central projection holds it).
std::vector<glm::dvec3> silhouette_corners(const glm::dvec3& centre, const cull::Box& box) {
    const std::array<double, 3> c = box.centre();
    glm::dvec3 axis = glm::dvec3(c[0], c[1], c[2]) - centre;
    const double length = glm::length(axis);
    if (!(length > 0.0)) return {};
    axis /= length;
    const glm::dvec3 helper = std::abs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 u = glm::normalize(glm::cross(axis, helper));
    const glm::dvec3 v = glm::cross(axis, u);
    struct Projected {
        glm::dvec2 p;
        glm::dvec3 corner;
    };
    std::vector<Projected> pts;
    for (int k = 0; k < 8; ++k) {
        const glm::dvec3 q((k & 1) ? box.hi[0] : box.lo[0], (k & 2) ? box.hi[1] : box.lo[1],
                           (k & 4) ? box.hi[2] : box.lo[2]);
        const glm::dvec3 rel = q - centre;
        const double depth = glm::dot(rel, axis);
        if (!(depth > 1e-12 * length)) return {};
        pts.push_back({glm::dvec2(glm::dot(rel, u), glm::dot(rel, v)) / depth, q});
    }
    // Andrew's monotone chain; a flat box's duplicate corners fall out as collinear.
    std::sort(pts.begin(), pts.end(), [](const Projected& a, const Projected& b) {
        return a.p.x < b.p.x || (a.p.x == b.p.x && a.p.y < b.p.y);
    });
    auto cross = [](const glm::dvec2& o, const glm::dvec2& a, const glm::dvec2& b) {
        return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
    };
    std::vector<Projected> hull(2 * pts.size());
    size_t n = 0;
    for (size_t i = 0; i < pts.size(); ++i) {
        while (n >= 2 && cross(hull[n - 2].p, hull[n - 1].p, pts[i].p) <= 0.0) --n;
        hull[n++] = pts[i];
    }
    for (size_t i = pts.size() - 1, lower = n + 1; i-- > 0;) {
        while (n >= lower && cross(hull[n - 2].p, hull[n - 1].p, pts[i].p) <= 0.0) --n;
        hull[n++] = pts[i];
    }
    std::vector<glm::dvec3> out;
    for (size_t i = 0; i + 1 < n; ++i) out.push_back(hull[i].corner);  // the last repeats the first
    return out;
}

// The fraction of the view one caster's penumbra band covers, traced along its silhouette:
// every silhouette corner's ray gives a shadow point and the penumbra width there; each
// silhouette edge's shadow (the segment between its corners' shadow points) is a band of
// the mean width, counted by its part inside the view over the area the view spans there.
// A corner whose ray meets no receiver takes its neighbour's distance along its own ray.
// The bands go into `grid`; false when the silhouette gives no shadow point at all.
bool silhouette_coverage(const glm::dvec3& centre, const cull::Box& caster, double size, double radius,
                         const std::vector<cull::Box>& receivers, const ViewSpan& view, CoverageGrid& grid) {
    const std::vector<glm::dvec3> corners = silhouette_corners(centre, caster);
    const size_t n = corners.size();
    if (n < 2) return false;
    const double tolerance = 1e-9 * (glm::length(corners[0] - centre) + caster.diagonal());
    std::vector<ShadowPoint> shadow(n);
    std::vector<bool> found(n);
    bool any = false;
    for (size_t k = 0; k < n; ++k) {
        found[k] = shadow_point(centre, corners[k], size, radius, receivers, tolerance, shadow[k]);
        any = any || found[k];
    }
    if (!any) return false;
    for (size_t k = 0; k < n; ++k) {
        const size_t j = (k + 1) % n;
        if (!found[k] && !found[j]) continue;
        ShadowPoint a = shadow[k], b = shadow[j];
        // The missing end: its corner's ray, as far beyond the corner (in ratio) as the other.
        auto extend = [&](size_t missing, const ShadowPoint& known, size_t known_corner) {
            const double dc_known = glm::length(corners[known_corner] - centre);
            const double ratio = glm::length(known.at - centre) / dc_known;
            ShadowPoint s;
            s.at = centre + (corners[missing] - centre) * ratio;
            s.width = known.width;
            return s;
        };
        if (!found[k]) a = extend(k, b, j);
        if (!found[j]) b = extend(j, a, k);
        double t0, t1;
        if (!view.clip(a.at, b.at, t0, t1)) continue;
        const glm::dvec3 mid = a.at + (b.at - a.at) * (0.5 * (t0 + t1));
        const double length = glm::length(b.at - a.at) * (t1 - t0);
        grid.add_band(view.ndc(a.at + (b.at - a.at) * t0), view.ndc(a.at + (b.at - a.at) * t1),
                      length * 0.5 * (a.width + b.width) / view.area_at(mid));
    }
    return true;
}

}  // namespace

double penumbra_screen_fraction(const antumbra_scene_data& scene, const antumbra_plugin_light_desc& light,
                                const LightCull& cull, const double view[16], const double projection[16]) {
    double size = 0.0, radius = 0.0;
    if (!emitter_size(light, size, radius)) return -1.0;
    const glm::dvec3 centre(light.position[0], light.position[1], light.position[2]);
    ViewSpan span;
    span.view = glm::make_mat4(view);
    const glm::dmat4 p = glm::make_mat4(projection);
    span.view_projection = p * span.view;
    span.focal = std::abs(p[1][1]);
    span.aspect = std::abs(p[0][0]) > 0.0 ? span.focal / std::abs(p[0][0]) : 1.0;
    span.orthographic = p[3][3] == 1.0 && p[2][3] == 0.0;
    if (!(span.focal > 0.0)) return 0.0;
    CoverageGrid grid;
    int estimated = 0;
    for (uint32_t i : cull.shadowing) {
        const antumbra_instance_data& d = scene.instances[i];
        const cull::Box caster = cull::Box::of(d.world_min, d.world_max);
        if (silhouette_coverage(centre, caster, size, radius, cull.receiver_boxes, span, grid)) {
            ++estimated;
            continue;
        }
        // No silhouette (the light beside or inside the box's extent, or no silhouette ray
        // meets a receiver): one ray through the box centre, the band as long as the
        // caster's outline magnified onto the receiver.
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
        const glm::dvec4 clip = span.view_projection * glm::dvec4(at, 1.0);
        if (!(clip.w > 0.0) && !span.orthographic) continue;
        ++estimated;
        const double width = size * (dr - dc) / dc;
        const double outline = caster.diagonal() * dr / dc;
        // Counted where its one point falls, held inside the view (it may lie beside it).
        const glm::dvec2 spot = glm::clamp(span.ndc(at), glm::dvec2(-1.0), glm::dvec2(1.0));
        grid.add_band(spot, spot, std::min(1.0, width * outline / span.area_at(at)));
    }
    // Casters stand in visible receivers' shafts (the light is not skipped) but no ray gave
    // an estimate: the coverage is not known, so the worst (the plan check's city camera at
    // the end of the scenario's path had 0 here and pcss measured MAE 0.06).
    if (estimated == 0 && !cull.shadowing.empty() && !cull.receiver_boxes.empty()) return 1.0;
    return grid.covered();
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
