#include "shadow/tile_light_culling.hpp"

#include "plugin/frame_math.hpp"

#include "gl/shader.hpp"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace antumbra::shadow {

namespace {

// One work group per tile, one invocation per pixel column of it: each folds its column's
// points into a box in registers, and the first folds the columns' boxes. No atomics: on a
// CPU driver a shared-memory atomic per pixel costs more than the rest of the reduction.
const char* const kReduceShader = R"(
layout(local_size_x = TILE) in;
layout(std430, binding = 0) writeonly buffer TileBoxes { vec4 boxes[]; };
shared vec3 s_lo[TILE], s_hi[TILE];
shared int s_state[TILE];  // 0 no surface, 1 points, 2 a non-finite point
void main() {
    int column = int(gl_LocalInvocationID.x);
    ivec2 first = ivec2(gl_WorkGroupID.xy) * TILE + ivec2(column, 0);
    vec3 lo = vec3(0.0), hi = vec3(0.0);
    int state = 0;
    if (first.x < u_viewport.z) {
        int rows = min(TILE, u_viewport.w - first.y);
        for (int r = 0; r < rows; ++r) {
            ivec2 px = u_viewport.xy + first + ivec2(0, r);
            float depth = scene_depth(px);
            if (is_background(depth)) continue;
            // The point the resolve reconstructs for this pixel (gl_FragCoord is px + 0.5).
            vec3 p = view_position(vec2(px) + 0.5, depth);
            if (any(isnan(p)) || any(isinf(p))) {
                state = 2;
            } else if (state == 0) {
                lo = p;
                hi = p;
                state = 1;
            } else {
                lo = min(lo, p);
                hi = max(hi, p);
            }
        }
    }
    s_lo[column] = lo;
    s_hi[column] = hi;
    s_state[column] = state;
    barrier();
    if (column == 0) {
        for (int c = 1; c < TILE; ++c) {
            if (s_state[c] == 0) continue;
            if (state == 0) {
                lo = s_lo[c];
                hi = s_hi[c];
            } else {
                lo = min(lo, s_lo[c]);
                hi = max(hi, s_hi[c]);
            }
            state = max(state == 0 ? 1 : state, s_state[c]);
        }
        uint tile = gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x;
        boxes[2u * tile] = vec4(lo, float(state));
        boxes[2u * tile + 1u] = vec4(hi, 0.0);
    }
}
)";

// One invocation per tile: which of the group's lights may reach a point of its box. The
// margins are far above float rounding here and wider than surface_in_reach()'s, so a light
// left out reaches no pixel of the tile.
const char* const kCullShader = R"(
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer TileBoxes { vec4 boxes[]; };
layout(std430, binding = 1) writeonly buffer TileEntries { uint entries[]; };
layout(std430, binding = 2) buffer TileCommands { uint commands[]; };
uniform int u_columns;
uniform int u_tile_count;
uniform int u_entry_base;  // this group's first entry
uniform int u_group;
uniform int u_light_count;
uniform vec4 u_sphere[MAX_TILE_LIGHTS];  // view-space position, widened range (< 0: unbounded)
uniform vec4 u_cone[MAX_TILE_LIGHTS];    // direction, widened cos (<= 0: no cone test)
uniform float u_sin[MAX_TILE_LIGHTS];    // sine of the widened angle

bool reaches(int i, vec3 lo, vec3 hi) {
    vec4 s = u_sphere[i];
    if (s.w < 0.0) return true;
    vec3 nearest = clamp(s.xyz, lo, hi);
    vec3 d = s.xyz - nearest;
    if (dot(d, d) > s.w * s.w) return false;
    vec4 c = u_cone[i];
    if (!(c.w > 0.0)) return true;
    // The cone against the box's bounding sphere (Wronski's test): a lower bound of the
    // distance from the sphere's centre to the cone, so only a sphere surely outside is culled.
    vec3 centre = 0.5 * (lo + hi);
    vec3 v = centre - s.xyz;
    float v_len = length(v);
    float radius = 0.5 * length(hi - lo);
    radius += 1e-3 * (radius + v_len);
    float along = dot(v, c.xyz);
    float across = sqrt(max(v_len * v_len - along * along, 0.0));
    if (c.w * across - along * u_sin[i] > radius) return false;  // beside the cone
    if (along < -radius) return false;                           // behind the apex
    if (along > radius + s.w) return false;                      // past the range
    return true;
}

