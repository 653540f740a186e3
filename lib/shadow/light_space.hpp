// Light-space matrices for shadow maps, formed in double precision.
//
// Every matrix here maps world coordinates; plugins multiply them with the camera's or an
// instance's matrices in double (e.g. light clip from camera view = view_proj *
// inverse(view)) and convert only the product to float, so scenes far from the origin
// keep their precision. All projections use GL_ZERO_TO_ONE clip depth (the caster pass
// sets glClipControl accordingly); with reversed_depth, depth 1 is the near plane.
#pragma once

#include "shadow/shadow_scene.hpp"

#include <glm/glm.hpp>

#include <array>
#include <vector>

namespace antumbra::shadow {

enum class LightProjection { orthographic, perspective };

struct LightSpace {
    LightProjection projection = LightProjection::orthographic;
    glm::dmat4 view{1.0};       // world -> light view (the light looks down -z)
    glm::dmat4 proj{1.0};       // light view -> light clip (z in [0, w])
    glm::dmat4 view_proj{1.0};  // world -> light clip
    double near_plane = 0.0;    // distances along the light's view axis
    double far_plane = 1.0;
    bool reversed_depth = false;
    int resolution = 1;
    // orthographic: world size of one texel along x and y; perspective: tan of the half
    // field of view (a texel at view distance d is 2 d tan_half / resolution wide).
    double texel_x = 0.0, texel_y = 0.0, tan_half = 0.0;
    bool empty = false;         // no receiver can be lit: the map need not be drawn
    // orthographic (directional): the light-view box the map covers, as start and size per
    // axis (x, y, and depth along the light); what a later fit may keep (fit_directional).
    glm::dvec3 box_start{0.0}, box_size{0.0};
};

// The camera a directional light's frustum is fitted to.
struct CameraFrustum {
    glm::dmat4 view{1.0};
    glm::dmat4 projection{1.0};  // finite or infinite far, any depth convention
    bool zero_to_one = false;    // ANTUMBRA_DEPTH_ZERO_TO_ONE
};

struct MapLayout {
    int resolution = 1024;
    double pad_texels = 1.0;     // margin kept around what must be covered (filter footprint)
    bool reversed_depth = false;
};

// The rotation taking world directions to a light view looking along `direction`, with a
// fixed rule for the up vector (world +y, or +z when the light travels nearly along y).
glm::dmat3 light_rotation(const glm::dvec3& direction);

// What the camera can see of each receiving instance: the vertices of the intersection of
// its bounds with the camera's frustum (cut at the farthest receiver, so an infinite far
// plane is finite), one list per instance that meets the frustum. Their convex hulls hold
// every visible receiver point.
std::vector<std::vector<glm::dvec3>> visible_receiver_hulls(const ShadowScene& scene, const CameraFrustum& camera);

// Orthographic frustum for a directional light travelling along `direction`: tight around
// what the camera can see of the receivers (its frustum clipped to each receiving
// instance's bounds), extended towards the light over every caster whose bounds overlap
// that footprint. Its size is rounded up to steps of 2^(1/8) and its start snapped to whole
// texels, the slack of the rounding split between both sides.
//
// Hysteresis: with `previous` (this light's last fit, e.g. the one its cached map was drawn
// with), the previous frustum is returned unchanged while it still serves: same direction,
// layout and size step on every axis (so the same texel size as a fresh fit: no accuracy is
// given up), and it still holds everything needed with the filter's margin. A small camera
// move then keeps the matrix, and the map stays cached; a move that needs another size or
// leaves the box re-fits.
LightSpace fit_directional(const ShadowScene& scene, const glm::dvec3& direction, const CameraFrustum& camera,
                           const MapLayout& layout, const LightSpace* previous = nullptr);

// Perspective frustum for a spot light: the cone (half angle) inscribed in the map with
// layout.pad_texels to spare, far = the farthest receiver in the cone (at most `range` when
// range > 0), near = the nearest depth along the axis of an instance in the cone (not its
// distance: an off-axis caster is nearer along the axis), at least far * min_near_ratio.
LightSpace fit_spot(const ShadowScene& scene, const glm::dvec3& position, const glm::dvec3& direction,
                    double half_angle, double range, const MapLayout& layout, double min_near_ratio);

// Near and far distances for an omnidirectional (cube) map around a point light.
struct CubeRange {
    double near_plane = 0.0;
    double far_plane = 1.0;
    bool empty = false;
};
CubeRange fit_point(const ShadowScene& scene, const glm::dvec3& position, double range, double min_near_ratio);

// The six cube faces in GL's order (+x, -x, +y, -y, +z, -z): for a light-relative
// direction p, face f has clip position (sign_s * p[axis_s], sign_t * p[axis_t], ., sign_m *
// p[axis_m]), the orientation GL's cube-map lookup expects. Pure permutations and sign
// flips, exact in any precision and in any shader stage.
struct CubeFace {
    int axis_s, axis_t, axis_m;
    double sign_s, sign_t, sign_m;
};
const std::array<CubeFace, 6>& cube_faces();
// World -> clip of face f for a light at `position` with the given near plane (a
// perspective of 90 degrees; z_clip = w - near, so only the near plane clips).
glm::dmat4 cube_face_clip_from_world(int face, const glm::dvec3& position, double near_plane);

}  // namespace antumbra::shadow
