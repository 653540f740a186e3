#include "shadow/shadow_map_array.hpp"
#include "shadow/caster_raster_state.hpp"

#include "shadow/convex.hpp"
#include "plugin/frame_math.hpp"
#include "shadow/map_target.hpp"

#include "gl/shader.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>

namespace antumbra::shadow {

namespace {

// One (instance, layer) pair of the caster pass: the matrix formed in double on the CPU
// (layer view_proj * model), converted to float only at the end.
struct Entry {
    glm::mat4 clip_from_object;
    glm::ivec4 layer;  // x = layer; std430 pads the struct to 80 bytes either way
};
static_assert(sizeof(Entry) == 80, "Entry must match the std430 layout of CasterEntry");

// With ARB_shader_viewport_layer_array the vertex shader picks the layer itself; without
// it a pass-through geometry shader routes each triangle. The geometry stage is costly on
// some drivers (llvmpipe runs it per primitive on the CPU), so it is only the fallback.
const char* const kCasterVertex = R"(
layout(location = 0) in vec3 a_position;
struct CasterEntry { mat4 clip_from_object; ivec4 layer; };
layout(std430, binding = 0) readonly buffer CasterEntries { CasterEntry u_entries[]; };
uniform int u_first_entry;
#ifdef LAYER_FROM_VERTEX
#define v_layer gl_Layer
#else
out flat int v_layer;
#endif
void main() {
    CasterEntry e = u_entries[u_first_entry + gl_InstanceID];
    v_layer = e.layer.x;
    gl_Position = e.clip_from_object * vec4(a_position, 1.0);
}
)";
const char* const kCasterGeometry = R"(
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in flat int v_layer[];
void main() {
    for (int i = 0; i < 3; ++i) {
        gl_Layer = v_layer[0];
        gl_Position = gl_in[i].gl_Position;
        EmitVertex();
    }
    EndPrimitive();
}
)";
const char* const kCasterFragment = "void main() {}\n";

}  // namespace

bool ShadowMapArray::build_program(const GladGLContext& gl, std::string& error) {
    if (program_) return true;
    if (gl.ARB_shader_viewport_layer_array)
        program_ = gl::build_program(gl, {{GL_VERTEX_SHADER, kCasterVertex}, {GL_FRAGMENT_SHADER, kCasterFragment}},
                                     "#extension GL_ARB_shader_viewport_layer_array : require\n"
                                     "#define LAYER_FROM_VERTEX 1\n",
                                     error);
    else
        program_ = gl::build_program(gl,
                                     {{GL_VERTEX_SHADER, kCasterVertex},
                                      {GL_GEOMETRY_SHADER, kCasterGeometry},
                                      {GL_FRAGMENT_SHADER, kCasterFragment}},
                                     "", error);
    return bool(program_);
}

