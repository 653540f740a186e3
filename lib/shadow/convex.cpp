#include "shadow/convex.hpp"

#include <cmath>

namespace antumbra::shadow {

namespace {

glm::dvec4 row(const glm::dmat4& m, int i) { return glm::dvec4(m[0][i], m[1][i], m[2][i], m[3][i]); }

void push_plane(std::vector<Plane>& out, const glm::dvec4& p) {
    const double len = glm::length(glm::dvec3(p));
    if (!(len > 0.0) || !std::isfinite(len)) return;  // e.g. the far plane of an infinite projection
    out.push_back({glm::dvec3(p) / len, p.w / len});
}

// One Sutherland-Hodgman step: the part of `poly` inside `plane`.
std::vector<glm::dvec3> clip(const std::vector<glm::dvec3>& poly, const Plane& plane, double tolerance) {
    std::vector<glm::dvec3> out;
    const size_t n = poly.size();
    for (size_t i = 0; i < n; ++i) {
        const glm::dvec3& a = poly[i];
        const glm::dvec3& b = poly[(i + 1) % n];
        const double da = plane.distance(a) + tolerance, db = plane.distance(b) + tolerance;
        if (da >= 0.0) out.push_back(a);
        if ((da >= 0.0) != (db >= 0.0)) {
            const double t = da / (da - db);
            out.push_back(a + (b - a) * t);
        }
    }
    return out;
}

// The plane through a polygon, facing `inside_point`.
Plane face_plane(const std::vector<glm::dvec3>& face, const glm::dvec3& inside_point) {
    // Newell's normal stays well defined for nearly degenerate quads.
    glm::dvec3 n(0.0), c(0.0);
    for (size_t i = 0; i < face.size(); ++i) {
        const glm::dvec3& a = face[i];
        const glm::dvec3& b = face[(i + 1) % face.size()];
        n += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
        c += a;
    }
    c /= double(face.size());
    const double len = glm::length(n);
    Plane p;
    if (len > 0.0) {
        p.n = n / len;
        p.d = -glm::dot(p.n, c);
        if (p.distance(inside_point) < 0.0) {
            p.n = -p.n;
            p.d = -p.d;
        }
    }
    return p;  // a zero plane (n = 0, d = 0) keeps every point: a face of no area bounds nothing
}

}  // namespace

std::vector<Plane> clip_volume_planes(const glm::dmat4& m, bool zero_to_one, bool with_near, bool with_far) {
    const glm::dvec4 r0 = row(m, 0), r1 = row(m, 1), r2 = row(m, 2), r3 = row(m, 3);
    std::vector<Plane> planes;
    push_plane(planes, r3 + r0);
    push_plane(planes, r3 - r0);
    push_plane(planes, r3 + r1);
    push_plane(planes, r3 - r1);
    if (with_near) push_plane(planes, zero_to_one ? r2 : r3 + r2);
    if (with_far) push_plane(planes, r3 - r2);
    return planes;
}

bool outside(const std::vector<Plane>& planes, const Box& box, double tolerance) {
    if (box.empty()) return true;
    for (const Plane& p : planes) {
        // The corner farthest along the normal: if even it is outside, the whole box is.
        const glm::dvec3 v(p.n.x >= 0 ? box.max.x : box.min.x, p.n.y >= 0 ? box.max.y : box.min.y,
                           p.n.z >= 0 ? box.max.z : box.min.z);
        if (p.distance(v) < -tolerance) return true;
    }
    return false;
}

Polyhedron hexahedron(const std::vector<glm::dvec3>& c) {
    static const int kFaces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
    glm::dvec3 centre(0.0);
    for (const glm::dvec3& p : c) centre += p;
    centre /= double(c.size());
    Polyhedron h;
    for (const auto& f : kFaces) {
        std::vector<glm::dvec3> face = {c[size_t(f[0])], c[size_t(f[1])], c[size_t(f[2])], c[size_t(f[3])]};
        h.planes.push_back(face_plane(face, centre));
        h.faces.push_back(std::move(face));
    }
    return h;
}

Polyhedron polyhedron(const Box& box) {
    const auto c = box.corners();
    Polyhedron h = hexahedron(std::vector<glm::dvec3>(c.begin(), c.end()));
    // A flat box's faces through its plane have no inside point off the plane: set the six
    // axis planes exactly instead of from the (possibly zero-area) faces.
    h.planes = {{{1, 0, 0}, -box.min.x}, {{-1, 0, 0}, box.max.x}, {{0, 1, 0}, -box.min.y},
                {{0, -1, 0}, box.max.y}, {{0, 0, 1}, -box.min.z}, {{0, 0, -1}, box.max.z}};
    return h;
}

std::vector<glm::dvec3> intersection_vertices(const Polyhedron& a, const Polyhedron& b, double tolerance) {
    std::vector<glm::dvec3> out;
    auto clip_faces = [&](const Polyhedron& faces_of, const Polyhedron& by) {
        for (const auto& face : faces_of.faces) {
            std::vector<glm::dvec3> poly = face;
            for (const Plane& p : by.planes) {
                if (poly.empty()) break;
                poly = clip(poly, p, tolerance);
            }
            out.insert(out.end(), poly.begin(), poly.end());
        }
    };
    clip_faces(a, b);
    clip_faces(b, a);
    return out;
}

}  // namespace antumbra::shadow
