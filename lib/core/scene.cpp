// Scenes: meshes registered once, instances, lights, and the read-only arrays plugins see.
#include "core/internal.hpp"
#include "core/scene_bounds.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <limits>

using antumbra::core::Instance;
using antumbra::core::Light;
using antumbra::core::Mesh;

namespace {

std::atomic<uint64_t> g_next_scene_uid{1};
// Handles are numbered across all scenes, so a handle of scene A is never a valid handle of
// scene B (a host mixing them up gets INVALID_HANDLE, not some other object).
std::atomic<uint32_t> g_next_handle{1};

uint32_t next_handle() {
    uint32_t id = g_next_handle++;
    while (id == 0) id = g_next_handle++;  // 0 is the invalid handle, skipped on wrap-around
    return id;
}

constexpr double kPi = 3.14159265358979323846;

double length3(const double v[3]) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

void transform_bounds(const double m[16], const float lo[3], const float hi[3], double out_lo[3],
                      double out_hi[3]) {
    for (int k = 0; k < 3; ++k) {
        out_lo[k] = std::numeric_limits<double>::infinity();
        out_hi[k] = -std::numeric_limits<double>::infinity();
    }
    for (int c = 0; c < 8; ++c) {
        const double p[3] = {(c & 1) ? hi[0] : lo[0], (c & 2) ? hi[1] : lo[1], (c & 4) ? hi[2] : lo[2]};
        for (int k = 0; k < 3; ++k) {
            const double w = m[k] * p[0] + m[4 + k] * p[1] + m[8 + k] * p[2] + m[12 + k];
            out_lo[k] = std::min(out_lo[k], w);
            out_hi[k] = std::max(out_hi[k], w);
        }
    }
}

// Immutable storage; at least 4 bytes so an empty edge list is still a valid buffer.
// `flags` GL_DYNAMIC_STORAGE_BIT for positions, which antumbra_mesh_update_positions
// rewrites in place (so plugins' vertex arrays that name the buffer stay valid).
uint64_t upload(const GladGLContext& gl, antumbra::gl::Buffer& buffer, const void* data, size_t bytes,
                GLbitfield flags = 0) {
    buffer = antumbra::gl::make_buffer(gl);
    gl.NamedBufferStorage(buffer.get(), static_cast<GLsizeiptr>(bytes ? bytes : 4), bytes ? data : nullptr, flags);
    return bytes ? bytes : 4;
}

// Reads `bytes` from a host buffer into `out`, sized only once the buffer is known to hold them.
bool read_host_buffer(antumbra_context& ctx, GLuint name, uint64_t offset, uint64_t bytes,
                      std::vector<unsigned char>& out, const char* what, std::string& error) {
    const GladGLContext& gl = ctx.gl;
    if (name == 0 || !gl.IsBuffer(name)) {
        error = std::string(what) + " " + std::to_string(name) + " is not a GL buffer";
        return false;
    }
    GLint64 size = 0;
    gl.GetNamedBufferParameteri64v(name, GL_BUFFER_SIZE, &size);
    // offset + bytes may wrap: compare without forming it.
    if (offset > static_cast<uint64_t>(size) || bytes > static_cast<uint64_t>(size) - offset) {
        error = std::string(what) + " holds " + std::to_string(size) + " bytes, the layout needs " +
                std::to_string(bytes) + " from offset " + std::to_string(offset);
        return false;
    }
    GLint mapped = 0;
    gl.GetNamedBufferParameteriv(name, GL_BUFFER_MAPPED, &mapped);
    if (mapped) {
        error = std::string(what) + " is mapped; unmap it before registering the mesh";
        return false;
    }
    out.resize(bytes);
    gl.GetNamedBufferSubData(name, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), out.data());
    return true;
}

// Where a mesh's positions come from: CPU memory when `cpu` is set, else a host buffer.
struct PositionSource {
    const float* cpu;
    uint32_t cpu_stride;
    uint32_t gl_buffer;
    uint32_t gl_stride;
    uint64_t gl_offset;
};

