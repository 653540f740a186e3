// lib/shadow caster_cull: a caster is left out of an area light's maps only when a face of
// its box separates it from the whole light and every receiver (no GL).
#include <catch2/catch.hpp>

#include "shadow/caster_cull.hpp"

using antumbra::shadow::Box;
using antumbra::shadow::casters_that_may_shadow;
using antumbra::shadow::ShadowScene;

namespace {

Box box(glm::dvec3 lo, glm::dvec3 hi) {
    Box b;
    b.add(lo);
    b.add(hi);
    return b;
}

const Box kFloor = box({-5, 0, -5}, {5, 0, 5});        // flat: a plane at y = 0
const Box kModel = box({-1, 0, -1}, {1, 2, 1});        // standing on it
const Box kLightAbove = box({-0.5, 3.9, -0.5}, {0.5, 4.1, 0.5});

}  // namespace

TEST_CASE("caster cull: a floor under a lit scene casts on nothing; the model on it does", "[arealight][cull]") {
    ShadowScene s;
    s.add(kFloor, true, true);
    s.add(kModel, true, true);
    const std::vector<bool> may = casters_that_may_shadow(s, kLightAbove);
    REQUIRE(may.size() == 2);
    CHECK_FALSE(may[0]);
    CHECK(may[1]);
}

TEST_CASE("caster cull: the floor stays where it can shadow something", "[arealight][cull]") {
    SECTION("a receiver reaching below the floor") {
        ShadowScene s;
        s.add(kFloor, true, true);
        s.add(box({2, -1, 2}, {3, 0.5, 3}), false, true);
        CHECK(casters_that_may_shadow(s, kLightAbove)[0]);
    }
    SECTION("a light reaching the floor's plane") {
        ShadowScene s;
        s.add(kFloor, true, true);
        s.add(kModel, true, true);
        CHECK(casters_that_may_shadow(s, box({6, -0.1, 0}, {7, 0.1, 1}))[0]);
    }
    SECTION("a thick slab that receives can shadow its own lower part") {
        ShadowScene s;
        s.add(box({-5, -0.5, -5}, {5, 0, 5}), true, true);
        CHECK(casters_that_may_shadow(s, kLightAbove)[0]);
        ShadowScene t;  // the same slab receiving nothing, under a model: out
        t.add(box({-5, -0.5, -5}, {5, 0, 5}), true, false);
        t.add(kModel, true, true);
        CHECK_FALSE(casters_that_may_shadow(t, kLightAbove)[0]);
    }
    SECTION("the model itself, whatever the light") {
        ShadowScene s;
        s.add(kFloor, true, true);
        s.add(kModel, true, true);
        for (const Box& light : {kLightAbove, box({4, 1, 0}, {4.2, 1.2, 0.2}), box({0, 5, 4}, {1, 6, 5})})
            CHECK(casters_that_may_shadow(s, light)[1]);
    }
}

TEST_CASE("caster cull: a wall with the light and every receiver in front of it is out", "[arealight][cull]") {
    ShadowScene s;
    s.add(box({-3, 0, -5}, {-3, 4, 5}), true, true);  // flat in x
    s.add(kFloor, true, true);                         // reaches x = -5, behind the wall
    s.add(kModel, true, true);
    const Box light = box({2, 3, 0}, {2.5, 3.5, 0.5});
    CHECK(casters_that_may_shadow(s, light)[0]);       // the floor's far part is behind it
    ShadowScene t;
    t.add(box({-3, 0, -5}, {-3, 4, 5}), true, true);
    t.add(box({-3, 0, -5}, {5, 0, 5}), true, true);    // a floor ending at the wall
    t.add(kModel, true, true);
    const std::vector<bool> may = casters_that_may_shadow(t, light);
    CHECK_FALSE(may[0]);
    CHECK_FALSE(may[1]);  // and that floor, under the light, shadows nothing either
    CHECK(may[2]);
    // Not casting: never flagged.
    ShadowScene u;
    u.add(kModel, false, true);
    CHECK_FALSE(casters_that_may_shadow(u, light)[0]);
}
