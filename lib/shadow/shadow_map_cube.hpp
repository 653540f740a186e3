// A cube shadow map of a point light: the block every technique with point lights builds
// on (cubemap; the hybrid's point lights). Its interface, in the order a technique uses it:
//
//   fit_cube_light(light, scene)     near/far fitted to the light's range and the scene
//                                    (CubeLight; range.empty: nothing there can be
//                                    shadowed, draw no map)
//   ensure(gl, resolution, format)   the GL_TEXTURE_CUBE_MAP, six resolution^2 faces
//   render(gl, scene, light, ...)    clears the six faces and fills those asked for (three
//                                    methods, below; cube_face_culling.hpp says which a
//                                    frame needs)
//   bind_for_lookup(gl, unit)        the map with a nearest, non-comparing sampler, for
//                                    kGlslLookupCube (glsl.hpp: filtered receiver-plane tests,
//                                    each texel against its own reference)
//   bind_for_distance_read(gl, ...)  the map with a nearest, non-comparing sampler on
//                                    kUnitCubeDistance and the uniforms kGlslCubeDistance
//                                    reads. For a light-relative point p (world position
//                                    minus the light's), that GLSL gives
//                                      cube_caster_distance(p)  world distance from the light
//                                                               to the nearest caster along
//                                                               p's direction (the far
//                                                               distance where there is none)
//                                      cube_texel_footprint(p)  world size of one texel at p
//
// The map stores distance to the light divided by the far distance (linear, so every face
// stores the same quantity, seamless filtering across face borders compares like with like,
// and precision does not depend on how close the near plane is; see docs/shadowmap.md).
// Three ways to fill it:
//
//   six_passes            one pass per face; instances whose bounds miss a face's frustum
//                         are not drawn into it
//   geometry_fanout       one pass; a geometry shader emits each triangle to every face
//                         whose frustum it may touch (gl_Layer)
//   geometry_invocations  one pass; a geometry shader with invocations = 6, invocation i
//                         emitting the triangle to face i when it may touch it
//
// Faces left out of the mask hold the far distance (read as "no occluder"); the passes are
// named by the faces drawn ("cube_face_+x" each, or "cube_fanout +x-y": the face list).
//
// All three produce the same texels bit for bit: positions are the same float products in
// every stage (`precise`), face projections are exact permutations, and a triangle or
// instance is skipped only when it lies wholly outside one plane of a face (so clipping
// would have removed all of it anyway).
//
// Context rule: every member that takes `gl` runs on the thread where that context is
// current, inside a plugin call's state scope; GL objects live until the map is destroyed
// (with its technique instance).
#pragma once

#include "shadow/bias.hpp"
#include "shadow/caster_geometry.hpp"
#include "shadow/cube_map_array.hpp"
#include "shadow/cube_face_culling.hpp"
#include "shadow/depth_format.hpp"
#include "shadow/glsl.hpp"
#include "shadow/horizon_band.hpp"
#include "shadow/light_space.hpp"
#include "shadow/light_uniforms.hpp"
#include "shadow/shadow_scene.hpp"

#include "gl/objects.hpp"
#include "gl/profiler.hpp"

#include <antumbra/plugin.h>

#include <array>
#include <memory>
#include <string>

