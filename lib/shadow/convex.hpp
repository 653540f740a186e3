// Convex geometry in double precision for fitting light frusta: planes, clip volumes of
// projection matrices, polygon clipping and the vertices of the intersection of two convex
// polyhedra (a camera frustum and an instance's bounds).
#pragma once

#include "shadow/shadow_scene.hpp"

#include <glm/glm.hpp>

#include <vector>

namespace antumbra::shadow {

// The half-space dot(n, p) + d >= 0.
struct Plane {
    glm::dvec3 n{0.0};
    double d = 0.0;
    double distance(const glm::dvec3& p) const { return glm::dot(n, p) + d; }
};

// The planes bounding the clip volume of `clip_from_world` (-w <= x, y <= w and the depth
// planes: 0 <= z <= w with zero_to_one, else -w <= z <= w), normals pointing inwards.
// Degenerate planes (an infinite far plane) are left out.
std::vector<Plane> clip_volume_planes(const glm::dmat4& clip_from_world, bool zero_to_one, bool with_near = true,
                                      bool with_far = true);

// True when the box lies entirely outside one of the planes (so nothing in it is inside).
bool outside(const std::vector<Plane>& planes, const Box& box, double tolerance = 0.0);

// A convex polyhedron as its bounding planes and its faces (each a convex polygon).
struct Polyhedron {
    std::vector<Plane> planes;
    std::vector<std::vector<glm::dvec3>> faces;
};

// A hexahedron from 8 corners indexed like Box::corners() (bit 0: x, bit 1: y, bit 2: z),
// e.g. a view frustum with bit 2 selecting near/far.
Polyhedron hexahedron(const std::vector<glm::dvec3>& corners);
Polyhedron polyhedron(const Box& box);

// Vertices of the intersection of two convex polyhedra (empty when they do not meet).
// Points within `tolerance` of a plane count as inside it, so flat boxes (a ground
// plane's bounds) still intersect.
std::vector<glm::dvec3> intersection_vertices(const Polyhedron& a, const Polyhedron& b, double tolerance);

}  // namespace antumbra::shadow
