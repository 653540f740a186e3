// The CPU math of the volumes plugin without GL: which stencil bits count, how the depth
// convention is read off the projection, and the conservative test that sends an instance
// to z-fail, on cases whose answer is known by construction.
#include <catch2/catch.hpp>

#include "frame_geometry.hpp"

#include "host/camera.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>

using namespace antumbra::volumes;

namespace {

antumbra_plugin_frame frame_with(const glm::dmat4& view, const glm::dmat4& projection, uint32_t depth_range) {
    antumbra_plugin_frame f{};
    f.struct_size = sizeof f;
    f.depth_range = depth_range;
    std::memcpy(f.view, &view[0][0], sizeof f.view);
    std::memcpy(f.projection, &projection[0][0], sizeof f.projection);
    return f;
}

antumbra_plugin_light_desc point_at(const glm::dvec3& p) {
    antumbra_plugin_light_desc l{};
    l.struct_size = sizeof l;
    l.type = ANTUMBRA_LIGHT_POINT;
    for (int k = 0; k < 3; ++k) l.position[k] = p[k];
    return l;
}

antumbra_plugin_light_desc travelling(const glm::dvec3& d) {
    antumbra_plugin_light_desc l{};
    l.struct_size = sizeof l;
    l.type = ANTUMBRA_LIGHT_DIRECTIONAL;
    const glm::dvec3 n = glm::normalize(d);
    for (int k = 0; k < 3; ++k) l.direction[k] = n[k];
    return l;
}

}  // namespace

TEST_CASE("the counting bits are the lowest contiguous run of the grant", "[geometry]") {
    CHECK(counting_bits(0xFFu) == 0xFFu);
    CHECK(counting_bits(0x0Bu) == 0x03u);
    CHECK(counting_bits(0x01u) == 0x01u);
    CHECK(counting_bits(0x0Fu) == 0x0Fu);
    CHECK(counting_bits(0xFEu) == 0x00u);
    CHECK(counting_bits(0xF7u) == 0x07u);
    CHECK(counting_bits(0xFFFFFFFFu) == 0xFFFFFFFFu);
}

TEST_CASE("the depth convention is read off the projection and the depth range", "[geometry]") {
    using antumbra::host::perspective;
    const glm::dmat4 view(1.0);
    struct Case {
        const char* name;
        glm::dmat4 projection;
        uint32_t depth_range;
        bool zero_to_one, reversed;
        float background, far_ndc, near_ndc;
    };
    glm::dmat4 ortho(1.0);
    ortho[2][2] = -2.0 / 9.0;
    ortho[3][2] = -11.0 / 9.0;
    // A conventional (not reversed) projection used with ZERO_TO_ONE clip control.
    glm::dmat4 forward_zo = perspective(0.8, 1.0, 0.1, 10.0);
    forward_zo[2][2] = -10.0 / 9.9;
    forward_zo[3][2] = -1.0 / 9.9;
    const Case cases[] = {
        {"GL finite", perspective(0.8, 1.0, 0.1, 10.0), ANTUMBRA_DEPTH_NEGATIVE_ONE_TO_ONE, false, false, 1.0f, 1.0f, -1.0f},
        {"GL infinite", perspective(0.8, 1.0, 0.1, 0.0), ANTUMBRA_DEPTH_NEGATIVE_ONE_TO_ONE, false, false, 1.0f, 1.0f, -1.0f},
        {"reversed finite", perspective(0.8, 1.0, 0.1, 10.0, ANTUMBRA_DEPTH_ZERO_TO_ONE), ANTUMBRA_DEPTH_ZERO_TO_ONE, true,
         true, 0.0f, 0.0f, 1.0f},
        {"reversed infinite", perspective(0.8, 1.0, 0.1, 0.0, ANTUMBRA_DEPTH_ZERO_TO_ONE), ANTUMBRA_DEPTH_ZERO_TO_ONE, true,
         true, 0.0f, 0.0f, 1.0f},
        {"forward zero-to-one", forward_zo, ANTUMBRA_DEPTH_ZERO_TO_ONE, true, false, 1.0f, 1.0f, 0.0f},
        {"orthographic", ortho, ANTUMBRA_DEPTH_NEGATIVE_ONE_TO_ONE, false, false, 1.0f, 1.0f, -1.0f},
    };
    for (const Case& c : cases) {
        INFO(c.name);
        const DepthConvention d = depth_convention(frame_with(view, c.projection, c.depth_range));
        CHECK(d.zero_to_one == c.zero_to_one);
        CHECK(d.reversed == c.reversed);
        CHECK(d.background == c.background);
        CHECK(d.far_ndc == c.far_ndc);
        CHECK(d.near_ndc == c.near_ndc);
        CHECK(is_orthographic(c.projection) == (std::string(c.name) == "orthographic"));
    }
}