bool ShadowMapArray::ensure(const GladGLContext& gl, int resolution, int layers, DepthFormat format,
                            std::string& error) {
    if (!build_program(gl, error)) return false;
    if (texture_ && resolution == resolution_ && layers == layers_ && format == format_) return true;
    GLint max_layers = 0;
    gl.GetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &max_layers);
    if (layers < 1 || layers > max_layers) {
        error = "a shadow-map array of " + std::to_string(layers) + " layers exceeds GL_MAX_ARRAY_TEXTURE_LAYERS (" +
                std::to_string(max_layers) + ")";
        return false;
    }
    const DepthFormatInfo& info = depth_format_info(format);
    texture_ = gl::make_texture(gl, GL_TEXTURE_2D_ARRAY);
    gl.TextureStorage3D(texture_.get(), 1, info.internal_format, resolution, resolution, layers);
    if (!fbo_) fbo_ = gl::make_framebuffer(gl);
    // Attaching the whole array makes the framebuffer layered: gl_Layer picks the map.
    if (!attach_depth_only(gl, fbo_.get(), texture_.get())) {
        texture_.reset();
        error = "the shadow-map array framebuffer (" + std::to_string(layers) + " x " + std::to_string(resolution) +
                "^2) is incomplete";
        return false;
    }
    compare_ = make_compare_sampler(gl, info.reversed ? GL_GEQUAL : GL_LEQUAL, GL_CLAMP_TO_BORDER,
                                    info.reversed ? 0.0f : 1.0f);
    depth_ = gl::make_sampler(gl);
    gl.SamplerParameteri(depth_.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.SamplerParameteri(depth_.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.SamplerParameteri(depth_.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    gl.SamplerParameteri(depth_.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    const GLfloat border[4] = {info.reversed ? 0.0f : 1.0f, 0.0f, 0.0f, 0.0f};
    gl.SamplerParameterfv(depth_.get(), GL_TEXTURE_BORDER_COLOR, border);
    resolution_ = resolution;
    layers_ = layers;
    format_ = format;
    return true;
}

ShadowMapArray::Counts ShadowMapArray::render(const GladGLContext& gl, const antumbra_scene_data& scene,
                                              const std::vector<LightSpace>& frustums, const BiasSettings& bias,
                                              gl::PassProfiler& profiler, const std::vector<bool>* may_cast,
                                              int first_layer) {
    const int drawn = std::clamp(layers_ - first_layer, 0, int(frustums.size()));
    std::vector<LayerDraw> draws;
    draws.reserve(size_t(drawn));
    for (int l = 0; l < drawn; ++l) draws.push_back({first_layer + l, &frustums[size_t(l)], may_cast});
    return render_layers(gl, scene, draws, bias, profiler);
}

ShadowMapArray::Counts ShadowMapArray::render_layers(const GladGLContext& gl, const antumbra_scene_data& scene,
                                                     const std::vector<LayerDraw>& draws, const BiasSettings& bias,
                                                     gl::PassProfiler& profiler, bool cull_closed_back_faces) {
    Counts counts;
    const bool reversed = depth_format_info(format_).reversed;
    const bool every_layer = int(draws.size()) == layers_;
    begin_depth_pass(gl, fbo_.get(), resolution_, reversed, every_layer);
    if (!every_layer) {
        const GLfloat far_depth = reversed ? 0.0f : 1.0f;
        for (const LayerDraw& d : draws)
            gl.ClearTexSubImage(texture_.get(), 0, 0, 0, d.layer, resolution_, resolution_, 1, GL_DEPTH_COMPONENT,
                                GL_FLOAT, &far_depth);
    }
    gl.Enable(GL_POLYGON_OFFSET_FILL);

    // Which layers see which instance, as one list of entries (instance-major).
    std::vector<std::vector<Plane>> planes(draws.size());
    for (size_t l = 0; l < draws.size(); ++l)
        if (!draws[l].frustum->empty)
            planes[l] = clip_volume_planes(draws[l].frustum->view_proj, true,
                                           draws[l].frustum->projection == LightProjection::perspective, true);
    struct Batch {
        uint32_t instance;
        int first, count;
    };
    std::vector<Entry> entries;
    std::vector<Batch> batches;
    for (uint32_t i = 0; i < scene.instance_count; ++i) {
        const antumbra_instance_data& inst = scene.instances[i];
        if (!casts_shadow(scene, inst)) continue;
        const Box box = world_box(inst);
        const glm::dmat4 model = plugin::to_dmat4(inst.model);
        const int first = int(entries.size());
        for (size_t l = 0; l < draws.size(); ++l) {
            const LayerDraw& d = draws[l];
            if (d.frustum->empty) continue;
            if ((d.may_cast && i < d.may_cast->size() && !(*d.may_cast)[i]) || outside(planes[l], box)) {
                ++counts.culled;
                continue;
            }
            entries.push_back({glm::mat4(d.frustum->view_proj * model), glm::ivec4(d.layer, 0, 0, 0)});
        }
        if (int(entries.size()) > first) batches.push_back({i, first, int(entries.size()) - first});
    }
    if (entries.empty()) return counts;

    // New storage every pass (orphaning): a previous pass's draws may still read the old.
    if (!entries_) entries_ = gl::make_buffer(gl);
    gl.NamedBufferData(entries_.get(), GLsizeiptr(entries.size() * sizeof(Entry)), entries.data(), GL_STREAM_DRAW);
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, entries_.get());
    gl.UseProgram(program_.get());
    const GLint u_first = gl.GetUniformLocation(program_.get(), "u_first_entry");
    for (const Batch& b : batches) {
        const antumbra_instance_data& inst = scene.instances[b.instance];
        const antumbra_mesh_data& mesh = scene.meshes[inst.mesh_index];
        const CasterRaster raster = caster_raster(bias, mesh.flags);
        apply_caster_raster(gl, raster, reversed);
        // A closed, consistently wound mesh is first met by each ray through a front face:
        // its back faces never hold a map's nearest depth, so they need no setup (half the
        // triangles of every layer, the map pass's main cost on a CPU rasteriser).
        if (cull_closed_back_faces && !raster.cull_front_faces && (mesh.flags & ANTUMBRA_MESH_CLOSED) &&
            !(mesh.flags & ANTUMBRA_MESH_INCONSISTENT_WINDING)) {
            gl.Enable(GL_CULL_FACE);
            gl.CullFace(GL_BACK);
        }
        gl.Uniform1i(u_first, b.first);
        geometry_.bind(gl, mesh);
        gl.DrawElementsInstanced(GL_TRIANGLES, GLsizei(mesh.triangle_count * 3), GL_UNSIGNED_INT, nullptr,
                                 GLsizei(b.count));
        profiler.count_draw(uint64_t(mesh.triangle_count) * uint64_t(b.count));
        ++counts.draws;
        counts.instances += uint32_t(b.count);
    }
    return counts;
}

void ShadowMapArray::bind_for_lookup(const GladGLContext& gl, GLuint compare_unit, int depth_unit) const {
    gl.BindTextureUnit(compare_unit, texture_.get());
    gl.BindSampler(compare_unit, compare_.get());
    if (depth_unit >= 0) {
        gl.BindTextureUnit(GLuint(depth_unit), texture_.get());
        gl.BindSampler(GLuint(depth_unit), depth_.get());
    }
}

uint64_t ShadowMapArray::memory_bytes() const {
    if (!texture_) return 0;
    return uint64_t(resolution_) * uint64_t(resolution_) * uint64_t(layers_) *
           depth_format_info(format_).bytes_per_texel;
}

}  // namespace antumbra::shadow