// Reads `nv` xyz positions from `src` into `out`; on failure `error` says why (without
// the caller's prefix) and the status is returned.
antumbra_status read_positions(antumbra_context& ctx, const PositionSource& src, size_t nv, std::vector<float>& out,
                               std::string& error) {
    if (src.cpu) {
        const size_t stride = src.cpu_stride ? src.cpu_stride : 12;
        if (stride < 12) {
            error = "position_stride is below 12 bytes";
            return ANTUMBRA_ERROR_OUT_OF_RANGE;
        }
        const auto* base = reinterpret_cast<const unsigned char*>(src.cpu);
        out.resize(nv * 3);
        for (size_t v = 0; v < nv; ++v) std::memcpy(&out[3 * v], base + v * stride, 12);
        return ANTUMBRA_OK;
    }
    if (src.gl_buffer == 0) {
        error = "neither positions nor gl_position_buffer given";
        return ANTUMBRA_ERROR_INVALID_ARGUMENT;
    }
    const size_t stride = src.gl_stride ? src.gl_stride : 12;
    if (stride < 12) {
        error = "gl_position_stride is below 12 bytes";
        return ANTUMBRA_ERROR_OUT_OF_RANGE;
    }
    // The buffer's size is checked before anything of the layout's size is allocated.
    std::vector<unsigned char> raw;
    if (!read_host_buffer(ctx, src.gl_buffer, src.gl_offset, uint64_t(nv - 1) * stride + 12, raw, "gl_position_buffer",
                          error))
        return ANTUMBRA_ERROR_GL;
    out.resize(nv * 3);
    for (size_t v = 0; v < nv; ++v) std::memcpy(&out[3 * v], raw.data() + v * stride, 12);
    return ANTUMBRA_OK;
}

// Bounds of xyz positions; returns the index of a vertex with a NaN or Inf coordinate,
// or -1 when every one is finite.
long position_bounds(const std::vector<float>& p, float lo[3], float hi[3]) {
    for (int k = 0; k < 3; ++k) {
        lo[k] = std::numeric_limits<float>::infinity();
        hi[k] = -std::numeric_limits<float>::infinity();
    }
    for (size_t i = 0; i < p.size(); ++i) {
        if (!std::isfinite(p[i])) return long(i / 3);
        lo[i % 3] = std::min(lo[i % 3], p[i]);
        hi[i % 3] = std::max(hi[i % 3], p[i]);
    }
    return -1;
}

void fill_instance(antumbra_scene& s, Instance& inst, uint32_t id, const antumbra_instance_desc& d);

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

const char* const kWorldLimitText = "the +-1e+15 of ANTUMBRA_MAX_WORLD_COORDINATE";

antumbra_status check_instance_desc(antumbra_scene& s, const antumbra_instance_desc* d, const char* fn) {
    antumbra_context& ctx = *s.context;
    if (!d) return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, std::string(fn) + ": desc is NULL");
    if (antumbra_status st = antumbra::core::check_struct_size(ctx, std::string(fn) + ": desc", d->struct_size,
                                                               sizeof(antumbra_instance_desc)))
        return st;
    const uint32_t known = ANTUMBRA_INSTANCE_NO_CAST | ANTUMBRA_INSTANCE_NO_RECEIVE | ANTUMBRA_INSTANCE_HIDDEN;
    if (d->flags & ~known)
        return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, std::string(fn) + ": unknown bits in flags");
    if (!s.meshes.count(d->mesh.id))
        return ctx.fail(ANTUMBRA_ERROR_INVALID_HANDLE,
                        std::string(fn) + ": mesh " + std::to_string(d->mesh.id) + " is not a mesh of this scene");
    if (!antumbra::core::all_finite(d->model, 16))
        return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, std::string(fn) + ": model matrix has NaN or Inf");
    if (!antumbra::core::is_zero_matrix(d->model) && antumbra::core::is_singular(d->model))
        return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, std::string(fn) + ": model matrix is singular");
    Instance probe;
    fill_instance(s, probe, 0, *d);
    for (int k = 0; k < 3; ++k) {
        const double reach = std::max(std::fabs(probe.data.world_min[k]), std::fabs(probe.data.world_max[k]));
        if (!(reach <= antumbra::core::kMaxWorldCoordinate))
            return ctx.fail(ANTUMBRA_ERROR_OUT_OF_RANGE, std::string(fn) + ": the instance's world bounds reach " +
                                                             number(reach) + ", beyond " + kWorldLimitText);
    }
    return ANTUMBRA_OK;
}

