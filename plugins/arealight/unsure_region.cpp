#include "unsure_region.hpp"

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

namespace antumbra::arealight {

namespace {

constexpr GLuint kBinding = 2;
// Bounds min xyz, max xyz, pixels, pixels_with_maps, the tiles' DrawArraysIndirectCommand,
// then the listed tiles' bounds (min column, min row, max column, max row).
constexpr int kHeaderWords = 16;
constexpr GLintptr kTileCommandOffset = 8 * 4;

struct TileGrid {
    int columns, count;
};
TileGrid tile_grid(int width, int height) {
    const int columns = (width + kUnsureTileSize - 1) / kUnsureTileSize;
    const int rows = (height + kUnsureTileSize - 1) / kUnsureTileSize;
    return {columns, columns * rows};
}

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
    uint u_unsure_tile_command[4];  // DrawArraysIndirectCommand: 6 vertices x [1] tiles listed
    uint u_unsure_tile_bounds[4];   // the listed tiles' min column, min row, max column, max row
    // One flag per tile, then the list of flagged tiles, then one flag per viewport pixel
    // (tiles and pixels row-major from the viewport's corner).
    uint u_unsure[];
};
uniform ivec4 u_unsure_viewport;  // x, y, width, height
uniform ivec2 u_unsure_tiles;     // tile columns, tiles
const int kUnsureTileSize = UNSURE_TILE_SIZE;
// The pixel's flag, or -1 outside the viewport (the scissor keeps fragments inside it;
// this keeps a stray one from writing past the buffer).
int unsure_index(ivec2 px) {
    ivec2 q = px - u_unsure_viewport.xy;
    int i = 2 * u_unsure_tiles.y + q.y * u_unsure_viewport.z + q.x;
    return q.x >= 0 && q.y >= 0 && q.x < u_unsure_viewport.z && i < u_unsure.length() ? i : -1;
}
// Lists px's tile for the refinement pass, once: the first pixel to flag it appends it.
void list_tile(ivec2 px) {
    ivec2 cell = (px - u_unsure_viewport.xy) / kUnsureTileSize;
    int tile = cell.y * u_unsure_tiles.x + cell.x;
    if (atomicExchange(u_unsure[tile], 1u) != 0u) return;
    u_unsure[u_unsure_tiles.y + int(atomicAdd(u_unsure_tile_command[1], 1u))] = uint(tile);
    atomicMin(u_unsure_tile_bounds[0], uint(cell.x));
    atomicMin(u_unsure_tile_bounds[1], uint(cell.y));
    atomicMax(u_unsure_tile_bounds[2], uint(cell.x));
    atomicMax(u_unsure_tile_bounds[3], uint(cell.y));
}
// Whether px's tile is listed (some pixel of it was flagged).
bool in_listed_tile(ivec2 px) {
    if (unsure_index(px) < 0) return false;
    ivec2 cell = (px - u_unsure_viewport.xy) / kUnsureTileSize;
    return u_unsure[cell.y * u_unsure_tiles.x + cell.x] != 0u;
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
    if (unsure_index(px) < 0) return;
    set_unsure(px, 1u);
    list_tile(px);
    atomicAdd(u_unsure_pixels, 1u);
    if (!reads_maps) return;
    atomicAdd(u_unsure_pixels_with_maps, 1u);
    for (int a = 0; a < 3; ++a) {
        atomicMin(u_unsure_min[a], ordered_bits(p[a]));
        atomicMax(u_unsure_max[a], ordered_bits(p[a]));
    }
}
)";

const char* const kGlslUnsureTileVertex = R"(
// Instance i covers the i-th listed tile (two triangles), clipped to the viewport.
void main() {
    int tile = int(u_unsure[u_unsure_tiles.y + gl_InstanceID]);
    const ivec2 corners[6] = ivec2[6](ivec2(0, 0), ivec2(1, 0), ivec2(1, 1), ivec2(0, 0), ivec2(1, 1), ivec2(0, 1));
    ivec2 cell = ivec2(tile % u_unsure_tiles.x, tile / u_unsure_tiles.x);
    ivec2 q = min((cell + corners[gl_VertexID]) * kUnsureTileSize, u_unsure_viewport.zw);
    gl_Position = vec4(vec2(q) / vec2(u_unsure_viewport.zw) * 2.0 - 1.0, 0.0, 1.0);
}
)";