TEST_CASE("the eye region is the eye and the near-plane rectangle", "[geometry]") {
    const glm::dmat4 view = antumbra::host::look_at({0, 0, 5}, {0, 0, 0});
    const glm::dmat4 projection = antumbra::host::perspective(2.0 * std::atan(0.5), 1.0, 1.0, 100.0);
    const DepthConvention depth = depth_convention(frame_with(view, projection, ANTUMBRA_DEPTH_NEGATIVE_ONE_TO_ONE));
    const EyeRegion r = eye_region(view, projection, depth);
    // Eye at z = 5, near rectangle at z = 4 with half-extent 0.5: centre z = 5 - 4/5; the
    // eye (0.8 away) is farther from it than the corners (sqrt(0.5^2 + 0.5^2 + 0.2^2)).
    CHECK(r.center.z == Approx(4.2).epsilon(1e-9));
    CHECK(r.center.x == Approx(0.0).margin(1e-9));
    CHECK(r.radius == Approx(0.8).epsilon(1e-9));
}

TEST_CASE("an instance goes to z-fail exactly when its shadow can reach the eye region", "[geometry]") {
    EyeRegion eye;
    eye.center = {0.0, 0.0, 0.0};
    eye.radius = 0.1;
    const glm::dvec3 lo(-1.0, 2.0, -1.0), hi(1.0, 2.2, 1.0);  // a slab above the eye
    CHECK(eye_may_be_in_shadow_of(eye, point_at({0.0, 5.0, 0.0}), lo, hi));
    CHECK(eye_may_be_in_shadow_of(eye, travelling({0.0, -1.0, 0.0}), lo, hi));
    // Light beside the slab: its segment to the eye passes outside the slab.
    CHECK_FALSE(eye_may_be_in_shadow_of(eye, point_at({5.0, 1.0, 0.0}), lo, hi));
    CHECK_FALSE(eye_may_be_in_shadow_of(eye, travelling({-1.0, 0.0, 0.0}), lo, hi));
    // A light below the slab casts its shadow away from the eye.
    CHECK_FALSE(eye_may_be_in_shadow_of(eye, point_at({0.0, 1.0, 0.0}), lo, hi));
    CHECK_FALSE(eye_may_be_in_shadow_of(eye, travelling({0.0, 1.0, 0.0}), lo, hi));
    // Missing the box by less than the region's radius counts (conservative); by more, not.
    CHECK(eye_may_be_in_shadow_of(eye, point_at({0.0, 5.0, 0.0}), {0.08, 2.0, -1.0}, {1.0, 2.2, 1.0}));
    CHECK_FALSE(eye_may_be_in_shadow_of(eye, point_at({0.0, 5.0, 0.0}), {0.2, 2.0, -1.0}, {1.0, 2.2, 1.0}));
    // The eye inside the box itself.
    CHECK(eye_may_be_in_shadow_of(eye, point_at({9.0, 9.0, 9.0}), {-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}));
}

TEST_CASE("the light in object space, and whether it may be inside a box", "[geometry]") {
    glm::dmat4 model = glm::translate(glm::dmat4(1.0), glm::dvec3(1.0e4, 0.0, -1.0e4));
    model = glm::scale(model, glm::dvec3(2.0, 2.0, -2.0));  // mirrored
    const glm::vec4 p = light_in_object_space(point_at({1.0e4 + 2.0, 4.0, -1.0e4 + 6.0}), model);
    CHECK(p.w == 1.0f);
    CHECK(p.x == 1.0f);
    CHECK(p.y == 2.0f);
    CHECK(p.z == -3.0f);
    const glm::vec4 d = light_in_object_space(travelling({0.0, -1.0, 0.0}), model);
    CHECK(d.w == 0.0f);
    CHECK(d.y == -0.5f);
    CHECK(light_may_be_inside(point_at({0.5, 0.5, 0.5}), {0, 0, 0}, {1, 1, 1}));
    CHECK_FALSE(light_may_be_inside(point_at({1.5, 0.5, 0.5}), {0, 0, 0}, {1, 1, 1}));
    CHECK_FALSE(light_may_be_inside(travelling({0, -1, 0}), {0, 0, 0}, {1, 1, 1}));
}

TEST_CASE("a finite extrusion leaves the scene from anywhere inside it", "[geometry]") {
    const double lo[3] = {-1.0, 0.0, -2.0}, hi[3] = {3.0, 1.0, 2.0};
    const double diagonal = std::sqrt(16.0 + 1.0 + 16.0);
    CHECK(finite_extrusion_length(glm::dmat4(1.0), lo, hi) >= 2.0 * diagonal * std::sqrt(3.0) - 1e-9);
    // An instance scaled down 10x needs 10x the object-space length.
    const glm::dmat4 small = glm::scale(glm::dmat4(1.0), glm::dvec3(0.1));
    CHECK(finite_extrusion_length(small, lo, hi) >= 10.0 * 2.0 * diagonal);
}