namespace antumbra::shadow {

// The unit bind_for_distance_read uses (the lookup's comparison sampler is on kUnitShadowMap).
constexpr int kUnitCubeDistance = 3;

// GLSL, after build_program's #version. Independent of kGlslLookupCube (its own uniform
// names), so one shader may hold both.
extern const char* const kGlslCubeDistance;
// GLSL: the faces' own coordinates, the ones the fill projects with. For a light-relative
// point p, cube_face_coords(p, f) = (s, t, w): face f's clip x, y and w (its clip z is
// w - near), and cube_face_of(p) the face whose pyramid holds p (the major axis).
// Texel (i, j) of layer f of face_array() holds the ray through
// ((i + 0.5) / resolution * 2 - 1, (j + 0.5) / resolution * 2 - 1) = (s, t) / w.
extern const char* const kGlslCubeFaceCoords;

// GLSL of the distance fill, shared by the cube and the horizon band (horizon_band.hpp):
// the vertex stage's light_relative() (u_light_from_object), and the fragment stage that
// writes distance / far with the offsets (u_far, u_offset_factor, u_offset_units,
// u_curvature); the fragment needs `float texel_angle_along(vec3 w)`, the map's texel in
// radians along light-relative direction w, declared before it.
extern const char* const kGlslLightRelativePosition;
extern const char* const kGlslDistanceFragment;

// Draws one caster instance with a program built from the two above: sets its offset and
// u_light_from_object uniforms for the light at `light_position` and the map's `format`.
void draw_distance_caster(const GladGLContext& gl, GLuint program, CasterGeometry& geometry,
                          const antumbra_scene_data& scene, const antumbra_instance_data& inst,
                          const glm::dvec3& light_position, const BiasSettings& bias, DepthFormat format,
                          gl::PassProfiler& profiler);
// kGlslDistanceFragment's u_curvature for a map of `resolution` texels over a quarter turn.
double distance_curvature_allowance(int resolution);

enum class CubeFillMethod : int { six_passes = 0, geometry_fanout = 1, geometry_invocations = 2 };

struct CubeLight {
    glm::dvec3 position{0.0};
    CubeRange range;
};

// Position and near/far of a point light over `scene`. The map stores distance, so the
// near plane only clips: it comes as close to the light as float clip coordinates allow.
CubeLight fit_cube_light(const antumbra_plugin_light& light, const ShadowScene& scene);

class CubeShadowMap {
public:
    // The screen pass GLSL that reads this map (glsl.hpp).
    static constexpr const char* const& kGlslLookup = kGlslLookupCube;
    // Its per-light uniforms, for a batch of lights (batch_resolve.hpp).
    static inline const std::vector<LightUniform>& kLookupLightUniforms = kLookupCubeLightUniforms;

    // (Re)allocates the cube for this size and format (nothing when unchanged). False with
    // `error` set when GL cannot make it.
    // (Unchanged: nothing, whether the map has its own cube or is a layer of an array.)
    bool ensure(const GladGLContext& gl, int resolution, DepthFormat format, std::string& error);
    // Makes this map cube `layer` of `array` (allocated, of the map's resolution and
    // format), dropping its own texture: texture() becomes a cube view of that layer, so
    // render() draws into it and a batch's screen pass reads it from the array by layer.
    // With `keep_texels` the map's current texels are copied there first (GPU-side,
    // glCopyImageSubData: a cached map joining an array is not re-drawn); without, the
    // layer holds nothing defined until the next render(). The band (if any) stays the
    // map's own. False with `error` when GL cannot attach the view.
    bool use_layer(const GladGLContext& gl, std::shared_ptr<CubeMapArray> array, int layer, bool keep_texels,
                   std::string& error);
    // The array this map is a cube of (nullptr: its own texture), and which cube.
    const CubeMapArray* array() const { return array_.get(); }
    const std::shared_ptr<CubeMapArray>& shared_array() const { return array_; }
    int layer() const { return layer_; }
    // Binds `array` (a map's array()) with the maps' nearest, non-comparing sampler to
    // `unit`, for kGlslLookupCube built with SHADOW_LAYER_ARRAY.
    void bind_array_for_lookup(const GladGLContext& gl, GLuint unit) const;
    // Clears the map and fills the faces in `faces`; records one profiler pass per face
    // drawn (six_passes) or one in all (none when no face is asked for). With `may_cast`
    // (one flag per scene instance, caster_cull.hpp) only instances flagged are drawn.
    // Leaves GL state for the caller's state scope to restore.
    // With `band` (the light just above that receiving plane: nearest_grazing_plane), the
    // horizon band is drawn too (horizon_band.hpp: four more passes over the same casters);
    // without, the band is released. Should the band fail to allocate, the map holds the
    // cube alone and the lookup reads the cube everywhere (what it does for any far light).
    void render(const GladGLContext& gl, const antumbra_scene_data& scene, const CubeLight& light,
                const BiasSettings& bias, CubeFillMethod method, gl::PassProfiler& profiler,
                CubeFaceMask faces = kAllCubeFaces, const std::vector<bool>* may_cast = nullptr,
                const HorizonPlane* band = nullptr);
    // Binds the map with its nearest, non-comparing sampler to `unit`: kGlslLookupCube
    // compares each texel itself (its own reference) and weights them bilinearly.
    void bind_for_lookup(const GladGLContext& gl, GLuint unit) const;
    // When the last render drew a band: binds it to kUnitHorizonBand and sets the band
    // uniforms of `program` (a cube lookup built with kGlslHorizonBandVariant); else nothing.
    void set_band_for_lookup(const GladGLContext& gl, GLuint program) const;
    // Whether the last render drew a horizon band (its lookup needs the single render's
    // program built with kGlslHorizonBandVariant: a batch's has no band, resolve_alone).
    bool has_band() const { return band_drawn_; }
    // Binds the map with a nearest, non-comparing sampler to kUnitCubeDistance and sets
    // kGlslCubeDistance's uniforms of `program` for `light` (the light it was drawn for).
    void bind_for_distance_read(const GladGLContext& gl, GLuint program, const CubeLight& light) const;