void set_unsure_uniforms(const GladGLContext& gl, GLuint program, const int* viewport) {
    const TileGrid grid = tile_grid(viewport[2], viewport[3]);
    gl.ProgramUniform4i(program, gl.GetUniformLocation(program, "u_unsure_viewport"), viewport[0], viewport[1],
                        viewport[2], viewport[3]);
    gl.ProgramUniform2i(program, gl.GetUniformLocation(program, "u_unsure_tiles"), grid.columns, grid.count);
}

std::string unsure_region_defines() { return "#define UNSURE_TILE_SIZE " + std::to_string(kUnsureTileSize) + "\n"; }

void UnsureRegionBuffer::reset(const GladGLContext& gl, const int* viewport) {
    const int width = viewport[2], height = viewport[3];
    std::copy(viewport, viewport + 4, viewport_);
    const TileGrid grid = tile_grid(width, height);
    tile_columns_ = grid.columns;
    tiles_ = grid.count;
    const uint64_t bytes = uint64_t(kHeaderWords + 2 * uint64_t(tiles_) + uint64_t(width) * uint64_t(height)) * 4u;
    if (!buffer_ || bytes != bytes_) {
        // New storage: a queued pass of the previous frame may still read the old.
        buffer_ = gl::make_buffer(gl);
        gl.NamedBufferStorage(buffer_.get(), GLsizeiptr(bytes), nullptr, GL_DYNAMIC_STORAGE_BIT);
        bytes_ = bytes;
    }
    // Only the header and the tile flags are written here; no queued pass reads them (the
    // previous frame's refinement reads the pixel flags and the tile list, its indirect
    // draw took the command when it was issued after read(), and its classify pass, the
    // one writer of the tile flags, finished before read()).
    std::vector<uint32_t> head(size_t(kHeaderWords + tiles_), 0u);
    head[0] = head[1] = head[2] = ~0u;
    head[8] = 6u;  // vertices per tile; [9] instances (tiles), [10] first, [11] base instance
    head[12] = head[13] = ~0u;  // the listed tiles' bounds: empty
    gl.NamedBufferSubData(buffer_.get(), 0, GLsizeiptr(head.size() * 4u), head.data());
}

void UnsureRegionBuffer::draw_flagged_tiles(const GladGLContext& gl) {
    if (!empty_vao_) empty_vao_ = gl::make_vertex_array(gl);
    gl.BindVertexArray(empty_vao_.get());
    gl.BindBuffer(GL_DRAW_INDIRECT_BUFFER, buffer_.get());
    gl.DrawArraysIndirect(GL_TRIANGLES, reinterpret_cast<const void*>(kTileCommandOffset));
}

void UnsureRegionBuffer::bind(const GladGLContext& gl) const {
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, kBinding, buffer_.get());
}

UnsureRegion UnsureRegionBuffer::read(const GladGLContext& gl) const {
    // The refinement's indirect draw reads the tile count the classify pass wrote.
    gl.MemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT);
    GLsync fence = gl.FenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    while (gl.ClientWaitSync(fence, GL_SYNC_FLUSH_COMMANDS_BIT, 1000000000u) == GL_TIMEOUT_EXPIRED) {
    }
    gl.DeleteSync(fence);
    uint32_t header[kHeaderWords];
    gl.GetNamedBufferSubData(buffer_.get(), 0, sizeof header, header);
    UnsureRegion region;
    region.pixels = header[6];
    region.pixels_with_maps = header[7];
    region.tiles = header[9];
    if (region.tiles > 0) {
        const int* vp = viewport_;
        const int x0 = int(header[12]) * kUnsureTileSize, y0 = int(header[13]) * kUnsureTileSize;
        const int x1 = std::min(int(header[14] + 1) * kUnsureTileSize, vp[2]);
        const int y1 = std::min(int(header[15] + 1) * kUnsureTileSize, vp[3]);
        region.tile_box = {vp[0] + x0, vp[1] + y0, x1 - x0, y1 - y0};
    }
    if (region.pixels_with_maps > 0)
        for (int a = 0; a < 3; ++a) {
            region.view_box.min[a] = from_ordered_bits(header[a]);
            region.view_box.max[a] = from_ordered_bits(header[3 + a]);
        }
    return region;
}

}  // namespace antumbra::arealight
