#include "shadow/light_space.hpp"

#include "shadow/convex.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace antumbra::shadow {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Sizes are rounded up to powers of 2^(1/kSizeSteps): at most 9 % of resolution lost, and
// a matrix that only changes when the visible footprint grows or shrinks by that much.
constexpr double kSizeSteps = 8.0;

double quantize_up(double size) {
    const double k = std::ceil(std::log2(size) * kSizeSteps);
    return std::exp2(k / kSizeSteps);
}

// Tolerance for "on the plane" tests, relative to the coordinates involved.
double tolerance_for(const Box& b) {
    const double scale = std::max({std::abs(b.min.x), std::abs(b.min.y), std::abs(b.min.z), std::abs(b.max.x),
                                   std::abs(b.max.y), std::abs(b.max.z), 1e-6});
    return scale * 1e-9;
}

glm::dvec3 unproject(const glm::dmat4& inv, double x, double y, double z) {
    const glm::dvec4 v = inv * glm::dvec4(x, y, z, 1.0);
    return glm::dvec3(v) / v.w;
}

// The camera's view frustum in world space, its far end cut at the farthest receiver
// (which also makes an infinite far plane finite). Empty when no receiver is in front.
bool camera_frustum(const ShadowScene& scene, const CameraFrustum& cam, Polyhedron& out) {
    const glm::dmat4 inv_proj = glm::inverse(cam.projection);
    const double lo = cam.zero_to_one ? 0.0 : -1.0;
    // Which NDC depth is the near plane: the one nearer the camera (reversed-Z swaps them);
    // the far one may be at infinity (w = 0).
    const glm::dvec4 a = inv_proj * glm::dvec4(0, 0, lo, 1), b = inv_proj * glm::dvec4(0, 0, 1, 1);
    const double da = std::abs(a.w) > 0 ? -a.z / a.w : kInf, db = std::abs(b.w) > 0 ? -b.z / b.w : kInf;
    const bool lo_is_near = da < db;
    const double z_near = lo_is_near ? lo : 1.0;
    const double z_mid = 0.5 * (lo + 1.0);
    double proj_far = lo_is_near ? db : da;
    if (!std::isfinite(proj_far) || proj_far <= 0) proj_far = kInf;

    double deepest = -kInf;
    for (const InstanceBounds& ib : scene.instances) {
        if (!ib.receives) continue;
        for (const glm::dvec3& c : ib.box.corners()) deepest = std::max(deepest, -(cam.view * glm::dvec4(c, 1.0)).z);
    }
    std::vector<glm::dvec3> corners(8);
    const glm::dmat4 inv_view = glm::inverse(cam.view);
    for (int i = 0; i < 4; ++i) {
        const double x = (i & 1) ? 1.0 : -1.0, y = (i & 2) ? 1.0 : -1.0;
        const glm::dvec3 pn = unproject(inv_proj, x, y, z_near), pm = unproject(inv_proj, x, y, z_mid);
        const double dn = -pn.z, dm = -pm.z;
        const double far_depth = std::min(proj_far, deepest);
        if (!(far_depth > dn) || !(dm > dn)) return false;
        const glm::dvec3 pf = pn + (pm - pn) * ((far_depth - dn) / (dm - dn));
        corners[size_t(i)] = glm::dvec3(inv_view * glm::dvec4(pn, 1.0));
        corners[size_t(i + 4)] = glm::dvec3(inv_view * glm::dvec4(pf, 1.0));
    }
    out = hexahedron(corners);
    return true;
}

struct Extent {
    glm::dvec3 min{kInf}, max{-kInf};
    void add(const glm::dvec3& p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    bool empty() const { return !(min.x <= max.x); }
};

// A light-space interval [lo, hi] grown by pad texels on each side and two texels for
// snapping, its size rounded up to a step and its start snapped to whole texels, centred:
// the rounding's slack is split between both ends, a margin that lets a later fit keep
// this interval (SnappedInterval::holds). Returns start and size.
struct SnappedInterval {
    double start = 0.0, size = 0.0;
    double lo = 0.0, hi = 0.0;  // what must be covered, margins included

