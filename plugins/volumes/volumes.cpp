// `volumes`: exact hard shadows by stencil shadow volumes, counted in the host's own
// depth-stencil attachment. Two constructions (per-triangle volumes from a geometry shader,
// as the thesis did; silhouette-edge volumes from the library's edge multiplicities, found
// by compute passes) and three ways to count (z-pass, z-fail, or per instance whichever is
// exact and cheaper). docs/volumes.md gives the argument for why the count is exact on open,
// non-manifold and inconsistently wound meshes, and the measured cost.
#include "cast_triangles.hpp"
#include "frame_geometry.hpp"
#include "programs.hpp"
#include "shaders.hpp"
#include "silhouettes.hpp"

#include "plugin/negotiation.hpp"
#include "plugin/technique_base.hpp"
#include "shadow/screen_frame.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <optional>
#include <vector>

namespace {

using namespace antumbra::volumes;
namespace s = antumbra::volumes::shaders;

enum Construction { kPerTriangle = 0, kSilhouette = 1 };
enum Counting { kZPass = 0, kZFail = 1, kAutomatic = 2 };
// Stable parameter ids (the get/set keys), with the type each is read as.
constexpr antumbra::plugin::Param<Construction> kConstructionId{1};
constexpr antumbra::plugin::Param<Counting> kCountingId{2};

const char* const kConstructionLabels[] = {"per_triangle", "silhouette"};
const char* const kCountingLabels[] = {"z_pass", "z_fail", "automatic"};
const double kConstructionSweep[] = {kPerTriangle, kSilhouette};
const double kCountingSweep[] = {kZPass, kZFail, kAutomatic};

const antumbra_param_info kParams[] = {
    antumbra::plugin::param_enum(kConstructionId, "construction",
                                 "How volumes are built: one per triangle by a geometry shader (the thesis's "
                                 "baseline), or from silhouette edges with multiplicities (compute shaders)",
                                 kConstructionLabels, kSilhouette, ANTUMBRA_PARAM_SWEEP, kConstructionSweep),
    antumbra::plugin::param_enum(kCountingId, "counting",
                                 "How the stencil counts: z-pass (wrong where the eye is inside a volume), z-fail "
                                 "(capped, always exact), or automatic: z-fail only for instances whose volume can "
                                 "reach the eye",
                                 kCountingLabels, kAutomatic, ANTUMBRA_PARAM_SWEEP, kCountingSweep),
};

// How far (in window depth) near caps are pushed behind the surfaces they are made of:
// about 170 steps of a 24-bit depth buffer, far more than float rounding between the
// host's transform and ours, and harmless at any size (frame_geometry / shaders explain).
constexpr float kCapNudgeWindow = 1e-5f;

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

class ShadowVolumes final : public antumbra::plugin::Technique {
public:
    using Technique::Technique;

protected:
    antumbra_status prepare(const antumbra_call& call) override {
        bool issued = false;
        const antumbra_status st = prepare_volumes(call, issued);
        if (st == ANTUMBRA_OK && !issued && call.stats) call.stats->cached = 1;
        return st;
    }

    antumbra_status render(const antumbra_call& call) override {
        bool issued = false;
        if (antumbra_status st = prepare_volumes(call, issued)) return st;
        const antumbra_plugin_frame& frame = *call.frame;
        const DepthConvention depth = depth_convention(frame);
        if (antumbra_status st = light_reach_pass(call)) return st;
        if (call.light->desc.flags & ANTUMBRA_LIGHT_NO_SHADOWS) return ANTUMBRA_OK;

        const std::vector<InstancePlan> plans = plan(call, depth);
        if (plans.empty()) return ANTUMBRA_OK;
        if (antumbra_status st = bind_output(frame, true)) return st;
        const uint32_t bits = counting_bits(frame.stencil_mask);
        gl().BindVertexArray(empty_vao_.get());
        volume_state(depth);

        profiler().begin_pass("volumes");
        gl().StencilMask(bits);
        const GLint zero = 0;
        gl().ClearBufferiv(GL_STENCIL, 0, &zero);  // only the counting bits, only in the viewport
        profiler().count_draw();
        gl().Enable(GL_STENCIL_TEST);
        gl().StencilFunc(GL_ALWAYS, 0, bits);
        draw_volumes(call, plans, depth, false);
        profiler().end_pass();

        if (call.stats && (call.stats->flags & ANTUMBRA_STATS_SAMPLES)) {
            // The counting pass's samples are only those that changed the count; this pass
            // draws the same volumes with every test off to count every fragment they cost.
            profiler().begin_pass("volume_fill");
            gl().Disable(GL_DEPTH_TEST);
            gl().Disable(GL_STENCIL_TEST);
            gl().StencilMask(0);
            draw_volumes(call, plans, depth, true);
            profiler().end_pass();
        }

        resolve_pass(depth, bits);
        return ANTUMBRA_OK;
    }

