#include "unsure_region.hpp"

#include <cstring>

namespace antumbra::arealight {

namespace {

constexpr GLuint kBinding = 2;
constexpr int kHeaderWords = 8;  // bounds min xyz, max xyz, pixels, pixels_with_maps

// The inverse of the shader's ordered_bits: larger floats have larger patterns.
float from_ordered_bits(uint32_t u) {
    const uint32_t bits = (u & 0x80000000u) ? (u & 0x7FFFFFFFu) : ~u;
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

}  // namespace

const char* const kGlslUnsureRegion = R"(
layout(std430, binding = 2) buffer UnsureRegion {
    uint u_unsure_min[3];
    uint u_unsure_max[3];
    uint u_unsure_pixels;
    uint u_unsure_pixels_with_maps;
    uint u_unsure[];  // one flag per viewport pixel, row-major from the viewport's corner
};
uniform ivec3 u_unsure_viewport;  // x, y, width
// The pixel's flag, or -1 outside the viewport (the scissor keeps fragments inside it;
// this keeps a stray one from writing past the buffer).
int unsure_index(ivec2 px) {
    ivec2 q = px - u_unsure_viewport.xy;
    int i = q.y * u_unsure_viewport.z + q.x;
    return q.x >= 0 && q.y >= 0 && q.x < u_unsure_viewport.z && i < u_unsure.length() ? i : -1;
}
bool is_unsure(ivec2 px) {
    int i = unsure_index(px);
    return i >= 0 && u_unsure[i] != 0u;
}
void set_unsure(ivec2 px, uint flag) {
    int i = unsure_index(px);
    if (i >= 0) u_unsure[i] = flag;
}
// Order-preserving bits of a float, so atomicMin / atomicMax on uint give the float bounds.
uint ordered_bits(float f) {
    uint u = floatBitsToUint(f);
    return (u & 0x80000000u) != 0u ? ~u : (u | 0x80000000u);
}
void flag_unsure(ivec2 px, vec3 p, bool reads_maps) {
    set_unsure(px, 1u);
    atomicAdd(u_unsure_pixels, 1u);
    if (!reads_maps) return;
    atomicAdd(u_unsure_pixels_with_maps, 1u);
    for (int a = 0; a < 3; ++a) {
        atomicMin(u_unsure_min[a], ordered_bits(p[a]));
        atomicMax(u_unsure_max[a], ordered_bits(p[a]));
    }
}
)";

void UnsureRegionBuffer::reset(const GladGLContext& gl, int width, int height) {
    const uint64_t bytes = uint64_t(kHeaderWords + uint64_t(width) * uint64_t(height)) * 4u;
    if (!buffer_ || bytes != bytes_) {
        // New storage: a queued pass of the previous frame may still read the old.
        buffer_ = gl::make_buffer(gl);
        gl.NamedBufferStorage(buffer_.get(), GLsizeiptr(bytes), nullptr, GL_DYNAMIC_STORAGE_BIT);
        bytes_ = bytes;
    }
    // Only the header is written here; no queued pass reads it (the previous frame's
    // refinement reads the flags, and its classify pass finished before read()).
    const uint32_t header[kHeaderWords] = {~0u, ~0u, ~0u, 0u, 0u, 0u, 0u, 0u};
    gl.NamedBufferSubData(buffer_.get(), 0, sizeof header, header);
}

void UnsureRegionBuffer::bind(const GladGLContext& gl) const {
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, kBinding, buffer_.get());
}

UnsureRegion UnsureRegionBuffer::read(const GladGLContext& gl) const {
    gl.MemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    GLsync fence = gl.FenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    while (gl.ClientWaitSync(fence, GL_SYNC_FLUSH_COMMANDS_BIT, 1000000000u) == GL_TIMEOUT_EXPIRED) {
    }
    gl.DeleteSync(fence);
    uint32_t header[kHeaderWords];
    gl.GetNamedBufferSubData(buffer_.get(), 0, sizeof header, header);
    UnsureRegion region;
    region.pixels = header[6];
    region.pixels_with_maps = header[7];
    if (region.pixels_with_maps > 0)
        for (int a = 0; a < 3; ++a) {
            region.view_box.min[a] = from_ordered_bits(header[a]);
            region.view_box.max[a] = from_ordered_bits(header[3 + a]);
        }
    return region;
}

}  // namespace antumbra::arealight
