#include "silhouettes.hpp"

#include "frame_geometry.hpp"
#include "shaders.hpp"

#include <algorithm>
#include <set>

namespace antumbra::volumes {

bool casts_with_all_faces(const antumbra_mesh_data& mesh, const antumbra_instance_data& instance,
                          const antumbra_plugin_light_desc& light) {
    if (!(mesh.flags & ANTUMBRA_MESH_CLOSED)) return true;
    const glm::dvec3 lo(instance.world_min[0], instance.world_min[1], instance.world_min[2]);
    const glm::dvec3 hi(instance.world_max[0], instance.world_max[1], instance.world_max[2]);
    return light_may_be_inside(light, lo, hi);
}

void dispatch_for(const GladGLContext& gl, uint32_t items) {
    const uint32_t groups = (items + 63u) / 64u;
    const uint32_t x = std::min<uint32_t>(groups, 65535u);
    const uint32_t y = (groups + x - 1u) / x;
    gl.DispatchCompute(x, y, 1);
}

Silhouettes::Volume& Silhouettes::volume_for(const GladGLContext& gl, uint32_t instance_id,
                                             const antumbra_mesh_data& mesh) {
    Volume& v = volumes_[instance_id];
    // |multiplicity| of an edge never exceeds its face references, so one record per
    // reference is the worst case and no extraction can overflow.
    const uint32_t triangles = std::max(mesh.triangle_count, 1u);
    const uint32_t records = std::max(mesh.edge_face_count, 1u);
    if (!v.commands) {
        v.commands = gl::make_buffer(gl);
        gl.NamedBufferStorage(v.commands.get(), 48, nullptr, GL_DYNAMIC_STORAGE_BIT);
    }
    if (v.triangle_capacity != triangles) {
        v.facing = gl::make_buffer(gl);
        gl.NamedBufferStorage(v.facing.get(), GLsizeiptr(triangles) * 4, nullptr, 0);
        v.caps = gl::make_buffer(gl);
        gl.NamedBufferStorage(v.caps.get(), GLsizeiptr(triangles) * 4, nullptr, 0);
        v.triangle_capacity = triangles;
    }
    if (v.record_capacity != records) {
        v.records = gl::make_buffer(gl);
        gl.NamedBufferStorage(v.records.get(), GLsizeiptr(records) * 4, nullptr, 0);
        v.record_capacity = records;
    }
    v.bytes = 48 + uint64_t(triangles) * 8 + uint64_t(records) * 4;
    return v;
}

void Silhouettes::extract(const GladGLContext& gl, gl::PassProfiler& profiler, const Programs& programs,
                          CastTriangles& lists, const antumbra_call& call) {
    namespace s = shaders;
    const antumbra_scene_data& scene = *call.scene;
    const antumbra_plugin_light_desc& light = call.light->desc;
    profiler.begin_pass("silhouettes");
    const bool timed = call.stats && (call.stats->flags & ANTUMBRA_STATS_GPU_TIME);
    if (timed) clock_anchor(gl);

    struct Job {
        const antumbra_instance_data* instance;
        const antumbra_mesh_data* mesh;
        const CastTriangles::List* list;
        Volume* volume;
        glm::vec4 light;
    };
    std::vector<Job> jobs;
    std::set<uint32_t> present;
    for (uint32_t i = 0; i < scene.instance_count; ++i) {
        const antumbra_instance_data& inst = scene.instances[i];
        if (inst.flags & ANTUMBRA_INSTANCE_NO_CAST) continue;
        const antumbra_mesh_data& mesh = scene.meshes[inst.mesh_index];
        const CastTriangles::List& list = lists.get(gl, scene.uid, mesh);
        if (list.count == 0) continue;
        Volume& v = volume_for(gl, inst.id, mesh);
        v.all_faces = casts_with_all_faces(mesh, inst, light);
        jobs.push_back({&inst, &mesh, &list, &v, light_in_object_space(light, to_dmat4(inst.model))});
        present.insert(inst.id);
    }
    for (auto it = volumes_.begin(); it != volumes_.end();)
        it = present.count(it->first) ? std::next(it) : volumes_.erase(it);

    // Every triangle's facing first, then (after a barrier) every edge reads it.
    const GLuint empty_commands[12] = {0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0};
    gl.UseProgram(programs.classify.get());
    for (const Job& job : jobs) {
        gl.NamedBufferSubData(job.volume->commands.get(), 0, sizeof empty_commands, empty_commands);
        gl.ProgramUniform4fv(programs.classify.get(), s::kLight, 1, &job.light[0]);
        gl.ProgramUniform1ui(programs.classify.get(), s::kCount, job.list->count);
        gl.ProgramUniform1ui(programs.classify.get(), s::kAllFaces, job.volume->all_faces ? 1u : 0u);
        gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, s::kPositions, job.mesh->position_buffer);
        gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, s::kIndices, job.mesh->index_buffer);
        gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, s::kTriangles, job.list->triangles.get());
        gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, s::kFacing, job.volume->facing.get());
        gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, s::kCommand, job.volume->commands.get());
        gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, s::kCapRecordsOut, job.volume->caps.get());
        dispatch_for(gl, job.list->count);
        profiler.count_draw();
    }
    gl.MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);

    gl.UseProgram(programs.silhouettes.get());
    for (const Job& job : jobs) {
        gl.ProgramUniform1ui(programs.silhouettes.get(), s::kCount, job.mesh->edge_count);
        gl.ProgramUniform1ui(programs.silhouettes.get(), s::kAllFaces, job.volume->all_faces ? 1u : 0u);
        gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, s::kFacing, job.volume->facing.get());
        gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, s::kEdges, job.mesh->edge_buffer);
        gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, s::kEdgeFaces, job.mesh->edge_face_buffer);
        gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, s::kCommand, job.volume->commands.get());
        gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, s::kRecords, job.volume->records.get());
        dispatch_for(gl, job.mesh->edge_count);
        profiler.count_draw();
    }
    // The records feed vertex pulling and the commands feed indirect draws.
    gl.MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT);
    if (timed) clock_anchor(gl);
    profiler.end_pass();
}

void Silhouettes::clock_anchor(const GladGLContext& gl) {
    if (!anchor_fbo_) {
        anchor_texture_ = gl::make_texture(gl, GL_TEXTURE_2D);
        gl.TextureStorage2D(anchor_texture_.get(), 1, GL_R8, 1, 1);
        anchor_fbo_ = gl::make_framebuffer(gl);
        gl.NamedFramebufferTexture(anchor_fbo_.get(), GL_COLOR_ATTACHMENT0, anchor_texture_.get(), 0);
    }
    // Clears honour the scissor and the colour mask; the passes after this one set both again.
    gl.Disablei(GL_SCISSOR_TEST, 0);
    gl.ColorMaski(0, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    const GLfloat zero[4] = {0, 0, 0, 0};
    gl.ClearNamedFramebufferfv(anchor_fbo_.get(), GL_COLOR, 0, zero);
}

const Silhouettes::Volume* Silhouettes::find(uint32_t instance_id) const {
    const auto it = volumes_.find(instance_id);
    return it == volumes_.end() ? nullptr : &it->second;
}

uint64_t Silhouettes::gpu_bytes() const {
    uint64_t total = 0;
    for (const auto& entry : volumes_) total += entry.second.bytes;
    return total;
}

}  // namespace antumbra::volumes