void fill_instance(antumbra_scene& s, Instance& inst, uint32_t id, const antumbra_instance_desc& d) {
    inst.mesh_id = d.mesh.id;
    inst.hidden = (d.flags & ANTUMBRA_INSTANCE_HIDDEN) != 0;
    antumbra_instance_data& data = inst.data;
    data.id = id;
    data.flags = d.flags;
    const bool all_zero = antumbra::core::is_zero_matrix(d.model);
    for (int i = 0; i < 16; ++i) data.model[i] = all_zero ? ((i % 5 == 0) ? 1.0 : 0.0) : d.model[i];
    const Mesh& mesh = *s.meshes.at(d.mesh.id);
    transform_bounds(data.model, mesh.data.bounds_min, mesh.data.bounds_max, data.world_min, data.world_max);
}

antumbra_status check_light_desc(antumbra_context& ctx, const antumbra_light_desc* d, const char* fn,
                                 antumbra_light_desc& out) {
    if (!d) return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, std::string(fn) + ": desc is NULL");
    if (antumbra_status st = antumbra::core::check_struct_size(ctx, std::string(fn) + ": desc", d->struct_size,
                                                               sizeof(antumbra_light_desc)))
        return st;
    const std::string who = std::string(fn) + ": ";
    if (d->type == ANTUMBRA_LIGHT_NONE || d->type >= ANTUMBRA_LIGHT_TYPE_COUNT)
        return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT,
                        who + "type " + std::to_string(d->type) +
                            (d->type == ANTUMBRA_LIGHT_NONE ? " (ANTUMBRA_LIGHT_NONE) is not a light"
                                                            : " is not an ANTUMBRA_LIGHT_* type"));
    if (d->flags & ~uint32_t(ANTUMBRA_LIGHT_NO_SHADOWS))
        return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, who + "unknown bits in flags");
    if (d->reserved != 0) return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, who + "reserved must be 0");
    if (!antumbra::core::all_finite(d->position, 3) || !antumbra::core::all_finite(d->direction, 3) ||
        !antumbra::core::all_finite(d->up, 3) || !std::isfinite(d->range) || !std::isfinite(d->spot_angle) ||
        !antumbra::core::all_finite(d->size, 2))
        return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, who + "a light field is NaN or Inf");
    out = *d;
    out.struct_size = sizeof(antumbra_light_desc);
    const bool uses_direction = d->type == ANTUMBRA_LIGHT_DIRECTIONAL || d->type == ANTUMBRA_LIGHT_SPOT ||
                                d->type == ANTUMBRA_LIGHT_AREA_RECT || d->type == ANTUMBRA_LIGHT_AREA_DISC;
    if (uses_direction && !antumbra::core::normalize3(d->direction, out.direction))
        return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, who + "direction is zero");
    if (d->type != ANTUMBRA_LIGHT_DIRECTIONAL) {
        for (int k = 0; k < 3; ++k)
            if (!(std::fabs(d->position[k]) <= antumbra::core::kMaxWorldCoordinate))
                return ctx.fail(ANTUMBRA_ERROR_OUT_OF_RANGE, who + "position " + number(d->position[k]) +
                                                                 " is beyond " + kWorldLimitText);
        for (int k = 0; k < 2; ++k)
            if (!(std::fabs(d->size[k]) <= antumbra::core::kMaxWorldCoordinate))
                return ctx.fail(ANTUMBRA_ERROR_OUT_OF_RANGE, who + "size " + number(d->size[k]) +
                                                                 " is beyond " + kWorldLimitText);
    }
    if (d->range < 0.0) return ctx.fail(ANTUMBRA_ERROR_OUT_OF_RANGE, who + "range is negative");
    if (d->type == ANTUMBRA_LIGHT_SPOT && !(d->spot_angle > 0.0 && d->spot_angle < kPi / 2))
        return ctx.fail(ANTUMBRA_ERROR_OUT_OF_RANGE,
                        who + "spot_angle " + std::to_string(d->spot_angle) + " is not in (0, pi/2)");
    const bool area = d->type >= ANTUMBRA_LIGHT_AREA_RECT;
    if (area && !(d->size[0] > 0.0))
        return ctx.fail(ANTUMBRA_ERROR_OUT_OF_RANGE, who + "an area light needs size[0] > 0");
    if (d->type == ANTUMBRA_LIGHT_AREA_RECT) {
        if (!(d->size[1] > 0.0)) return ctx.fail(ANTUMBRA_ERROR_OUT_OF_RANGE, who + "a rect light needs size[1] > 0");
        double up[3];
        if (!antumbra::core::normalize3(d->up, up)) {
            // The fixed rule: world +Y, or +Z when the light faces along Y.
            const bool along_y = std::fabs(out.direction[1]) > 0.9;
            up[0] = 0.0;
            up[1] = along_y ? 0.0 : 1.0;
            up[2] = along_y ? 1.0 : 0.0;
        }
        const double dot = up[0] * out.direction[0] + up[1] * out.direction[1] + up[2] * out.direction[2];
        for (int k = 0; k < 3; ++k) up[k] -= dot * out.direction[k];
        const double ul = length3(up);
        if (!(ul > 1e-12)) return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, who + "up is parallel to direction");
        for (int k = 0; k < 3; ++k) out.up[k] = up[k] / ul;
    }
    return ANTUMBRA_OK;
}

}  // namespace

