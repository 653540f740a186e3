#include "volumes/volume_renderer.hpp"

#include "volumes/shaders.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <utility>

namespace antumbra::volumes {

namespace s = shaders;

namespace {
// How far (in window depth) near caps are pushed behind the surfaces they are made of:
// about 170 steps of a 24-bit depth buffer, far more than float rounding between the
// host's transform and ours, and harmless at any size (frame_geometry / shaders explain).
constexpr float kCapNudgeWindow = 1e-5f;
}  // namespace

bool VolumeRenderer::ensure_resources(const GladGLContext& gl, std::string& error) {
    if (programs_) return true;
    if (!programs_.build(gl, error)) return false;
    empty_vao_ = gl::make_vertex_array(gl);
    return true;
}

void VolumeRenderer::prepare(const GladGLContext& gl, gl::PassProfiler& profiler, const antumbra_call& call,
                             Construction construction, bool& issued) {
    if (call.light->desc.flags & ANTUMBRA_LIGHT_NO_SHADOWS) return;
    const antumbra_scene_data& scene = *call.scene;
    if (scene.uid != lists_scene_ || scene.geometry_generation != lists_generation_) {
        lists_.forget_missing(scene.uid, scene);
        lists_scene_ = scene.uid;
        lists_generation_ = scene.geometry_generation;
    }
    for (uint32_t i = 0; i < scene.instance_count; ++i) {
        if (scene.instances[i].flags & ANTUMBRA_INSTANCE_NO_CAST) continue;
        bool built = false;
        lists_.get(gl, scene.uid, scene.meshes[scene.instances[i].mesh_index], &built);
        issued = issued || built;
    }
    if (construction != kSilhouette) return;
    const ExtractionKey key{scene.uid, scene.geometry_generation, call.light->id, call.light->generation};
    if (extracted_ && *extracted_ == key) return;
    silhouettes_.extract(gl, profiler, programs_, lists_, call);
    extracted_ = key;
    issued = true;
}

bool VolumeRenderer::light_reach_pass(const GladGLContext& gl, gl::PassProfiler& profiler,
                                      const antumbra_plugin_frame& frame, const antumbra_plugin_light_desc& light,
                                      std::string& error) {
    profiler.begin_pass("light");
    const bool spot = light.type == ANTUMBRA_LIGHT_SPOT;
    const bool ranged = light.type != ANTUMBRA_LIGHT_DIRECTIONAL && light.range > 0.0;
    if (!spot && !ranged) {
        const GLfloat lit[4] = {1.0f, 1.0f, 1.0f, 1.0f};
        gl.ClearBufferfv(GL_COLOR, 0, lit);
        profiler.count_draw();
        profiler.end_pass();
        return true;
    }
    GLint mode = GL_DEPTH_COMPONENT;
    gl.GetTextureParameteriv(frame.depth_texture, GL_DEPTH_STENCIL_TEXTURE_MODE, &mode);
    if (mode != GL_DEPTH_COMPONENT) {
        profiler.end_pass();
        error = "frame->depth_texture samples its stencil (GL_DEPTH_STENCIL_TEXTURE_MODE is GL_STENCIL_INDEX); "
                "the spot cone and range need its depth";
        return false;
    }
    const glm::dmat4 view = to_dmat4(frame.view);
    const GLuint program = programs_.light.get();
    const glm::vec3 light_view(view * glm::dvec4(light.position[0], light.position[1], light.position[2], 1.0));
    const glm::vec3 axis_view(glm::normalize(
        glm::dvec3(view * glm::dvec4(light.direction[0], light.direction[1], light.direction[2], 0.0))));
    screen_frame_.bind(gl, program, frame);
    gl.ProgramUniform3fv(program, s::kLightView, 1, glm::value_ptr(light_view));
    gl.ProgramUniform3fv(program, s::kSpotAxis, 1, glm::value_ptr(axis_view));
    gl.ProgramUniform1f(program, s::kCosSpot, spot ? float(std::cos(light.spot_angle)) : -2.0f);
    gl.ProgramUniform1f(program, s::kRange, ranged ? float(light.range) : 0.0f);
    gl.UseProgram(program);
    gl.BindVertexArray(empty_vao_.get());
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    profiler.count_draw(1);
    profiler.end_pass();
    return true;
}

std::vector<InstancePlan> VolumeRenderer::plan(const GladGLContext& gl, const antumbra_call& call,
                                               const DepthConvention& depth, Construction construction,
                                               Counting mode) {
    const antumbra_scene_data& scene = *call.scene;
    const antumbra_plugin_frame& frame = *call.frame;
    const antumbra_plugin_light_desc& light = call.light->desc;
    const glm::dmat4 view = to_dmat4(frame.view);
    const glm::dmat4 projection = to_dmat4(frame.projection);
    const bool perspective = !is_orthographic(projection);
    const EyeRegion eye = eye_region(view, projection, depth);
    const bool silhouette = construction == kSilhouette;
    std::vector<InstancePlan> plans;
    for (uint32_t i = 0; i < scene.instance_count; ++i) {
        const antumbra_instance_data& inst = scene.instances[i];
        if (inst.flags & ANTUMBRA_INSTANCE_NO_CAST) continue;
        const antumbra_mesh_data& mesh = scene.meshes[inst.mesh_index];
        const CastTriangles::List& list = lists_.get(gl, scene.uid, mesh);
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

void VolumeRenderer::begin_volumes(const GladGLContext& gl, const DepthConvention& depth) {
    gl.BindVertexArray(empty_vao_.get());
    gl.ClipControl(GL_LOWER_LEFT, depth.zero_to_one ? GL_ZERO_TO_ONE : GL_NEGATIVE_ONE_TO_ONE);
    gl.Enable(GL_DEPTH_CLAMP);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthMask(GL_FALSE);
    gl.Disable(GL_CULL_FACE);
    gl.ColorMaski(0, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
}

// Front faces of a volume are where a ray enters it. z-pass counts entries minus exits in
// front of the surface; z-fail counts exits minus entries behind it, written here as
// "depth passes with the reversed test" so the pass's samples are the count's changes.
void VolumeRenderer::counting_state(const GladGLContext& gl, bool z_fail, bool mirrored,
                                    const DepthConvention& depth) {
    GLenum front = z_fail ? GL_DECR_WRAP : GL_INCR_WRAP;
    GLenum back = z_fail ? GL_INCR_WRAP : GL_DECR_WRAP;
    if (mirrored) std::swap(front, back);
    gl.StencilOpSeparate(GL_FRONT, GL_KEEP, GL_KEEP, front);
    gl.StencilOpSeparate(GL_BACK, GL_KEEP, GL_KEEP, back);
    if (z_fail)
        gl.DepthFunc(depth.reversed ? GL_LEQUAL : GL_GEQUAL);
    else
        gl.DepthFunc(depth.reversed ? GL_GREATER : GL_LESS);
}

void VolumeRenderer::set_volume_uniforms(const GladGLContext& gl, GLuint program, const InstancePlan& p,
                                         const glm::mat4& projection, float nudge) {
    gl.ProgramUniformMatrix4fv(program, s::kModelView, 1, GL_FALSE, glm::value_ptr(p.model_view));
    gl.ProgramUniformMatrix4fv(program, s::kProjection, 1, GL_FALSE, glm::value_ptr(projection));
    gl.ProgramUniform4fv(program, s::kLight, 1, glm::value_ptr(p.light));
    gl.ProgramUniform1f(program, s::kCapNudge, nudge);
    gl.ProgramUniform1ui(program, s::kAllFaces, p.all_faces ? 1u : 0u);
    gl.ProgramUniform1f(program, s::kExtrusion, p.extrusion);
}

void VolumeRenderer::draw(const GladGLContext& gl, gl::PassProfiler& profiler, const antumbra_call& call,
                          const std::vector<InstancePlan>& plans, const DepthConvention& depth, bool probe) {
    const glm::mat4 projection(to_dmat4(call.frame->projection));
    const float nudge = (depth.reversed ? -1.0f : 1.0f) * (depth.zero_to_one ? 1.0f : 2.0f) * kCapNudgeWindow;
    const bool directional = call.light->desc.type == ANTUMBRA_LIGHT_DIRECTIONAL;
    for (const InstancePlan& p : plans) {
        if (!probe) counting_state(gl, p.z_fail, p.mirrored, depth);
        const bool to_one_point = directional && p.extrusion == 0.0f;
        gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, s::kPositions, p.mesh->position_buffer);
        gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, s::kIndices, p.mesh->index_buffer);
        gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, s::kTriangles, p.list->triangles.get());
        if (p.volume) {
            const GLuint sides = programs_.sides.get();
            set_volume_uniforms(gl, sides, p, projection, nudge);
            gl.ProgramUniform1ui(sides, s::kVerticesPerRecord, to_one_point ? 3u : 6u);
            gl.UseProgram(sides);
            gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, s::kEdges, p.mesh->edge_buffer);
            gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, s::kRecords, p.volume->records.get());
            gl.BindBuffer(GL_DRAW_INDIRECT_BUFFER, p.volume->commands.get());
            const GLintptr command = to_one_point ? kThreeVerticesCommand : kSixVerticesCommand;
            gl.DrawArraysIndirect(GL_TRIANGLES, reinterpret_cast<const void*>(command));
            profiler.count_draw(call.stats ? indirect_triangles(gl, *p.volume, command) : 0);
            if (p.z_fail) {
                const GLuint caps = programs_.caps.get();
                set_volume_uniforms(gl, caps, p, projection, nudge);
                gl.UseProgram(caps);
                gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, s::kCapRecordsIn, p.volume->caps.get());
                const GLuint instances = to_one_point ? 1u : 2u;  // far caps collapse to a point
                gl.NamedBufferSubData(p.volume->commands.get(), kCapsInstanceCount, sizeof instances, &instances);
                gl.DrawArraysIndirect(GL_TRIANGLES, reinterpret_cast<const void*>(kCapsCommand));
                profiler.count_draw(call.stats ? indirect_triangles(gl, *p.volume, kCapsCommand) * instances : 0);
            }
        } else {
            const GLuint triangles = programs_.triangles.get();
            set_volume_uniforms(gl, triangles, p, projection, nudge);
            gl.ProgramUniform1ui(triangles, s::kWithCaps, p.z_fail ? 1u : 0u);
            gl.UseProgram(triangles);
            // Two draws of the list: the side quads whose edge runs in canonical order (and
            // the caps), then the opposite ones, emitted in the same canonical corner order so
            // each pair rasterizes identically, counted with front and back swapped (the
            // geometry shader's `side` explains why).
            for (GLuint direction : {0u, 1u}) {
                if (!probe) counting_state(gl, p.z_fail, p.mirrored != (direction == 1u), depth);
                gl.ProgramUniform1ui(triangles, s::kSideDirection, direction);
                gl.DrawArrays(GL_TRIANGLES, 0, GLsizei(p.list->count * 3));
                profiler.count_draw(direction == 0u ? p.list->count : 0);
            }
        }
    }
}

