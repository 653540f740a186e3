#include "core/depth_bounds.hpp"

#include "gl/shader.hpp"
#include "gl/state.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace antumbra::core {

namespace {

// One work group per tile; each invocation reads one pixel and folds it into the tile's
// bounds with atomics on the float's bits (depth is >= 0, where unsigned order is float order).
const char* const kReduceShader = R"(
layout(local_size_x = 16, local_size_y = 16) in;
layout(binding = 0) uniform sampler2D u_depth;
layout(std430, binding = 0) buffer Tiles { uint bounds[]; };
uniform ivec4 u_viewport;
void main() {
    uvec2 local = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(local, uvec2(u_viewport.zw)))) return;
    float d = clamp(texelFetch(u_depth, u_viewport.xy + ivec2(local), 0).r, 0.0, 1.0);
    uint tile = gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x;
    atomicMin(bounds[2u * tile], floatBitsToUint(d));
    atomicMax(bounds[2u * tile + 1u], floatBitsToUint(d));
}
)";

}  // namespace

DepthTiles DepthBounds::reduce(antumbra_context& ctx, const antumbra_frame_desc& frame) {
    const GladGLContext& gl = ctx.gl;
    DepthTiles out;
    if (failed_) {
        out.why_invalid = error_;
        return out;
    }
    GLint mode = GL_DEPTH_COMPONENT;
    gl.GetTextureParameteriv(frame.depth_texture, GL_DEPTH_STENCIL_TEXTURE_MODE, &mode);
    if (mode != GL_DEPTH_COMPONENT) {
        out.why_invalid = "the depth texture samples its stencil";
        return out;
    }
    const int width = frame.viewport[2], height = frame.viewport[3];
    out.columns = (width + DepthTiles::kTile - 1) / DepthTiles::kTile;
    out.rows = (height + DepthTiles::kTile - 1) / DepthTiles::kTile;
    const size_t count = size_t(out.columns) * size_t(out.rows);

    const gl::StateSnapshot host = gl::StateSnapshot::capture(gl, gl::StateScope{});
    if (!program_) {
        std::string error;
        program_ = gl::build_program(gl, {{GL_COMPUTE_SHADER, kReduceShader}}, "", error);
        if (!program_) {
            host.restore(gl);
            failed_ = true;
            error_ = "the depth reduction did not build: " + error;
            ctx.log(ANTUMBRA_LOG_WARNING, "antumbra_plan: " + error_ + " (culling by the camera frustum only)");
            out.why_invalid = error_;
            return out;
        }
        nearest_ = gl::make_sampler(gl);
        gl.SamplerParameteri(nearest_.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl.SamplerParameteri(nearest_.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        // Sampler state wins over a host texture whose compare mode is on.
        gl.SamplerParameteri(nearest_.get(), GL_TEXTURE_COMPARE_MODE, GL_NONE);
    }
    if (count > capacity_) {
        tiles_ = gl::make_buffer(gl);
        gl.NamedBufferStorage(tiles_.get(), GLsizeiptr(count * 2 * sizeof(uint32_t)), nullptr, GL_DYNAMIC_STORAGE_BIT);
        capacity_ = count;
    }
    std::vector<uint32_t> bounds(count * 2);
    for (size_t t = 0; t < count; ++t) {
        bounds[2 * t] = 0x7F800000u;  // +inf: above any depth
        bounds[2 * t + 1] = 0u;
    }
    gl.NamedBufferSubData(tiles_.get(), 0, GLsizeiptr(bounds.size() * sizeof(uint32_t)), bounds.data());
    gl.UseProgram(program_.get());
    gl.ProgramUniform4i(program_.get(), gl.GetUniformLocation(program_.get(), "u_viewport"), frame.viewport[0],
                        frame.viewport[1], width, height);
    gl.BindTextureUnit(0, frame.depth_texture);
    gl.BindSampler(0, nearest_.get());
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, tiles_.get());
    gl.DispatchCompute(GLuint(out.columns), GLuint(out.rows), 1);
    gl.MemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    // The one wait of the reduction: a few bytes per tile, once per plan.
    gl.GetNamedBufferSubData(tiles_.get(), 0, GLsizeiptr(bounds.size() * sizeof(uint32_t)), bounds.data());
    host.restore(gl);

    out.lo.resize(count);
    out.hi.resize(count);
    for (size_t t = 0; t < count; ++t) {
        float lo, hi;
        std::memcpy(&lo, &bounds[2 * t], sizeof lo);
        std::memcpy(&hi, &bounds[2 * t + 1], sizeof hi);
        out.lo[t] = lo;
        out.hi[t] = hi;
    }
    out.valid = true;
    return out;
}

namespace {

cull::Box transformed(const cull::Box& b, const glm::dmat4& m) {
    cull::Box out;
    for (int k = 0; k < 8; ++k) {
        const glm::dvec4 p = m * glm::dvec4(b.lo[0] + (k & 1) * (b.hi[0] - b.lo[0]),
                                            b.lo[1] + ((k >> 1) & 1) * (b.hi[1] - b.lo[1]),
                                            b.lo[2] + ((k >> 2) & 1) * (b.hi[2] - b.lo[2]), 1.0);
        out.add(std::array<double, 3>{p.x, p.y, p.z});
    }
    return out;
}

}  // namespace

VisibleDepth::VisibleDepth(const DepthTiles& tiles, const antumbra_frame_desc& frame) {
    if (!tiles.valid) return;
    const glm::dmat4 view = glm::make_mat4(frame.view);
    const glm::dmat4 inverse_view = glm::inverse(view);
    std::memcpy(view_, glm::value_ptr(view), sizeof view_);
    std::memcpy(inverse_view_, glm::value_ptr(inverse_view), sizeof inverse_view_);
    const glm::dmat4 inverse_projection = glm::inverse(glm::make_mat4(frame.projection));
    const bool zero_to_one = frame.depth_range == ANTUMBRA_DEPTH_ZERO_TO_ONE;
    // A margin over float rounding of the stored depth (24-bit and 32-bit float buffers).
    const double slack = 4.0 / double(1 << 24);
    const double width = frame.viewport[2], height = frame.viewport[3];
    for (int row = 0; row < tiles.rows; ++row)
        for (int column = 0; column < tiles.columns; ++column) {
            const size_t t = size_t(row) * size_t(tiles.columns) + size_t(column);
            if (tiles.lo[t] > tiles.hi[t]) continue;  // no pixel (cannot happen inside the viewport)
            const double x[2] = {2.0 * column * DepthTiles::kTile / width - 1.0,
                                 std::min(1.0, 2.0 * (column + 1) * DepthTiles::kTile / width - 1.0)};
            const double y[2] = {2.0 * row * DepthTiles::kTile / height - 1.0,
                                 std::min(1.0, 2.0 * (row + 1) * DepthTiles::kTile / height - 1.0)};
            const double d[2] = {std::max(0.0, double(tiles.lo[t]) - slack), std::min(1.0, double(tiles.hi[t]) + slack)};
            cull::Box box;
            for (int k = 0; k < 8; ++k) {
                const double z = zero_to_one ? d[(k >> 2) & 1] : 2.0 * d[(k >> 2) & 1] - 1.0;
                const glm::dvec4 p = inverse_projection * glm::dvec4(x[k & 1], y[(k >> 1) & 1], z, 1.0);
                if (!(std::abs(p.w) > 1e-12)) return;  // a depth at infinity: no bounds at all
                const glm::dvec3 q = glm::dvec3(p) / p.w;
                box.add(std::array<double, 3>{q.x, q.y, q.z});
            }
            tiles_.push_back(box);
            all_.add(box);
        }
    bounded_ = true;
}

bool VisibleDepth::meets_sphere(const double centre[3], double radius) const {
    if (!bounded_) return true;
    const glm::dvec3 c = glm::dvec3(glm::make_mat4(view_) * glm::dvec4(centre[0], centre[1], centre[2], 1.0));
    const double reach = radius * (1.0 + 1e-6) + 1e-9;
    for (const cull::Box& b : tiles_) {
        const glm::dvec3 nearest = glm::clamp(c, glm::dvec3(b.lo[0], b.lo[1], b.lo[2]), glm::dvec3(b.hi[0], b.hi[1], b.hi[2]));
        if (glm::length(c - nearest) <= reach) return true;
    }
    return false;
}

cull::Box VisibleDepth::visible_part(const cull::Box& world) const {
    if (!bounded_ || world.empty()) return world;
    const cull::Box in_view = transformed(world, glm::make_mat4(view_));
    if (!in_view.meets(all_)) return {};
    cull::Box seen;  // view space: around the box's overlap with each tile it meets
    for (const cull::Box& b : tiles_)
        if (in_view.meets(b)) seen.add(in_view.clipped(b));
    if (seen.empty()) return {};
    // Back to world space, and never beyond the box itself (the round trip only grows it).
    return transformed(seen, glm::make_mat4(inverse_view_)).clipped(world);
}

}  // namespace antumbra::core
