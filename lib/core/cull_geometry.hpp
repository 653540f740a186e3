// The conservative geometry light culling is built from (double precision, world space):
// boxes, the camera frustum, a light's reach, and the shaft between a light and a receiver
// (Haines & Wallace 1991: the convex hull of two boxes, bounded by the box around both and
// the planes through their matching edges). Every test answers "may intersect": a false
// "yes" only costs work, a false "no" would drop a shadow, so ties and degenerate input
// answer yes.
#pragma once

#include <antumbra/plugin.h>

#include <array>
#include <vector>

namespace antumbra::core::cull {

struct Box {
    std::array<double, 3> lo{1, 1, 1}, hi{-1, -1, -1};  // empty by default (lo > hi)
    bool empty() const { return lo[0] > hi[0] || lo[1] > hi[1] || lo[2] > hi[2]; }
    static Box of(const double lo[3], const double hi[3]);
    static Box point(const double p[3]);
    void add(const std::array<double, 3>& p);
    void add(const Box& b);
    Box clipped(const Box& b) const;  // the intersection (empty when they do not meet)
    bool meets(const Box& b) const;
    std::array<double, 3> centre() const;
    double diagonal() const;
};

// A plane n.x <= d bounds the inside.
struct Plane {
    std::array<double, 3> n{};
    double d = 0.0;
};

// True unless the whole box lies strictly outside the plane.
bool box_inside_or_crossing(const Box& b, const Plane& p);

// The camera's view volume from view and projection (either depth convention, finite or
// infinite far plane, perspective or orthographic).
struct Frustum {
    std::vector<Plane> planes;   // up to 6; a degenerate plane (an infinite far) is dropped
    Box bounds;                  // the box around its corners; unbounded when the far is infinite
    bool bounded = false;
    static Frustum of(const double view[16], const double projection[16], bool zero_to_one);
    bool meets(const Box& b) const;
};

// Where a light can light anything: the box that holds it, and a finer test.
struct Reach {
    antumbra_plugin_light_desc light{};
    Box bounds;                  // unbounded (the whole world box) for unlimited lights
    bool bounded = false;
    static Reach of(const antumbra_plugin_light_desc& light, const Box& world);
    bool meets(const Box& b) const;
    // The part of space the light's rays start from: its position, its emitter's box, or
    // for a directional light a box beyond `world` against the light's direction.
    Box source(const Box& world) const;
};

// The convex hull of two boxes, approximated from outside.
struct Shaft {
    Box bounds;
    std::vector<Plane> planes;
    static Shaft between(const Box& a, const Box& b);
    bool meets(const Box& c) const;
};

}  // namespace antumbra::core::cull