const antumbra_scene_data& antumbra_scene::plugin_view() {
    if (built_generation == geometry_generation) return data;
    mesh_array.clear();
    instance_array.clear();
    std::map<uint32_t, uint32_t> mesh_index;
    for (auto& [id, mesh] : meshes) {
        mesh_index[id] = static_cast<uint32_t>(mesh_array.size());
        mesh_array.push_back(mesh->data);
    }
    antumbra::core::SceneBounds bounds;
    for (auto& [id, inst] : instances) {
        if (inst.hidden) continue;
        antumbra_instance_data d = inst.data;
        d.mesh_index = mesh_index.at(inst.mesh_id);
        instance_array.push_back(d);
        bounds.add(d);
    }
    data = antumbra_scene_data{};
    data.uid = uid;
    data.geometry_generation = geometry_generation;
    data.mesh_count = static_cast<uint32_t>(mesh_array.size());
    data.instance_count = static_cast<uint32_t>(instance_array.size());
    data.meshes = mesh_array.data();
    data.instances = instance_array.data();
    bounds.write_to(data);
    built_generation = geometry_generation;
    return data;
}

extern "C" {

ANTUMBRA_API antumbra_status antumbra_scene_create(antumbra_context* context, antumbra_scene** out_scene) {
    if (!context) return antumbra::core::null_object("antumbra_scene_create", "context");
    if (!out_scene) return context->fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, "antumbra_scene_create: out_scene is NULL");
    auto* s = new antumbra_scene();
    s->context = context;
    s->uid = g_next_scene_uid++;
    context->scenes.push_back(s);
    *out_scene = s;
    return ANTUMBRA_OK;
}

ANTUMBRA_API void antumbra_scene_destroy(antumbra_scene* scene) {
    if (!scene) return;
    auto& list = scene->context->scenes;
    list.erase(std::remove(list.begin(), list.end(), scene), list.end());
    delete scene;  // the meshes' GL buffers go with it
}

}  // extern "C"