    uint64_t gpu_memory() const override { return lists_.gpu_bytes() + silhouettes_.gpu_bytes(); }

private:
    antumbra_status ensure_resources() {
        if (programs_) return ANTUMBRA_OK;
        std::string error;
        if (!programs_.build(gl(), error)) return fail(ANTUMBRA_ERROR_GL, "volumes: " + error);
        empty_vao_ = antumbra::gl::make_vertex_array(gl());
        return ANTUMBRA_OK;
    }

    static Construction construction(const antumbra_call& call) {
        return antumbra::plugin::param(call, kConstructionId);
    }
    static Counting counting(const antumbra_call& call) {
        return antumbra::plugin::param(call, kCountingId);
    }

    // What depends on the light and the casters only (not on the camera): the per-mesh
    // triangle lists and, for silhouettes, the extraction. Skipped when nothing changed.
    antumbra_status prepare_volumes(const antumbra_call& call, bool& issued) {
        if (antumbra_status st = ensure_resources()) return st;
        if (call.light->desc.flags & ANTUMBRA_LIGHT_NO_SHADOWS) return ANTUMBRA_OK;
        const antumbra_scene_data& scene = *call.scene;
        if (scene.uid != lists_scene_ || scene.geometry_generation != lists_generation_) {
            lists_.forget_missing(scene.uid, scene);
            lists_scene_ = scene.uid;
            lists_generation_ = scene.geometry_generation;
        }
        for (uint32_t i = 0; i < scene.instance_count; ++i) {
            if (scene.instances[i].flags & ANTUMBRA_INSTANCE_NO_CAST) continue;
            bool built = false;
            lists_.get(gl(), scene.uid, scene.meshes[scene.instances[i].mesh_index], &built);
            issued = issued || built;
        }
        if (construction(call) != kSilhouette) return ANTUMBRA_OK;
        const ExtractionKey key{scene.uid, scene.geometry_generation, call.light->id, call.light->generation};
        if (extracted_ && *extracted_ == key) return ANTUMBRA_OK;
        silhouettes_.extract(gl(), profiler(), programs_, lists_, call);
        extracted_ = key;
        issued = true;
        return ANTUMBRA_OK;
    }