void main() {
    int tile = int(gl_GlobalInvocationID.x);
    if (tile >= u_tile_count) return;
    vec4 a = boxes[2 * tile], b = boxes[2 * tile + 1];
    if (a.w == 0.0) return;  // no surface: nothing to resolve
    uint mask = 0u;
    if (a.w > 1.5) {
        mask = (1u << uint(u_light_count)) - 1u;
    } else {
        float extent = max(max(abs(a.x), abs(a.y)), max(max(abs(a.z), abs(b.x)), max(abs(b.y), abs(b.z))));
        float pad = 1e-4 * extent + 1e-30;
        vec3 lo = a.xyz - pad, hi = b.xyz + pad;
        for (int i = 0; i < u_light_count; ++i)
            if (reaches(i, lo, hi)) mask |= 1u << uint(i);
    }
    if (mask == 0u) return;
    uint slot = atomicAdd(commands[4 * u_group + 1], 1u);
    uint at = 2u * (uint(u_entry_base) + slot);
    entries[at] = uint(tile % u_columns) | (uint(tile / u_columns) << 16);
    entries[at + 1u] = mask;
}
)";

void uniform_int(const GladGLContext& gl, GLuint program, const char* name, int value) {
    gl.ProgramUniform1i(program, gl.GetUniformLocation(program, name), value);
}

// Buffer storage of at least `bytes`, re-made (contents lost) when it must grow.
void ensure_storage(const GladGLContext& gl, gl::Buffer& buffer, size_t& capacity, size_t needed, size_t unit) {
    if (buffer && needed <= capacity) return;
    capacity = std::max(needed, capacity * 2);
    buffer = gl::make_buffer(gl);
    gl.NamedBufferStorage(buffer.get(), GLsizeiptr(capacity * unit), nullptr, GL_DYNAMIC_STORAGE_BIT);
}

}  // namespace

const char* const kGlslTileQuadVertex = R"(
layout(location = 0) in uvec2 a_tile;  // (column | row << 16, light mask)
uniform ivec4 u_viewport;
flat out uint v_tile_lights;
void main() {
    const ivec2 corners[6] = ivec2[6](ivec2(0, 0), ivec2(1, 0), ivec2(0, 1), ivec2(0, 1), ivec2(1, 0), ivec2(1, 1));
    ivec2 lo = ivec2(int(a_tile.x & 0xFFFFu), int(a_tile.x >> 16)) * TILE;
    ivec2 hi = min(lo + TILE, u_viewport.zw);
    ivec2 c = corners[gl_VertexID];
    // Tile edges fall on pixel edges, half a pixel from every centre: each pixel of the
    // tile is covered once, whatever the rounding of this division.
    vec2 at = vec2(c.x != 0 ? hi.x : lo.x, c.y != 0 ? hi.y : lo.y);
    gl_Position = vec4(at / vec2(u_viewport.zw) * 2.0 - 1.0, 0.0, 1.0);
    v_tile_lights = a_tile.y;
}
)";