namespace {

// antumbra_mesh_create after its NULL, struct_size and GL-context checks; may throw
// std::bad_alloc (a huge vertex_count from CPU arrays), which the caller turns into a status.
antumbra_status create_mesh(antumbra_scene* scene, const antumbra_mesh_desc* desc, antumbra_mesh* out_mesh) {
    antumbra_context& ctx = *scene->context;
    const std::string who = std::string("antumbra_mesh_create") + (desc->label ? std::string(" '") + desc->label + "'" : "") + ": ";
    if (desc->vertex_count == 0) return ctx.fail(ANTUMBRA_ERROR_OUT_OF_RANGE, who + "vertex_count is 0");
    if (desc->index_count % 3 != 0)
        return ctx.fail(ANTUMBRA_ERROR_OUT_OF_RANGE,
                        who + "index_count " + std::to_string(desc->index_count) + " is not a multiple of 3");
    if (desc->index_count == 0 && desc->vertex_count % 3 != 0)
        return ctx.fail(ANTUMBRA_ERROR_OUT_OF_RANGE,
                        who + "a non-indexed mesh needs a vertex_count that is a multiple of 3");

    auto mesh = std::make_unique<Mesh>();
    mesh->label = desc->label ? desc->label : "";
    const size_t nv = desc->vertex_count;
    const bool indexed_cpu = desc->positions && desc->indices;
    {
        std::string error;
        if (antumbra_status st = read_positions(ctx, PositionSource{desc->positions, desc->position_stride,
                                                                    desc->gl_position_buffer, desc->gl_position_stride,
                                                                    desc->gl_position_offset},
                                                nv, mesh->positions, error))
            return ctx.fail(st, who + error);
    }
    if (desc->positions) {
        if (desc->index_count > 0 && !desc->indices)
            return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, who + "index_count > 0 but indices is NULL");
        if (indexed_cpu) mesh->indices.assign(desc->indices, desc->indices + desc->index_count);
    } else {
        std::string error;
        if (desc->gl_index_buffer != 0) {
            if (desc->index_count == 0)
                return ctx.fail(ANTUMBRA_ERROR_OUT_OF_RANGE, who + "gl_index_buffer given with index_count 0");
            const GLenum type = desc->gl_index_type ? desc->gl_index_type : GL_UNSIGNED_INT;
            const size_t size = type == GL_UNSIGNED_INT ? 4 : type == GL_UNSIGNED_SHORT ? 2 : type == GL_UNSIGNED_BYTE ? 1 : 0;
            if (size == 0) return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, who + "gl_index_type is not an unsigned GL type");
            std::vector<unsigned char> idx;
            if (!read_host_buffer(ctx, desc->gl_index_buffer, desc->gl_index_offset, uint64_t(desc->index_count) * size, idx,
                                  "gl_index_buffer", error))
                return ctx.fail(ANTUMBRA_ERROR_GL, who + error);
            mesh->indices.resize(desc->index_count);
            for (size_t i = 0; i < desc->index_count; ++i) {
                if (size == 4) std::memcpy(&mesh->indices[i], &idx[4 * i], 4);
                else if (size == 2) { uint16_t s; std::memcpy(&s, &idx[2 * i], 2); mesh->indices[i] = s; }
                else mesh->indices[i] = idx[i];
            }
        }
    }
    if (mesh->indices.empty()) {
        if (desc->index_count > 0)
            return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, who + "index_count > 0 but no index source");
        mesh->indices.resize(nv);
        for (size_t i = 0; i < nv; ++i) mesh->indices[i] = static_cast<uint32_t>(i);
    }
    for (size_t i = 0; i < mesh->indices.size(); ++i)
        if (mesh->indices[i] >= nv)
            return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, who + "index " + std::to_string(i) + " is " +
                                                                 std::to_string(mesh->indices[i]) +
                                                                 ", vertex_count is " + std::to_string(nv));
    float lo[3], hi[3];
    if (const long bad = position_bounds(mesh->positions, lo, hi); bad >= 0)
        return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT,
                        who + "position of vertex " + std::to_string(bad) + " is NaN or Inf");

    antumbra::core::build_topology(*mesh);

    const GladGLContext& gl = ctx.gl;
    uint64_t bytes = 0;
    bytes += upload(gl, mesh->position_buffer, mesh->positions.data(), mesh->positions.size() * 4,
                    GL_DYNAMIC_STORAGE_BIT);
    bytes += upload(gl, mesh->index_buffer, mesh->indices.data(), mesh->indices.size() * 4);
    bytes += upload(gl, mesh->edge_buffer, mesh->edges.data(), mesh->edges.size() * 4);
    bytes += upload(gl, mesh->edge_face_buffer, mesh->edge_faces.data(), mesh->edge_faces.size() * 4);
    mesh->gpu_bytes = bytes;

    const uint32_t id = next_handle();
    antumbra_mesh_data& d = mesh->data;
    d.id = id;
    d.vertex_count = static_cast<uint32_t>(nv);
    d.triangle_count = static_cast<uint32_t>(mesh->indices.size() / 3);
    d.position_buffer = mesh->position_buffer.get();
    d.index_buffer = mesh->index_buffer.get();
    d.edge_buffer = mesh->edge_buffer.get();
    d.edge_face_buffer = mesh->edge_face_buffer.get();
    for (int k = 0; k < 3; ++k) {
        d.bounds_min[k] = lo[k];
        d.bounds_max[k] = hi[k];
    }
    d.positions = mesh->positions.data();
    d.indices = mesh->indices.data();
    d.edges = mesh->edges.data();
    d.edge_faces = mesh->edge_faces.data();
    scene->meshes.emplace(id, std::move(mesh));
    scene->geometry_generation++;
    scene->mesh_generation++;
    out_mesh->id = id;
    return ANTUMBRA_OK;
}

}  // namespace