    // Whether `other` (a previous fit) can stand for this one: the same size, covering all
    // this one must cover.
    bool held_by(double other_start, double other_size) const {
        return other_size == size && other_start <= lo && other_start + other_size >= hi;
    }
};

SnappedInterval snap_interval(double lo, double hi, int resolution, double pad_texels, double min_size) {
    SnappedInterval r;
    const double needed = std::max(hi - lo, min_size);
    const double usable = double(resolution) - 2.0 * pad_texels - 2.0;
    r.size = quantize_up(needed * double(resolution) / std::max(usable, 1.0));
    const double texel = r.size / double(resolution);
    const double centre = 0.5 * (lo + hi);
    r.start = std::floor((centre - 0.5 * r.size) / texel) * texel;
    r.lo = centre - 0.5 * needed - pad_texels * texel;
    r.hi = centre + 0.5 * needed + pad_texels * texel;
    return r;
}

}  // namespace

glm::dmat3 light_rotation(const glm::dvec3& direction) {
    const glm::dvec3 z = -glm::normalize(direction);  // the light looks down its -z
    const glm::dvec3 up = std::abs(z.y) > 0.99 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
    const glm::dvec3 x = glm::normalize(glm::cross(up, z));
    const glm::dvec3 y = glm::cross(z, x);
    // Rows x, y, z: glm is column-major, so build the transpose of [x y z].
    return glm::transpose(glm::dmat3(x, y, z));
}

std::vector<std::vector<glm::dvec3>> visible_receiver_hulls(const ShadowScene& scene, const CameraFrustum& camera) {
    std::vector<std::vector<glm::dvec3>> hulls;
    Polyhedron frustum;
    const double tol = tolerance_for(scene.everything);
    if (!camera_frustum(scene, camera, frustum)) return hulls;
    for (const InstanceBounds& ib : scene.instances) {
        if (!ib.receives || outside(frustum.planes, ib.box, tol)) continue;
        std::vector<glm::dvec3> hull = intersection_vertices(polyhedron(ib.box), frustum, tol);
        if (!hull.empty()) hulls.push_back(std::move(hull));
    }
    return hulls;
}