TileLightReach tile_light_reach(const antumbra_plugin_frame& frame, const antumbra_plugin_light_desc& light) {
    TileLightReach r;
    const bool spot = light.type == ANTUMBRA_LIGHT_SPOT;
    if (!(spot || light.type == ANTUMBRA_LIGHT_POINT) || !(light.range > 0.0) || !std::isfinite(light.range))
        return r;
    const glm::dmat4 view = plugin::to_dmat4(frame.view);
    const glm::dvec3 p = glm::dvec3(view * glm::dvec4(light.position[0], light.position[1], light.position[2], 1.0));
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return r;
    r.bounded = true;
    r.position[0] = p.x;
    r.position[1] = p.y;
    r.position[2] = p.z;
    r.range = light.range;
    if (spot) {
        const glm::dvec3 d =
            glm::normalize(glm::dmat3(view) * glm::dvec3(light.direction[0], light.direction[1], light.direction[2]));
        if (std::isfinite(d.x) && std::isfinite(d.y) && std::isfinite(d.z)) {
            r.direction[0] = d.x;
            r.direction[1] = d.y;
            r.direction[2] = d.z;
            r.cos_cone = std::cos(light.spot_angle);
        }
    }
    return r;
}

bool TileLightCulling::build(const GladGLContext& gl, std::string& error) {
    if (reduce_program_ && cull_program_) return true;
    if (failed_) {
        error = error_;
        return false;
    }
    const std::string defines = "#define TILE " + std::to_string(kTile) + "\n#define MAX_TILE_LIGHTS " +
                                std::to_string(kMaxTileLights) + "\n";
    reduce_program_ = gl::build_program(
        gl, {{GL_COMPUTE_SHADER, std::string(plugin::kGlslScreenFrame) + kReduceShader}}, defines, error);
    if (reduce_program_) cull_program_ = gl::build_program(gl, {{GL_COMPUTE_SHADER, kCullShader}}, defines, error);
    if (!reduce_program_ || !cull_program_) {
        failed_ = true;  // no second try each batch
        error_ = "the tiled light culling did not build: " + error;
        error = error_;
        return false;
    }
    return true;
}

bool TileLightCulling::reduce(const GladGLContext& gl, const antumbra_plugin_frame& frame, int groups,
                              std::string& error) {
    if (!build(gl, error)) return false;
    columns_ = (frame.viewport[2] + kTile - 1) / kTile;
    rows_ = (frame.viewport[3] + kTile - 1) / kTile;
    groups_ = std::max(groups, 1);
    const size_t tiles = size_t(columns_) * size_t(rows_);
    ensure_storage(gl, boxes_, box_capacity_, tiles, 2 * 4 * sizeof(float));
    ensure_storage(gl, entries_, entry_capacity_, tiles * size_t(groups_), 2 * sizeof(uint32_t));
    ensure_storage(gl, commands_, command_capacity_, size_t(groups_), 4 * sizeof(uint32_t));
    // Every list empty: six vertices per tile, no tile yet.
    std::vector<uint32_t> commands(size_t(groups_) * 4, 0u);
    for (int g = 0; g < groups_; ++g) commands[size_t(g) * 4] = 6;
    gl.NamedBufferSubData(commands_.get(), 0, GLsizeiptr(commands.size() * sizeof(uint32_t)), commands.data());

    const GLuint program = reduce_program_.get();
    frame_.bind(gl, program, frame);
    gl.UseProgram(program);
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, boxes_.get());
    gl.DispatchCompute(GLuint(columns_), GLuint(rows_), 1);
    gl.MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    return true;
}