extern "C" {

ANTUMBRA_API antumbra_status antumbra_mesh_create(antumbra_scene* scene, const antumbra_mesh_desc* desc,
                                                  antumbra_mesh* out_mesh) {
    if (!scene) return antumbra::core::null_object("antumbra_mesh_create", "scene");
    antumbra_context& ctx = *scene->context;
    if (!desc || !out_mesh)
        return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, "antumbra_mesh_create: desc and out_mesh must not be NULL");
    if (antumbra_status st = antumbra::core::check_struct_size(ctx, "antumbra_mesh_create: desc", desc->struct_size,
                                                               sizeof(antumbra_mesh_desc)))
        return st;
    if (antumbra_status st = antumbra::core::require_own_gl(ctx, "antumbra_mesh_create")) return st;
    return antumbra::core::guarded(ctx, "antumbra_mesh_create", [&] { return create_mesh(scene, desc, out_mesh); });
}

ANTUMBRA_API antumbra_status antumbra_mesh_get_info(const antumbra_scene* scene, antumbra_mesh mesh,
                                                    antumbra_mesh_info* out_info) {
    if (!scene) return antumbra::core::null_object("antumbra_mesh_get_info", "scene");
    antumbra_context& ctx = *scene->context;
    if (!out_info) return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, "antumbra_mesh_get_info: out_info is NULL");
    if (antumbra_status st = antumbra::core::check_struct_size(ctx, "antumbra_mesh_get_info: out_info",
                                                               out_info->struct_size, sizeof(antumbra_mesh_info)))
        return st;
    auto it = scene->meshes.find(mesh.id);
    if (it == scene->meshes.end())
        return ctx.fail(ANTUMBRA_ERROR_INVALID_HANDLE,
                        "antumbra_mesh_get_info: mesh " + std::to_string(mesh.id) + " is not a mesh of this scene");
    const antumbra_mesh_data& d = it->second->data;
    antumbra_mesh_info info{};
    info.struct_size = sizeof info;
    info.flags = d.flags;
    info.vertex_count = d.vertex_count;
    info.triangle_count = d.triangle_count;
    info.edge_count = d.edge_count;
    info.boundary_edge_count = d.boundary_edge_count;
    info.nonmanifold_edge_count = d.nonmanifold_edge_count;
    info.degenerate_triangle_count = d.degenerate_triangle_count;
    for (int k = 0; k < 3; ++k) {
        info.bounds_min[k] = d.bounds_min[k];
        info.bounds_max[k] = d.bounds_max[k];
    }
    info.gpu_memory_bytes = it->second->gpu_bytes;
    *out_info = info;
    return ANTUMBRA_OK;
}

