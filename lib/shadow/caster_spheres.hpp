// Which receivers some caster may shadow from some point of an area light, per pixel, so a
// screen pass reads the maps only there: elsewhere no segment from the light to the pixel
// meets a caster, and the pixel's visibility is the light's unoccluded conditions alone.
//
// Each drawn caster is bounded by the sphere about its world box (at most kMaxReachCasters;
// more are bounded by one sphere about all of them), the light by the ball about its
// centre holding it (AreaLight::extent). Every segment from p to the light lies in the
// convex hull of p and that ball; p is "in reach" when a caster sphere comes nearer that
// hull than its radius (the exact distance to the hull, then a margin: never out of reach
// when it is in). The margin covers the receiver offset a lookup moves p by (bias.hpp),
// a few texels.
//
// kGlslCasterReach declares bool in_casters_reach(vec3 p) (view space) and its uniforms;
// it depends on no other shared GLSL.
#pragma once

#include "shadow/shadow_scene.hpp"

#include "gl/objects.hpp"

#include <antumbra/plugin.h>

#include <glm/glm.hpp>

#include <vector>

namespace antumbra::shadow {

constexpr int kMaxReachCasters = 32;

extern const char* const kGlslCasterReach;

struct CasterReach {
    glm::dvec3 light_centre{0.0};  // world
    double light_radius = 0.0;
    // World size of a texel per unit distance from the light (2 tan(half angle) /
    // resolution, the widest of the maps) times the receiver offset in texels.
    double offset_per_distance = 0.0;
};

// Sets the reach uniforms of `program` (current or not) for the casting instances of
// `scene` flagged in `may_cast` (every casting instance when it is empty), in the camera's
// view space.
void set_caster_reach(const GladGLContext& gl, GLuint program, const antumbra_scene_data& scene,
                      const std::vector<bool>& may_cast, const CasterReach& reach, const glm::dmat4& camera_view);

}  // namespace antumbra::shadow