    // Visibility 1 where the light reaches (and on the background), 0 outside a spot's cone
    // or beyond the range; the volumes then clear what is shadowed.
    antumbra_status light_reach_pass(const antumbra_call& call) {
        const antumbra_plugin_frame& frame = *call.frame;
        const antumbra_plugin_light_desc& light = call.light->desc;
        if (antumbra_status st = bind_output(frame, false)) return st;
        profiler().begin_pass("light");
        const bool spot = light.type == ANTUMBRA_LIGHT_SPOT;
        const bool ranged = light.type != ANTUMBRA_LIGHT_DIRECTIONAL && light.range > 0.0;
        if (!spot && !ranged) {
            const GLfloat lit[4] = {1.0f, 1.0f, 1.0f, 1.0f};
            gl().ClearBufferfv(GL_COLOR, 0, lit);
            profiler().count_draw();
            profiler().end_pass();
            return ANTUMBRA_OK;
        }
        GLint mode = GL_DEPTH_COMPONENT;
        gl().GetTextureParameteriv(frame.depth_texture, GL_DEPTH_STENCIL_TEXTURE_MODE, &mode);
        if (mode != GL_DEPTH_COMPONENT) {
            profiler().end_pass();
            return fail(ANTUMBRA_ERROR_MISSING_TARGET,
                        "volumes: frame->depth_texture samples its stencil (GL_DEPTH_STENCIL_TEXTURE_MODE is "
                        "GL_STENCIL_INDEX); the spot cone and range need its depth");
        }
        const glm::dmat4 view = to_dmat4(frame.view);
        const GLuint program = programs_.light.get();
        const glm::vec3 light_view(view * glm::dvec4(light.position[0], light.position[1], light.position[2], 1.0));
        const glm::vec3 axis_view(glm::normalize(
            glm::dvec3(view * glm::dvec4(light.direction[0], light.direction[1], light.direction[2], 0.0))));
        screen_frame_.bind(gl(), program, frame);
        gl().ProgramUniform3fv(program, s::kLightView, 1, glm::value_ptr(light_view));
        gl().ProgramUniform3fv(program, s::kSpotAxis, 1, glm::value_ptr(axis_view));
        gl().ProgramUniform1f(program, s::kCosSpot, spot ? float(std::cos(light.spot_angle)) : -2.0f);
        gl().ProgramUniform1f(program, s::kRange, ranged ? float(light.range) : 0.0f);
        gl().UseProgram(program);
        gl().BindVertexArray(empty_vao_.get());
        gl().DrawArrays(GL_TRIANGLES, 0, 3);
        profiler().count_draw(1);
        profiler().end_pass();
        return ANTUMBRA_OK;
    }

    std::vector<InstancePlan> plan(const antumbra_call& call, const DepthConvention& depth) {
        const antumbra_scene_data& scene = *call.scene;
        const antumbra_plugin_frame& frame = *call.frame;
        const antumbra_plugin_light_desc& light = call.light->desc;
        const glm::dmat4 view = to_dmat4(frame.view);
        const glm::dmat4 projection = to_dmat4(frame.projection);
        const bool perspective = !is_orthographic(projection);
        const EyeRegion eye = eye_region(view, projection, depth);
        const Counting mode = counting(call);
        const bool silhouette = construction(call) == kSilhouette;
        std::vector<InstancePlan> plans;
        for (uint32_t i = 0; i < scene.instance_count; ++i) {
            const antumbra_instance_data& inst = scene.instances[i];
            if (inst.flags & ANTUMBRA_INSTANCE_NO_CAST) continue;
            const antumbra_mesh_data& mesh = scene.meshes[inst.mesh_index];
            const CastTriangles::List& list = lists_.get(gl(), scene.uid, mesh);
            if (list.count == 0) continue;
            const Silhouettes::Volume* volume = silhouette ? silhouettes_.find(inst.id) : nullptr;
            if (silhouette && !volume) continue;  // nothing casts (never extracted)
            const glm::dmat4 model = to_dmat4(inst.model);
            const glm::dmat4 model_view = view * model;
            const glm::dvec3 lo(inst.world_min[0], inst.world_min[1], inst.world_min[2]);
            const glm::dvec3 hi(inst.world_max[0], inst.world_max[1], inst.world_max[2]);
            InstancePlan p{};
            p.instance = &inst;
            p.mesh = &mesh;
            p.list = &list;
            p.volume = volume;
            p.model_view = glm::mat4(model_view);
            p.light = light_in_object_space(light, model);
            p.all_faces = volume ? volume->all_faces : casts_with_all_faces(mesh, inst, light);
            p.mirrored = glm::determinant(glm::dmat3(model_view)) < 0.0;
            // Without a perspective projection the counting ray does not start at an eye, and
            // vertices at infinity do not rasterize as volumes: z-fail with finite volumes.
            p.z_fail = mode == kZFail || (mode == kAutomatic && (!perspective || eye_may_be_in_shadow_of(eye, light, lo, hi)));
            p.extrusion = perspective ? 0.0f : float(finite_extrusion_length(model, scene.world_min, scene.world_max));
            plans.push_back(p);
        }
        return plans;
    }