void TileLightCulling::cull(const GladGLContext& gl, const TileLightReach* lights, int count, int group) {
    const GLuint program = cull_program_.get();
    count = std::clamp(count, 0, kMaxTileLights);
    float sphere[4 * kMaxTileLights] = {}, cone[4 * kMaxTileLights] = {}, sine[kMaxTileLights] = {};
    for (int i = 0; i < count; ++i) {
        const TileLightReach& r = lights[i];
        float* s = &sphere[4 * i];
        float* c = &cone[4 * i];
        s[3] = -1.0f;  // unbounded
        if (!r.bounded) continue;
        for (int k = 0; k < 3; ++k) {
            s[k] = float(r.position[k]);
            c[k] = float(r.direction[k]);
        }
        // Wider than surface_in_reach() (range x 1.0001, cos - 1e-4) by an order of magnitude.
        s[3] = float(r.range * (1.0 + 1e-3));
        const double cos_wide = r.cos_cone - 1e-3;
        c[3] = cos_wide > 0.0 ? float(cos_wide) : 0.0f;
        sine[i] = cos_wide > 0.0 ? float(std::sqrt(std::max(0.0, 1.0 - cos_wide * cos_wide)) * (1.0 + 1e-4)) : 0.0f;
    }
    const int tiles = columns_ * rows_;
    uniform_int(gl, program, "u_columns", columns_);
    uniform_int(gl, program, "u_tile_count", tiles);
    uniform_int(gl, program, "u_entry_base", tiles * group);
    uniform_int(gl, program, "u_group", group);
    uniform_int(gl, program, "u_light_count", count);
    gl.ProgramUniform4fv(program, gl.GetUniformLocation(program, "u_sphere"), kMaxTileLights, sphere);
    gl.ProgramUniform4fv(program, gl.GetUniformLocation(program, "u_cone"), kMaxTileLights, cone);
    gl.ProgramUniform1fv(program, gl.GetUniformLocation(program, "u_sin"), kMaxTileLights, sine);
    gl.UseProgram(program);
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, boxes_.get());
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, entries_.get());
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, commands_.get());
    gl.DispatchCompute(GLuint((tiles + 63) / 64), 1, 1);
    // The list is read as vertex attributes and its length as the indirect command.
    gl.MemoryBarrier(GL_COMMAND_BARRIER_BIT | GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
}

void TileLightCulling::draw(const GladGLContext& gl, GLuint program, int group) {
    if (!tile_vao_) {
        tile_vao_ = gl::make_vertex_array(gl);
        const GLuint vao = tile_vao_.get();
        gl.EnableVertexArrayAttrib(vao, 0);
        gl.VertexArrayAttribIFormat(vao, 0, 2, GL_UNSIGNED_INT, 0);
        gl.VertexArrayAttribBinding(vao, 0, 0);
        gl.VertexArrayBindingDivisor(vao, 0, 1);
    }
    const GLuint vao = tile_vao_.get();
    const GLintptr first = GLintptr(size_t(columns_) * size_t(rows_) * size_t(group) * 2 * sizeof(uint32_t));
    gl.VertexArrayVertexBuffer(vao, 0, entries_.get(), first, GLsizei(2 * sizeof(uint32_t)));
    gl.UseProgram(program);
    gl.BindVertexArray(vao);
    gl.BindBuffer(GL_DRAW_INDIRECT_BUFFER, commands_.get());
    gl.DrawArraysIndirect(GL_TRIANGLES, reinterpret_cast<const void*>(uintptr_t(group) * 4 * sizeof(uint32_t)));
}

std::vector<TileLightCulling::Tile> TileLightCulling::read_list(const GladGLContext& gl, int group) const {
    std::vector<Tile> out;
    if (!commands_ || group < 0 || group >= groups_) return out;
    gl.MemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    uint32_t command[4] = {};
    gl.GetNamedBufferSubData(commands_.get(), GLintptr(size_t(group) * sizeof command), sizeof command, command);
    const size_t tiles = size_t(columns_) * size_t(rows_);
    const uint32_t count = std::min<uint32_t>(command[1], uint32_t(tiles));
    std::vector<uint32_t> entries(size_t(count) * 2);
    if (count > 0)
        gl.GetNamedBufferSubData(entries_.get(), GLintptr(tiles * size_t(group) * 2 * sizeof(uint32_t)),
                                 GLsizeiptr(entries.size() * sizeof(uint32_t)), entries.data());
    for (uint32_t k = 0; k < count; ++k)
        out.push_back({int(entries[2 * k] & 0xFFFFu), int(entries[2 * k] >> 16), entries[2 * k + 1]});
    return out;
}

}  // namespace antumbra::shadow
