// Area lights (rect, disc, sphere) as shadow techniques see them: the light's frame (the
// ABI's conventions, the same as the reference's: docs/accuracy.md), points spread over
// it by a chosen pattern, and the frustum a map seen from one point of the light needs.
// Shared by the arealight (many maps) and pcss (one map) plugins.
#pragma once

#include "shadow/light_space.hpp"
#include "shadow/shadow_scene.hpp"

#include <antumbra/antumbra.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace antumbra::shadow {

// The light types these helpers handle (a technique's light_types).
constexpr uint32_t kAreaLightTypes = ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_AREA_RECT) |
                                     ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_AREA_DISC) |
                                     ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_AREA_SPHERE);

struct AreaLight {
    antumbra_light_type type = ANTUMBRA_LIGHT_AREA_RECT;
    glm::dvec3 centre{0.0};
    glm::dvec3 normal{0.0, 0.0, 1.0};  // rect, disc: the emitting side
    glm::dvec3 right{1.0, 0.0, 0.0};   // rect: width axis = cross(up, normal)
    glm::dvec3 up{0.0, 1.0, 0.0};      // rect: height axis
    double width = 1.0, height = 1.0;  // rect: full sizes
    double radius = 0.5;               // disc, sphere
    double range = 0.0;

    static AreaLight from(const antumbra_plugin_light_desc& desc);
    // Radius of the smallest sphere about the centre holding the light.
    double extent() const;
    // A world box holding the whole light (the centre +- extent()).
    Box bounds() const;
};

// How points are spread over the unit square before they are mapped onto the light.
enum class SamplePattern : int { grid = 0, stratified = 1, halton = 2 };
constexpr int kSamplePatternCount = 3;

// `count` points in [0, 1)^2, deterministic for a given (pattern, count, seed):
//   grid        cell centres of a rows x cols grid, rows the largest divisor of count not
//               above sqrt(count) (a prime count gives one row)
//   stratified  one point per cell of the same grid, jittered by a hash of (seed, cell)
//   halton      the Halton sequence in bases 2 and 3 from index 1, Cranley-Patterson
//               rotated by a hash of seed (seed 0: unrotated)
std::vector<glm::dvec2> unit_square_points(SamplePattern pattern, int count, uint32_t seed);

// Reorders `points` (of light_point's parameter square) so that every prefix is spread
// over the light's surface: greedy farthest point first, by the distance between the
// points on the light (from the point nearest the square's centre). Distances on the light,
// not in the square: the sphere's map sends a whole edge of the square to each pole, and
// the square's corners, the first picks there, were two pairs of coincident points at the
// poles (16 of 256 coarse samples of a sphere bunched so that they agreed across
// penumbrae of 0.3-0.7). An adaptive resolve reads a prefix as its coarse estimate; the
// set itself is unchanged.
void order_coarse_first(const AreaLight& light, std::vector<glm::dvec2>& points);

// A point of the light and the normal of its emitting surface there.
struct LightPoint {
    glm::dvec3 position{0.0};
    glm::dvec3 normal{0.0};
};

// Maps unit-square points onto the light uniformly by area, as the reference does: linearly
// onto the rect, with Shirley and Chiu's concentric map onto the disc, z = 1 - 2u,
// phi = 2 pi v onto the sphere.
LightPoint light_point(const AreaLight& light, const glm::dvec2& u);

// Half angles a map's frustum may have: beyond this a perspective map spends its texels on
// the edge of its field of view.
constexpr double kMaxHalfAngle = 1.43;  // about 82 degrees

// The perspective frustum from `origin` that sees every receiver in the half-space
// dot(facing, x - origin) > 0 (facing = 0: all around), through fit_spot: its axis is the
// mean direction to the receivers' box corners (those behind the plane pulled onto it),
// its half angle the widest of them, at most kMaxHalfAngle. Receivers past that angle are
// outside the map (read as lit). `empty` when no receiver lies in front.
LightSpace fit_hemisphere(const ShadowScene& scene, const glm::dvec3& origin, const glm::dvec3& facing, double range,
                          const MapLayout& layout, double min_near_ratio);

}  // namespace antumbra::shadow