    // What a texel holds for a caster drawn with BiasMode::constant (no slope term): the
    // caster's distance / far times .x plus .y (the curvature allowance and the constant
    // depth units of kDistanceFragment), clamped to [0, 1]. For a reader that recovers the
    // distance exactly (the hybrid's classification).
    glm::dvec2 stored_distance_constant_bias() const;

    bool allocated() const { return bool(texture_); }
    // The bytes of the storage the map holds (its cube, or the whole array it is a cube
    // of: count that once per storage()) plus its band's, which are its own.
    uint64_t memory_bytes() const;
    uint64_t unshared_bytes() const { return band_.memory_bytes(); }
    const void* storage() const { return array_ ? static_cast<const void*>(array_.get()) : this; }
    GLuint texture() const { return texture_.get(); }
    // The same storage as a GL_TEXTURE_2D_ARRAY of six layers in face order, for a reader
    // that fetches texels of one face by its own coordinates (kGlslCubeFaceCoords) instead
    // of GL's cube lookup. Valid while the map is (until the next ensure() that reallocates).
    GLuint face_array() const { return face_array_.get(); }
    int resolution() const { return resolution_; }
    DepthFormat format() const { return format_; }

private:
    bool build_programs(const GladGLContext& gl, std::string& error);
    void render_faces(const GladGLContext& gl, const antumbra_scene_data& scene, const CubeLight& light,
                      const BiasSettings& bias, CubeFillMethod method, gl::PassProfiler& profiler, CubeFaceMask faces,
                      const std::vector<bool>* may_cast);
    // The instances a render draws: casting, not wholly beyond the far distance, flagged
    // in `may_cast` when given.
    static std::vector<const antumbra_instance_data*> drawn_casters(const antumbra_scene_data& scene,
                                                                    const CubeLight& light,
                                                                    const std::vector<bool>* may_cast);
    // kDistanceFragment's u_curvature: a texel's distance from the one nearest the light on
    // a plane facing it, relative (two texels' worth, diagonally).
    double curvature_allowance() const;
    void draw_instance(const GladGLContext& gl, GLuint program, const antumbra_scene_data& scene,
                       const antumbra_instance_data& inst, const CubeLight& light, const BiasSettings& bias,
                       gl::PassProfiler& profiler);

    // Attaches texture_ (the cube) and makes face_array_, its six faces from `first_face`
    // of `storage` (texture_ itself, or the array) as a 2D array.
    bool make_views(const GladGLContext& gl, GLuint storage, int first_face, std::string& error);

    gl::Texture texture_;  // its own cube, or a cube view of layer_ of array_
    gl::Texture face_array_;
    std::shared_ptr<CubeMapArray> array_;
    int layer_ = -1;
    HorizonBandMap band_;
    bool band_drawn_ = false;
    gl::Framebuffer fbo_;
    gl::Sampler nearest_;
    std::array<gl::Program, 3> programs_;  // by CubeFillMethod
    CasterGeometry geometry_;
    int resolution_ = 0;
    DepthFormat format_ = DepthFormat::depth32f;
};

}  // namespace antumbra::shadow