LightSpace fit_directional(const ShadowScene& scene, const glm::dvec3& direction, const CameraFrustum& camera,
                           const MapLayout& layout, const LightSpace* previous) {
    LightSpace ls;
    ls.projection = LightProjection::orthographic;
    ls.resolution = layout.resolution;
    ls.reversed_depth = layout.reversed_depth;
    const glm::dmat3 rot = light_rotation(direction);
    ls.view = glm::dmat4(rot);

    // What the camera can see of the receivers, as points whose hull it is.
    Extent seen;
    for (const std::vector<glm::dvec3>& hull : visible_receiver_hulls(scene, camera))
        for (const glm::dvec3& p : hull) seen.add(rot * p);
    if (seen.empty()) {
        // The camera sees no receiver: no visible pixel needs this map, but keep a valid one.
        ls.empty = true;
        if (scene.receivers.empty()) {
            seen.add(glm::dvec3(-1.0));
            seen.add(glm::dvec3(1.0));
        } else {
            for (const glm::dvec3& c : scene.receivers.corners()) seen.add(rot * c);
        }
    }

    // Depth along the light is -z in light view space. Every caster whose bounds overlap the
    // footprint and lie in front of the farthest receiver can throw a shadow into it.
    double near_d = -seen.max.z, far_d = -seen.min.z;
    for (const InstanceBounds& ib : scene.instances) {
        if (!ib.casts) continue;
        Extent c;
        for (const glm::dvec3& p : ib.box.corners()) c.add(rot * p);
        const bool overlaps = c.min.x <= seen.max.x && c.max.x >= seen.min.x && c.min.y <= seen.max.y &&
                              c.max.y >= seen.min.y && -c.max.z < far_d;
        if (overlaps) near_d = std::min(near_d, -c.max.z);
    }

    const double extent = std::max({seen.max.x - seen.min.x, seen.max.y - seen.min.y, far_d - near_d});
    const double min_size = std::max(extent * 1e-6, tolerance_for(scene.everything) * 1e3);
    const SnappedInterval ix = snap_interval(seen.min.x, seen.max.x, layout.resolution, layout.pad_texels, min_size);
    const SnappedInterval iy = snap_interval(seen.min.y, seen.max.y, layout.resolution, layout.pad_texels, min_size);
    // Depth: a margin of 1/64 of the range on both sides (surfaces exactly at the ends are
    // kept), snapped the same way; the caster pass also clamps depth, so casters nearer
    // than the near plane still cast.
    const SnappedInterval iz = snap_interval(near_d, far_d, 64, 1.0, min_size);

    if (previous && !ls.empty && !previous->empty && previous->projection == LightProjection::orthographic &&
        previous->view == ls.view && previous->resolution == ls.resolution &&
        previous->reversed_depth == ls.reversed_depth && ix.held_by(previous->box_start.x, previous->box_size.x) &&
        iy.held_by(previous->box_start.y, previous->box_size.y) &&
        iz.held_by(previous->box_start.z, previous->box_size.z))
        return *previous;

    const double x0 = ix.start, sx = ix.size, y0 = iy.start, sy = iy.size;
    const double n = iz.start, f = iz.start + iz.size;
    ls.box_start = glm::dvec3(x0, y0, n);
    ls.box_size = glm::dvec3(sx, sy, iz.size);

    glm::dmat4 p(1.0);
    p[0][0] = 2.0 / sx;
    p[3][0] = -2.0 * x0 / sx - 1.0;
    p[1][1] = 2.0 / sy;
    p[3][1] = -2.0 * y0 / sy - 1.0;
    // depth = (d - n) / (f - n) with d = -z, or (f - d) / (f - n) reversed.
    if (layout.reversed_depth) {
        p[2][2] = 1.0 / (f - n);
        p[3][2] = f / (f - n);
    } else {
        p[2][2] = -1.0 / (f - n);
        p[3][2] = -n / (f - n);
    }
    ls.proj = p;
    ls.view_proj = p * ls.view;
    ls.near_plane = n;
    ls.far_plane = f;
    ls.texel_x = sx / layout.resolution;
    ls.texel_y = sy / layout.resolution;
    return ls;
}

LightSpace fit_spot(const ShadowScene& scene, const glm::dvec3& position, const glm::dvec3& direction,
                    double half_angle, double range, const MapLayout& layout, double min_near_ratio) {
    LightSpace ls;
    ls.projection = LightProjection::perspective;
    ls.resolution = layout.resolution;
    ls.reversed_depth = layout.reversed_depth;
    glm::dmat4 view(light_rotation(direction));
    view = view * glm::dmat4(glm::dvec4(1, 0, 0, 0), glm::dvec4(0, 1, 0, 0), glm::dvec4(0, 0, 1, 0),
                             glm::dvec4(-position, 1.0));
    ls.view = view;
    // The cone's circle is inscribed in the map with pad_texels to spare on every side.
    const double usable = std::max(double(layout.resolution) - 2.0 * layout.pad_texels, 1.0);
    ls.tan_half = std::tan(half_angle) * double(layout.resolution) / usable;

    // Instances in the infinite pyramid around the cone bound near and far.
    glm::dmat4 pyramid(0.0);
    pyramid[0][0] = 1.0 / ls.tan_half;
    pyramid[1][1] = 1.0 / ls.tan_half;
    pyramid[2][3] = -1.0;
    pyramid[3][2] = 1.0;
    const std::vector<Plane> sides = clip_volume_planes(pyramid * view, true, false, false);
    // The near plane cuts along the axis, so what bounds it is a caster's depth along the
    // axis, not its distance: an off-axis box at distance D reaches depth D cos(angle) in
    // the map. Both bounds below hold for every point of the box inside the pyramid (the
    // deepest angle there is its corner's, tan = tan_half * sqrt 2; the depth's minimum
    // over a box is at a corner); the larger is kept.
    const double cos_corner = 1.0 / std::sqrt(1.0 + 2.0 * ls.tan_half * ls.tan_half);
    double nearest = kInf, farthest = 0.0;
    for (const InstanceBounds& ib : scene.instances) {
        if (outside(sides, ib.box, tolerance_for(ib.box))) continue;
        double corner_depth = kInf;
        for (const glm::dvec3& c : ib.box.corners()) corner_depth = std::min(corner_depth, -(view * glm::dvec4(c, 1.0)).z);
        nearest = std::min(nearest, std::max(ib.box.distance(position) * cos_corner, corner_depth));
        if (ib.receives) farthest = std::max(farthest, ib.box.max_distance(position));
    }
    ls.empty = !(farthest > 0.0);
    if (range > 0.0) farthest = std::min(farthest, range);
    if (!(farthest > 0.0)) farthest = range > 0.0 ? range : 1.0;
    // A little beyond, so a receiver at exactly the far distance is inside.
    const double f = farthest * (1.0 + 1e-3);
    const double n = std::clamp(nearest * 0.9, f * min_near_ratio, f * 0.5);

    glm::dmat4 p(0.0);
    p[0][0] = 1.0 / ls.tan_half;
    p[1][1] = 1.0 / ls.tan_half;
    p[2][3] = -1.0;
    // With d = -z: depth = f (d - n) / (d (f - n)), or n (f - d) / (d (f - n)) reversed.
    if (layout.reversed_depth) {
        p[2][2] = n / (f - n);
        p[3][2] = f * n / (f - n);
    } else {
        p[2][2] = -f / (f - n);
        p[3][2] = -f * n / (f - n);
    }
    ls.proj = p;
    ls.view_proj = p * view;
    ls.near_plane = n;
    ls.far_plane = f;
    return ls;
}