namespace {

// antumbra_mesh_update_positions once its arguments are known to be there.
antumbra_status update_positions(antumbra_scene& sc, antumbra_mesh mesh, const antumbra_mesh_positions_desc& d) {
    antumbra_context& ctx = *sc.context;
    const char* fn = "antumbra_mesh_update_positions";
    auto it = sc.meshes.find(mesh.id);
    if (it == sc.meshes.end())
        return ctx.fail(ANTUMBRA_ERROR_INVALID_HANDLE,
                        std::string(fn) + ": mesh " + std::to_string(mesh.id) + " is not a mesh of this scene");
    Mesh& m = *it->second;
    const std::string who = std::string(fn) + (m.label.empty() ? "" : " '" + m.label + "'") + ": ";
    if (d.reserved != 0) return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, who + "reserved must be 0");
    if (d.vertex_count != m.data.vertex_count)
        return ctx.fail(ANTUMBRA_ERROR_OUT_OF_RANGE, who + "vertex_count is " + std::to_string(d.vertex_count) +
                                                         ", the mesh has " + std::to_string(m.data.vertex_count) +
                                                         " (the topology stays: register a new mesh to change it)");
    std::vector<float> positions;
    std::string error;
    if (antumbra_status st = read_positions(ctx, PositionSource{d.positions, d.position_stride,
                                                                d.gl_position_buffer, d.gl_position_stride,
                                                                d.gl_position_offset},
                                            m.data.vertex_count, positions, error))
        return ctx.fail(st, who + error);
    float lo[3], hi[3];
    if (const long bad = position_bounds(positions, lo, hi); bad >= 0)
        return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT,
                        who + "position of vertex " + std::to_string(bad) + " is NaN or Inf");

    // Checked: now change. The CPU copy keeps its address (same size), the GL buffer its name.
    std::copy(positions.begin(), positions.end(), m.positions.begin());
    ctx.gl.NamedBufferSubData(m.position_buffer.get(), 0, GLsizeiptr(m.positions.size() * sizeof(float)),
                              m.positions.data());
    for (int k = 0; k < 3; ++k) {
        m.data.bounds_min[k] = lo[k];
        m.data.bounds_max[k] = hi[k];
    }
    for (auto& [id, inst] : sc.instances)
        if (inst.mesh_id == mesh.id)
            transform_bounds(inst.data.model, m.data.bounds_min, m.data.bounds_max, inst.data.world_min,
                             inst.data.world_max);
    m.data.positions_generation++;  // lets a per-light cache tell which meshes changed
    sc.geometry_generation++;  // every cache keyed on it (maps, silhouettes) is stale now
    sc.mesh_generation++;
    return ANTUMBRA_OK;
}

}  // namespace

ANTUMBRA_API antumbra_status antumbra_mesh_update_positions(antumbra_scene* scene, antumbra_mesh mesh,
                                                            const antumbra_mesh_positions_desc* desc) {
    const char* fn = "antumbra_mesh_update_positions";
    if (!scene) return antumbra::core::null_object(fn, "scene");
    antumbra_context& ctx = *scene->context;
    if (!desc) return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, std::string(fn) + ": desc is NULL");
    if (antumbra_status st = antumbra::core::check_struct_size(ctx, std::string(fn) + ": desc", desc->struct_size,
                                                               sizeof(antumbra_mesh_positions_desc)))
        return st;
    if (antumbra_status st = antumbra::core::require_own_gl(ctx, fn)) return st;
    return antumbra::core::guarded(ctx, fn, [&] { return update_positions(*scene, mesh, *desc); });
}

ANTUMBRA_API antumbra_status antumbra_mesh_destroy(antumbra_scene* scene, antumbra_mesh mesh) {
    if (!scene) return antumbra::core::null_object("antumbra_mesh_destroy", "scene");
    auto it = scene->meshes.find(mesh.id);
    if (it == scene->meshes.end())
        return scene->context->fail(ANTUMBRA_ERROR_INVALID_HANDLE,
                                    "antumbra_mesh_destroy: mesh " + std::to_string(mesh.id) + " is not a mesh of this scene");
    if (it->second->users > 0)
        return scene->context->fail(ANTUMBRA_ERROR_INVALID_STATE,
                                    "antumbra_mesh_destroy: " + std::to_string(it->second->users) +
                                        " instance(s) still use mesh " + std::to_string(mesh.id));
    // Deleting its buffers with another GL context current would delete the host's objects.
    if (antumbra_status st = antumbra::core::require_own_gl(*scene->context, "antumbra_mesh_destroy")) return st;
    scene->meshes.erase(it);
    scene->geometry_generation++;
    scene->mesh_generation++;
    return ANTUMBRA_OK;
}

ANTUMBRA_API antumbra_status antumbra_instance_create(antumbra_scene* scene, const antumbra_instance_desc* desc,
                                                      antumbra_instance* out_instance) {
    if (!scene) return antumbra::core::null_object("antumbra_instance_create", "scene");
    if (!out_instance)
        return scene->context->fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, "antumbra_instance_create: out_instance is NULL");
    if (antumbra_status st = check_instance_desc(*scene, desc, "antumbra_instance_create")) return st;
    const uint32_t id = next_handle();
    Instance inst;
    fill_instance(*scene, inst, id, *desc);
    scene->meshes.at(desc->mesh.id)->users++;
    scene->instances.emplace(id, inst);
    scene->geometry_generation++;
    out_instance->id = id;
    return ANTUMBRA_OK;
}

