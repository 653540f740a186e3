// The horizon band of a point light near a receiving plane (issue 17's near-light case,
// docs/reliability.md "The horizon-band map").
//
// A light a height h above a large receiving plane lights that plane at elevation about
// h / R at distance R: 1e-5 rad for h = 1e-4 at R = 10, a twentieth of a cube texel
// (2 / 1024 rad) at the default resolution. Within a texel or two of the light's horizon
// the cube cannot tell a receiver's ray from its neighbours': the horizon falls on a row
// boundary, and gaps under a model that are thinner than a row in elevation are lost.
// The band map resamples only the directions within kBandHalfTexels cube texels of that
// plane's horizon, with rows near h / R:
//
//   nearest_grazing_plane(scene, light, ...)   the receiving plane the light hangs just above,
//                                              when there is one (below), else none
//   HorizonBandMap::render(...)                four flat perspective frusta around the plane's
//                                              normal, one layer each, storing distance / far
//                                              as the cube does
//   HorizonBandMap::bind_for_lookup(...)       kGlslLookupCube, built with
//                                              kGlslHorizonBandVariant, reads the band for
//                                              receivers whose direction lies inside it, the
//                                              cube elsewhere (built without: the cube alone,
//                                              its code and values unchanged)
//
// Layer k looks along forward_k = R^k u around the normal n (u, v = n x u: the plane's
// tangent axes; R a quarter turn), its side axis side_k = R^k v. Texel (i, j) of layer k
// holds the ray forward_k + s side_k + t tan(half) n with s = (i + 0.5) / columns * 2 - 1,
// t = (j + 0.5) / kBandRows * 2 - 1: a row count that is odd puts the middle row's centre
// exactly on the horizon (t = 0, the ray at the light's height parallel to the plane: the
// limit of every receiver ray far away). Columns: the cube's resolution, so the band has
// the cube's azimuth resolution at a face centre.
//
// When is a light near a plane? The receiving triangles in the light's reach are grouped by
// plane; a plane qualifies when the light's height above it is below the band's half-angle
// times the plane's extent (the square root of its area: the size of what it lights at
// grazing), some of it lies within the band's elevation, and it spans at least
// kBandMinSpanTexels of the horizon. Of those, the one with the smallest height over extent
// is taken. A model's silhouette triangles (whose planes pass near any light) are small and
// not coplanar, so they do not qualify; a floor, a wall or a table top with the light a few
// texels of its size above it does.
//
// Context rule: every member that takes `gl` runs on the thread where that context is
// current, inside a plugin call's state scope; GL objects live until the map is destroyed.
#pragma once

#include "shadow/bias.hpp"
#include "shadow/caster_geometry.hpp"
#include "shadow/depth_format.hpp"
#include "shadow/light_space.hpp"

#include "gl/objects.hpp"
#include "gl/profiler.hpp"

#include <antumbra/plugin.h>

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <vector>

namespace antumbra::shadow {

// The band's half-extent in elevation, in cube texels at a face centre (2 / resolution rad).
constexpr double kBandHalfTexels = 4.0;
// Rows over the band's whole extent: odd, so a row is centred on the horizon. At 1024 per
// face: 8 cube texels / 257 = 6.1e-5 rad per row.
constexpr int kBandRows = 257;
// The least a plane must span, seen from the light, to get a band: its extent over its
// farthest distance, in cube texels at a face centre (64: 7 degrees at 1024). The receivers
// the band is for (a floor, a wall, a table top) span hundreds; a curved model's facet whose
// plane happens to pass near the light (the cow's, 0.03 wide at 0.6 from a light 1 above
// the ground) spans some 25, and the cube resolves it.
constexpr double kBandMinSpanTexels = 64.0;
// The texture unit the band is read on by kGlslLookupCube (inside the state scope's range).
constexpr int kUnitHorizonBand = 4;

// The #define line (static) a cube lookup's screen program is built with to read a band
// (ScreenPrograms::get's variant).
extern const char* const kGlslHorizonBandVariant;

// A receiving plane with the light just above it: `normal` points from the plane towards the
// light, `height` is the light's distance from the plane (> 0).
struct HorizonPlane {
    glm::dvec3 normal{0.0, 1.0, 0.0};
    double height = 0.0;
    bool operator==(const HorizonPlane& o) const { return normal == o.normal && height == o.height; }
};

// The plane the band is built around for a point light at `light` (reach `range`, 0 =
// unlimited) over the scene's receiving instances, for a cube of `cube_resolution` per
// face; none when no receiving plane has the light within the band of its extent.
std::optional<HorizonPlane> nearest_grazing_plane(const antumbra_scene_data& scene, const glm::dvec3& light,
                                                  double range, int cube_resolution);

class HorizonBandMap {
public:
    // (Re)allocates the four layers for a cube of this size and format (nothing when
    // unchanged). False with `error` set when GL cannot make it.
    bool ensure(const GladGLContext& gl, int cube_resolution, DepthFormat format, std::string& error);
    // Clears the band and draws `casters` into its four layers around `plane` for the light
    // at `position` with near / far `range` (the cube's); one profiler pass per layer
    // ("horizon_band_0" .. "_3"). Leaves GL state for the caller's state scope to restore.
    void render(const GladGLContext& gl, const antumbra_scene_data& scene, const glm::dvec3& position,
                const CubeRange& range, const HorizonPlane& plane, const BiasSettings& bias,
                const std::vector<const antumbra_instance_data*>& casters, gl::PassProfiler& profiler);
    // Binds the band to kUnitHorizonBand with a nearest sampler and sets kGlslLookupCube's
    // band uniforms of `program` (built with kGlslHorizonBandVariant). The plane is the one
    // last rendered.
    void bind_for_lookup(const GladGLContext& gl, GLuint program) const;

    // Frees the texels (memory_bytes() 0 after) and the framebuffer that holds them (an
    // attachment keeps a deleted texture's storage alive); the program stays built, so a
    // light that moves in and out of a receiver's band does not recompile it.
    void release() {
        fbo_.reset();
        texture_.reset();
        columns_ = 0;
    }

    bool allocated() const { return bool(texture_); }
    uint64_t memory_bytes() const;
    int columns() const { return columns_; }
    // tan of the band's half-extent in elevation at a layer's centre column.
    double half_tan() const;

private:
    bool build_program(const GladGLContext& gl, std::string& error);
    // The clip transform of the layer looking along `forward` (kBandVertex's), for culling.
    glm::dmat4 layer_clip_from_world(const glm::dvec3& forward, const glm::dvec3& side, const glm::dvec3& light,
                                     double near_plane) const;

    gl::Texture texture_;  // GL_TEXTURE_2D_ARRAY, columns x kBandRows x 4
    gl::Framebuffer fbo_;
    gl::Sampler nearest_;
    gl::Program program_;
    CasterGeometry geometry_;
    int columns_ = 0;
    DepthFormat format_ = DepthFormat::depth32f;
    glm::dvec3 normal_{0.0, 1.0, 0.0}, u_{1.0, 0.0, 0.0}, v_{0.0, 0.0, -1.0};
};

}  // namespace antumbra::shadow