CubeRange fit_point(const ShadowScene& scene, const glm::dvec3& position, double range, double min_near_ratio) {
    CubeRange r;
    double nearest = kInf, farthest = 0.0;
    for (const InstanceBounds& ib : scene.instances) {
        const double d = ib.box.distance(position);
        if (range > 0.0 && d > range) continue;
        nearest = std::min(nearest, d);
        if (ib.receives) farthest = std::max(farthest, ib.box.max_distance(position));
    }
    r.empty = !(farthest > 0.0);
    if (range > 0.0) farthest = std::min(farthest, range);
    if (!(farthest > 0.0)) farthest = range > 0.0 ? range : 1.0;
    r.far_plane = farthest * (1.0 + 1e-3);
    // The near plane only clips (the map stores distance, not depth): keep it below the
    // nearest surface, however close the light is to it.
    r.near_plane = std::clamp(nearest * 0.5, r.far_plane * min_near_ratio, r.far_plane * 0.5);
    return r;
}

const std::array<CubeFace, 6>& cube_faces() {
    // GL 4.5 table 8.19: major axis and the (sc, tc) each face maps to s and t.
    static const std::array<CubeFace, 6> faces = {{
        {2, 1, 0, -1, -1, +1},  // +x: sc = -z, tc = -y
        {2, 1, 0, +1, -1, -1},  // -x: sc = +z, tc = -y
        {0, 2, 1, +1, +1, +1},  // +y: sc = +x, tc = +z
        {0, 2, 1, +1, -1, -1},  // -y: sc = +x, tc = -z
        {0, 1, 2, +1, -1, +1},  // +z: sc = +x, tc = -y
        {0, 1, 2, -1, -1, -1},  // -z: sc = -x, tc = -y
    }};
    return faces;
}

glm::dmat4 cube_face_clip_from_world(int face, const glm::dvec3& position, double near_plane) {
    const CubeFace& f = cube_faces()[size_t(face)];
    glm::dmat4 m(0.0);  // light-relative direction p -> clip, as rows
    m[f.axis_s][0] = f.sign_s;
    m[f.axis_t][1] = f.sign_t;
    m[f.axis_m][3] = f.sign_m;
    m[f.axis_m][2] = f.sign_m;
    m[3][2] = -near_plane;
    glm::dmat4 translate(1.0);
    translate[3] = glm::dvec4(-position, 1.0);
    return m * translate;
}

}  // namespace antumbra::shadow