void VolumeRenderer::fill_probe_pass(const GladGLContext& gl, gl::PassProfiler& profiler, const antumbra_call& call,
                                     const std::vector<InstancePlan>& plans, const DepthConvention& depth,
                                     const std::vector<std::array<GLint, 4>>& scissors) {
    if (!call.stats || !(call.stats->flags & ANTUMBRA_STATS_SAMPLES)) return;
    profiler.begin_pass("volume_fill");
    gl.Disable(GL_DEPTH_TEST);
    gl.Disable(GL_STENCIL_TEST);
    gl.StencilMask(0);
    if (scissors.empty()) draw(gl, profiler, call, plans, depth, true);
    for (const auto& r : scissors) {
        gl.ScissorIndexed(0, r[0], r[1], r[2], r[3]);
        draw(gl, profiler, call, plans, depth, true);
    }
    profiler.end_pass();
}

uint64_t VolumeRenderer::indirect_triangles(const GladGLContext& gl, const Silhouettes::Volume& volume,
                                            GLintptr command) {
    GLuint vertices = 0;
    gl.GetNamedBufferSubData(volume.commands.get(), command, sizeof vertices, &vertices);
    return vertices / 3u;
}

void VolumeRenderer::resolve_pass(const GladGLContext& gl, gl::PassProfiler& profiler, const DepthConvention& depth,
                                  uint32_t bits) {
    profiler.begin_pass("resolve");
    resolve(gl, profiler, depth, bits);
    profiler.end_pass();
}

void VolumeRenderer::resolve(const GladGLContext& gl, gl::PassProfiler& profiler, const DepthConvention& depth,
                             uint32_t bits) {
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(depth.reversed ? GL_LESS : GL_GREATER);  // the far-plane triangle vs. the host depth
    gl.Enable(GL_STENCIL_TEST);
    gl.StencilMask(0);
    gl.StencilFunc(GL_NOTEQUAL, 0, bits);
    gl.StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    gl.ColorMaski(0, GL_TRUE, GL_FALSE, GL_FALSE, GL_FALSE);
    const GLuint program = programs_.resolve.get();
    gl.ProgramUniform1f(program, s::kFarNdc, depth.far_ndc);
    gl.UseProgram(program);
    gl.BindVertexArray(empty_vao_.get());
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    profiler.count_draw(1);
}

}  // namespace antumbra::volumes
