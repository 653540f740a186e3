// The culling geometry never answers "no" where a shadow could be: random boxes, and
// segments from random points of a light box to random points of a receiver box; every
// caster box that a segment passes through must meet the shaft. And the answers that save
// work do come: boxes well away from the hull are refused.
#include <catch2/catch.hpp>

#include "core/cull_geometry.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <random>

using antumbra::core::cull::Box;
using antumbra::core::cull::Frustum;
using antumbra::core::cull::Reach;
using antumbra::core::cull::Shaft;

namespace {

Box random_box(std::mt19937& rng, double extent, double max_size) {
    std::uniform_real_distribution<double> at(-extent, extent), size(0.0, max_size);
    Box b;
    for (int k = 0; k < 3; ++k) {
        b.lo[k] = at(rng);
        b.hi[k] = b.lo[k] + size(rng);
    }
    return b;
}

std::array<double, 3> random_point(std::mt19937& rng, const Box& b) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    return {b.lo[0] + u(rng) * (b.hi[0] - b.lo[0]), b.lo[1] + u(rng) * (b.hi[1] - b.lo[1]),
            b.lo[2] + u(rng) * (b.hi[2] - b.lo[2])};
}

// Whether the segment p-q passes through box c (slab test).
bool segment_hits(const std::array<double, 3>& p, const std::array<double, 3>& q, const Box& c) {
    double t0 = 0.0, t1 = 1.0;
    for (int k = 0; k < 3; ++k) {
        const double d = q[k] - p[k];
        if (std::abs(d) < 1e-15) {
            if (p[k] < c.lo[k] || p[k] > c.hi[k]) return false;
            continue;
        }
        double a = (c.lo[k] - p[k]) / d, b = (c.hi[k] - p[k]) / d;
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
        if (t0 > t1) return false;
    }
    return true;
}

}  // namespace

TEST_CASE("a shaft holds every segment between its two boxes", "[cull]") {
    std::mt19937 rng(7);
    size_t hits = 0, refused = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const Box light = trial % 3 == 0 ? Box::point(random_point(rng, random_box(rng, 10, 0)).data())
                                         : random_box(rng, 10, 3);
        const Box receiver = random_box(rng, 10, 6);
        const Shaft shaft = Shaft::between(light, receiver);
        for (int c = 0; c < 40; ++c) {
            const Box caster = random_box(rng, 10, 2);
            bool hit = false;
            for (int s = 0; s < 200 && !hit; ++s) hit = segment_hits(random_point(rng, light), random_point(rng, receiver), caster);
            if (hit) {
                ++hits;
                REQUIRE(shaft.meets(caster));
            } else if (!shaft.meets(caster)) {
                ++refused;
            }
        }
    }
    CHECK(hits > 150);  // enough segments through casters for the REQUIRE above to mean something
    CHECK(refused > 3000);  // the planes refuse boxes the bounding box alone would keep
}

TEST_CASE("a shaft is tighter than the box around both", "[cull]") {
    // Light at the origin, receiver far along +x; a caster off the diagonal inside the
    // union box but outside the hull.
    const double o[3] = {0, 0, 0};
    const double rlo[3] = {10, -1, -1}, rhi[3] = {12, 1, 1};
    const Shaft shaft = Shaft::between(Box::point(o), Box::of(rlo, rhi));
    const double clo[3] = {1, 0.5, 0.5}, chi[3] = {1.2, 0.8, 0.8};  // above the hull near the light
    CHECK_FALSE(shaft.meets(Box::of(clo, chi)));
    const double mlo[3] = {5, -0.1, -0.1}, mhi[3] = {5.2, 0.1, 0.1};  // on the axis
    CHECK(shaft.meets(Box::of(mlo, mhi)));
}

TEST_CASE("frustum: boxes behind the camera or beyond the far plane are outside", "[cull]") {
    const glm::dmat4 view = glm::lookAt(glm::dvec3(0, 0, 5), glm::dvec3(0, 0, 0), glm::dvec3(0, 1, 0));
    for (bool infinite : {false, true}) {
        const glm::dmat4 proj = infinite ? glm::infinitePerspective(0.8, 1.0, 0.1) : glm::perspective(0.8, 1.0, 0.1, 20.0);
        const Frustum f = Frustum::of(glm::value_ptr(view), glm::value_ptr(proj), false);
        CHECK(f.bounded == !infinite);
        const double in_lo[3] = {-1, -1, -1}, in_hi[3] = {1, 1, 1};
        const double behind_lo[3] = {-1, -1, 6}, behind_hi[3] = {1, 1, 7};
        const double far_lo[3] = {-1, -1, -40}, far_hi[3] = {1, 1, -30};
        const double side_lo[3] = {30, -1, -1}, side_hi[3] = {31, 1, 1};
        CHECK(f.meets(Box::of(in_lo, in_hi)));
        CHECK_FALSE(f.meets(Box::of(behind_lo, behind_hi)));
        CHECK(f.meets(Box::of(far_lo, far_hi)) == infinite);
        CHECK_FALSE(f.meets(Box::of(side_lo, side_hi)));
    }
}

TEST_CASE("reach: range sphere, spot cone, the lit side of a rect", "[cull]") {
    antumbra_plugin_light_desc spot{};
    spot.type = ANTUMBRA_LIGHT_SPOT;
    spot.position[1] = 5;
    spot.direction[1] = -1;
    spot.spot_angle = 0.3;
    spot.range = 10;
    const double world_lo[3] = {-100, -100, -100}, world_hi[3] = {100, 100, 100};
    const Reach r = Reach::of(spot, Box::of(world_lo, world_hi));
    const double under_lo[3] = {-0.5, 0, -0.5}, under_hi[3] = {0.5, 0.1, 0.5};
    const double aside_lo[3] = {4, 0, -0.5}, aside_hi[3] = {5, 0.1, 0.5};  // 0.67 rad off the axis
    const double deep_lo[3] = {-0.5, -20, -0.5}, deep_hi[3] = {0.5, -19, 0.5};
    CHECK(r.meets(Box::of(under_lo, under_hi)));
    CHECK_FALSE(r.meets(Box::of(aside_lo, aside_hi)));
    CHECK_FALSE(r.meets(Box::of(deep_lo, deep_hi)));

    antumbra_plugin_light_desc rect{};
    rect.type = ANTUMBRA_LIGHT_AREA_RECT;
    rect.direction[1] = -1;  // shines down
    rect.size[0] = rect.size[1] = 1;
    const Reach q = Reach::of(rect, Box::of(world_lo, world_hi));
    CHECK(q.meets(Box::of(deep_lo, deep_hi)));
    const double above_lo[3] = {-1, 1, -1}, above_hi[3] = {1, 2, 1};
    CHECK_FALSE(q.meets(Box::of(above_lo, above_hi)));
}