ANTUMBRA_API antumbra_status antumbra_instance_update(antumbra_scene* scene, antumbra_instance instance,
                                                      const antumbra_instance_desc* desc) {
    if (!scene) return antumbra::core::null_object("antumbra_instance_update", "scene");
    auto it = scene->instances.find(instance.id);
    if (it == scene->instances.end())
        return scene->context->fail(ANTUMBRA_ERROR_INVALID_HANDLE,
                                    "antumbra_instance_update: instance " + std::to_string(instance.id) + " is not in this scene");
    if (antumbra_status st = check_instance_desc(*scene, desc, "antumbra_instance_update")) return st;
    scene->meshes.at(it->second.mesh_id)->users--;
    fill_instance(*scene, it->second, instance.id, *desc);
    scene->meshes.at(desc->mesh.id)->users++;
    scene->geometry_generation++;
    return ANTUMBRA_OK;
}

ANTUMBRA_API antumbra_status antumbra_instance_destroy(antumbra_scene* scene, antumbra_instance instance) {
    if (!scene) return antumbra::core::null_object("antumbra_instance_destroy", "scene");
    auto it = scene->instances.find(instance.id);
    if (it == scene->instances.end())
        return scene->context->fail(ANTUMBRA_ERROR_INVALID_HANDLE,
                                    "antumbra_instance_destroy: instance " + std::to_string(instance.id) + " is not in this scene");
    scene->meshes.at(it->second.mesh_id)->users--;
    scene->instances.erase(it);
    scene->geometry_generation++;
    return ANTUMBRA_OK;
}

ANTUMBRA_API antumbra_status antumbra_light_create(antumbra_scene* scene, const antumbra_light_desc* desc,
                                                   antumbra_light* out_light) {
    if (!scene) return antumbra::core::null_object("antumbra_light_create", "scene");
    if (!out_light) return scene->context->fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, "antumbra_light_create: out_light is NULL");
    antumbra_light_desc normalized{};
    if (antumbra_status st = check_light_desc(*scene->context, desc, "antumbra_light_create", normalized)) return st;
    const uint32_t id = next_handle();
    Light light;
    light.desc = normalized;
    light.id = id;
    light.generation = 1;
    scene->lights.emplace(id, light);
    out_light->id = id;
    return ANTUMBRA_OK;
}

ANTUMBRA_API antumbra_status antumbra_light_update(antumbra_scene* scene, antumbra_light light,
                                                   const antumbra_light_desc* desc) {
    if (!scene) return antumbra::core::null_object("antumbra_light_update", "scene");
    auto it = scene->lights.find(light.id);
    if (it == scene->lights.end())
        return scene->context->fail(ANTUMBRA_ERROR_INVALID_HANDLE,
                                    "antumbra_light_update: light " + std::to_string(light.id) + " is not in this scene");
    antumbra_light_desc normalized{};
    if (antumbra_status st = check_light_desc(*scene->context, desc, "antumbra_light_update", normalized)) return st;
    it->second.desc = normalized;
    it->second.generation++;
    return ANTUMBRA_OK;
}

ANTUMBRA_API antumbra_status antumbra_light_destroy(antumbra_scene* scene, antumbra_light light) {
    if (!scene) return antumbra::core::null_object("antumbra_light_destroy", "scene");
    if (!scene->lights.erase(light.id))
        return scene->context->fail(ANTUMBRA_ERROR_INVALID_HANDLE,
                                    "antumbra_light_destroy: light " + std::to_string(light.id) + " is not in this scene");
    return ANTUMBRA_OK;
}

ANTUMBRA_API uint64_t antumbra_scene_gpu_memory(const antumbra_scene* scene) {
    if (!scene) return 0;
    uint64_t total = 0;
    for (const auto& [id, mesh] : scene->meshes) total += mesh->gpu_bytes;
    return total;
}

}  // extern "C"