    // Depth test against the host depth without writing it, nothing clipped at the near or
    // far plane (depth clamp), the host's clip convention, both faces, no colour.
    void volume_state(const DepthConvention& depth) {
        gl().ClipControl(GL_LOWER_LEFT, depth.zero_to_one ? GL_ZERO_TO_ONE : GL_NEGATIVE_ONE_TO_ONE);
        gl().Enable(GL_DEPTH_CLAMP);
        gl().Enable(GL_DEPTH_TEST);
        gl().DepthMask(GL_FALSE);
        gl().Disable(GL_CULL_FACE);
        gl().ColorMaski(0, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    }

    // Front faces of a volume are where a ray enters it. z-pass counts entries minus exits in
    // front of the surface; z-fail counts exits minus entries behind it, written here as
    // "depth passes with the reversed test" so the pass's samples are the count's changes.
    void counting_state(bool z_fail, bool mirrored, const DepthConvention& depth) {
        GLenum front = z_fail ? GL_DECR_WRAP : GL_INCR_WRAP;
        GLenum back = z_fail ? GL_INCR_WRAP : GL_DECR_WRAP;
        if (mirrored) std::swap(front, back);
        gl().StencilOpSeparate(GL_FRONT, GL_KEEP, GL_KEEP, front);
        gl().StencilOpSeparate(GL_BACK, GL_KEEP, GL_KEEP, back);
        if (z_fail)
            gl().DepthFunc(depth.reversed ? GL_LEQUAL : GL_GEQUAL);
        else
            gl().DepthFunc(depth.reversed ? GL_GREATER : GL_LESS);
    }

    void set_volume_uniforms(GLuint program, const InstancePlan& p, const glm::mat4& projection, float nudge) {
        gl().ProgramUniformMatrix4fv(program, s::kModelView, 1, GL_FALSE, glm::value_ptr(p.model_view));
        gl().ProgramUniformMatrix4fv(program, s::kProjection, 1, GL_FALSE, glm::value_ptr(projection));
        gl().ProgramUniform4fv(program, s::kLight, 1, glm::value_ptr(p.light));
        gl().ProgramUniform1f(program, s::kCapNudge, nudge);
        gl().ProgramUniform1ui(program, s::kAllFaces, p.all_faces ? 1u : 0u);
        gl().ProgramUniform1f(program, s::kExtrusion, p.extrusion);
    }

    void draw_volumes(const antumbra_call& call, const std::vector<InstancePlan>& plans, const DepthConvention& depth,
                      bool probe) {
        const glm::mat4 projection(to_dmat4(call.frame->projection));
        const float nudge = (depth.reversed ? -1.0f : 1.0f) * (depth.zero_to_one ? 1.0f : 2.0f) * kCapNudgeWindow;
        const bool directional = call.light->desc.type == ANTUMBRA_LIGHT_DIRECTIONAL;
        for (const InstancePlan& p : plans) {
            if (!probe) counting_state(p.z_fail, p.mirrored, depth);
            const bool to_one_point = directional && p.extrusion == 0.0f;
            gl().BindBufferBase(GL_SHADER_STORAGE_BUFFER, s::kPositions, p.mesh->position_buffer);
            gl().BindBufferBase(GL_SHADER_STORAGE_BUFFER, s::kIndices, p.mesh->index_buffer);
            gl().BindBufferBase(GL_SHADER_STORAGE_BUFFER, s::kTriangles, p.list->triangles.get());
            if (p.volume) {
                const GLuint sides = programs_.sides.get();
                set_volume_uniforms(sides, p, projection, nudge);
                gl().ProgramUniform1ui(sides, s::kVerticesPerRecord, to_one_point ? 3u : 6u);
                gl().UseProgram(sides);
                gl().BindBufferBase(GL_SHADER_STORAGE_BUFFER, s::kEdges, p.mesh->edge_buffer);
                gl().BindBufferBase(GL_SHADER_STORAGE_BUFFER, s::kRecords, p.volume->records.get());
                gl().BindBuffer(GL_DRAW_INDIRECT_BUFFER, p.volume->commands.get());
                const GLintptr command = to_one_point ? kThreeVerticesCommand : kSixVerticesCommand;
                gl().DrawArraysIndirect(GL_TRIANGLES, reinterpret_cast<const void*>(command));
                profiler().count_draw(call.stats ? indirect_triangles(*p.volume, command) : 0);
                if (p.z_fail) {
                    const GLuint caps = programs_.caps.get();
                    set_volume_uniforms(caps, p, projection, nudge);
                    gl().UseProgram(caps);
                    gl().BindBufferBase(GL_SHADER_STORAGE_BUFFER, s::kCapRecordsIn, p.volume->caps.get());
                    const GLuint instances = to_one_point ? 1u : 2u;  // far caps collapse to a point
                    gl().NamedBufferSubData(p.volume->commands.get(), kCapsInstanceCount, sizeof instances, &instances);
                    gl().DrawArraysIndirect(GL_TRIANGLES, reinterpret_cast<const void*>(kCapsCommand));
                    profiler().count_draw(call.stats ? indirect_triangles(*p.volume, kCapsCommand) * instances : 0);
                }
            } else {
                const GLuint triangles = programs_.triangles.get();
                set_volume_uniforms(triangles, p, projection, nudge);
                gl().ProgramUniform1ui(triangles, s::kWithCaps, p.z_fail ? 1u : 0u);
                gl().UseProgram(triangles);
                gl().DrawArrays(GL_TRIANGLES, 0, GLsizei(p.list->count * 3));
                profiler().count_draw(p.list->count);
            }
        }
    }

    // Statistics only: how many triangles (per instance) an indirect draw submits (a read-back).
    uint64_t indirect_triangles(const Silhouettes::Volume& volume, GLintptr command) {
        GLuint vertices = 0;
        gl().GetNamedBufferSubData(volume.commands.get(), command, sizeof vertices, &vertices);
        return vertices / 3u;
    }

    // 0 where the count is not zero (modulo 2^bits), on every pixel the host drew.
    void resolve_pass(const DepthConvention& depth, uint32_t bits) {
        profiler().begin_pass("resolve");
        gl().Enable(GL_DEPTH_TEST);
        gl().DepthFunc(depth.reversed ? GL_LESS : GL_GREATER);  // the far-plane triangle vs. the host depth
        gl().Enable(GL_STENCIL_TEST);
        gl().StencilMask(0);
        gl().StencilFunc(GL_NOTEQUAL, 0, bits);
        gl().StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        gl().ColorMaski(0, GL_TRUE, GL_FALSE, GL_FALSE, GL_FALSE);
        const GLuint program = programs_.resolve.get();
        gl().ProgramUniform1f(program, s::kFarNdc, depth.far_ndc);
        gl().UseProgram(program);
        gl().DrawArrays(GL_TRIANGLES, 0, 3);
        profiler().count_draw(1);
        profiler().end_pass();
    }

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
    antumbra::gl::VertexArray empty_vao_;
    antumbra::shadow::ScreenFrame screen_frame_;  // the host depth for the light pass
    CastTriangles lists_;
    uint64_t lists_scene_ = 0, lists_generation_ = 0;
    Silhouettes silhouettes_;
    std::optional<ExtractionKey> extracted_;
};

const antumbra::plugin::Description kDescription = {
    "volumes",
    "Stencil shadow volumes: exact hard shadows, per-triangle or silhouette volumes, z-pass, z-fail or automatic.",
    "1.0.0",
    ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_DIRECTIONAL) | ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_SPOT) |
        ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_POINT),
    ANTUMBRA_OUTPUT_VISIBILITY,
    ANTUMBRA_TECHNIQUE_EXACT | ANTUMBRA_TECHNIQUE_NEEDS_STENCIL,
    kParams,
};

}  // namespace

ANTUMBRA_PLUGIN(ShadowVolumes, kDescription)
