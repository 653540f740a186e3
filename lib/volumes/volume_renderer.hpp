// Stencil shadow volumes as a building block: what the `volumes` plugin draws over the whole
// viewport, and what the `hybrid` plugin draws only where its shadow map is unsure. It owns
// the per-mesh triangle lists, the per-light silhouette extraction (edge multiplicities),
// the programs, and it draws per-triangle or silhouette volumes with z-pass, z-fail (with
// caps) or per instance the automatic choice, extruded to infinity (or finitely for hosts
// without a perspective projection). The caller owns the framebuffer, the stencil
// function (which bits a count may change where) and the order of the passes; every call
// here is [gl]: the host's context current, inside the plugin's state guard.
#pragma once

#include "volumes/cast_triangles.hpp"
#include "volumes/frame_geometry.hpp"
#include "volumes/programs.hpp"
#include "volumes/silhouettes.hpp"

#include "plugin/screen_frame.hpp"

#include "gl/objects.hpp"
#include "gl/profiler.hpp"

#include <antumbra/plugin.h>

#include <glm/glm.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace antumbra::volumes {

// Parameter values, as both volume plugins label them.
enum Construction { kPerTriangle = 0, kSilhouette = 1 };
enum Counting { kZPass = 0, kZFail = 1, kAutomatic = 2 };

// What every volume technique declares: the lights volumes can be extruded from, exact
// output, and the host's stencil to count in.
constexpr uint32_t kVolumeLightTypes = ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_DIRECTIONAL) |
                                       ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_SPOT) | ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_POINT);
constexpr uint32_t kVolumeTechniqueFlags = ANTUMBRA_TECHNIQUE_EXACT | ANTUMBRA_TECHNIQUE_NEEDS_STENCIL;

// One casting instance as this frame draws it.
struct InstancePlan {
    const antumbra_instance_data* instance;
    const antumbra_mesh_data* mesh;
    const CastTriangles::List* list;
    const Silhouettes::Volume* volume;  // silhouette construction only
    glm::mat4 model_view;
    glm::vec4 light;
    bool all_faces;
    bool mirrored;  // view * model flips handedness: its faces wind the other way on screen
    bool z_fail;
    float extrusion;
};

class VolumeRenderer {
public:
    // Builds the programs on first use; false with `error` when GL refuses one.
    bool ensure_resources(const GladGLContext& gl, std::string& error);

    // What depends on the light and the casters only (not on the camera): the per-mesh
    // triangle lists and, for silhouettes, the extraction. Skipped when nothing changed;
    // `issued` is set when GL work was done.
    void prepare(const GladGLContext& gl, gl::PassProfiler& profiler, const antumbra_call& call,
                 Construction construction, bool& issued);

    // The instances to draw for this camera, each with its counting decided.
    std::vector<InstancePlan> plan(const GladGLContext& gl, const antumbra_call& call, const DepthConvention& depth,
                                   Construction construction, Counting counting);

    // Visibility 1 where the light reaches (and on the background), 0 outside a spot's cone
    // or beyond the range, into the bound output. False with `error` when the depth
    // texture cannot be sampled as depth (the caller reports MISSING_TARGET).
    bool light_reach_pass(const GladGLContext& gl, gl::PassProfiler& profiler, const antumbra_plugin_frame& frame,
                          const antumbra_plugin_light_desc& light, std::string& error);

    // Depth test against the host depth without writing it, nothing clipped at the near or
    // far plane (depth clamp), the host's clip convention, both faces, no colour; binds the
    // empty vertex array the volume stages pull from.
    void begin_volumes(const GladGLContext& gl, const DepthConvention& depth);

    // Draws the volumes of `plans` with each instance's stencil operations and depth test
    // (z-pass: entries minus exits in front of the surface; z-fail: exits minus entries
    // behind it). The stencil function and write mask are the caller's. `probe`: the same
    // geometry with no counting state, for counting every fragment the volumes cost.
    void draw(const GladGLContext& gl, gl::PassProfiler& profiler, const antumbra_call& call,
              const std::vector<InstancePlan>& plans, const DepthConvention& depth, bool probe);

    // Statistics only, when the call asks for samples: the volumes drawn again with every
    // test off in a pass of its own ("volume_fill"), so its samples are every fragment they
    // cost (the counting pass's are only the count's changes); once per scissor box
    // (x, y, width, height) when boxes are given.
    void fill_probe_pass(const GladGLContext& gl, gl::PassProfiler& profiler, const antumbra_call& call,
                         const std::vector<InstancePlan>& plans, const DepthConvention& depth,
                         const std::vector<std::array<GLint, 4>>& scissors = {});

    // 0 in the red channel where the count in `bits` is not zero, on every pixel the host
    // drew (the scissor, if on, limits it).
    void resolve_pass(const GladGLContext& gl, gl::PassProfiler& profiler, const DepthConvention& depth,
                      uint32_t bits);
    // The same draw inside a pass the caller opened (one draw per scissor rectangle).
    void resolve(const GladGLContext& gl, gl::PassProfiler& profiler, const DepthConvention& depth, uint32_t bits);

    const Programs& programs() const { return programs_; }
    const Silhouettes& silhouettes() const { return silhouettes_; }
    uint64_t gpu_bytes() const { return lists_.gpu_bytes() + silhouettes_.gpu_bytes(); }

private:
    void counting_state(const GladGLContext& gl, bool z_fail, bool mirrored, const DepthConvention& depth);
    void set_volume_uniforms(const GladGLContext& gl, GLuint program, const InstancePlan& p,
                             const glm::mat4& projection, float nudge);
    // Statistics only: how many triangles (per instance) an indirect draw submits (a read-back).
    uint64_t indirect_triangles(const GladGLContext& gl, const Silhouettes::Volume& volume, GLintptr command);

    struct ExtractionKey {
        uint64_t scene_uid;
        uint64_t geometry_generation;
        uint32_t light_id;
        uint64_t light_generation;
        bool operator==(const ExtractionKey& o) const {
            return scene_uid == o.scene_uid && geometry_generation == o.geometry_generation &&
                   light_id == o.light_id && light_generation == o.light_generation;
        }
    };

    Programs programs_;
    gl::VertexArray empty_vao_;
    plugin::ScreenFrame screen_frame_;  // the host depth for the light pass
    CastTriangles lists_;
    uint64_t lists_scene_ = 0, lists_generation_ = 0;
    Silhouettes silhouettes_;
    std::optional<ExtractionKey> extracted_;
};

}  // namespace antumbra::volumes
