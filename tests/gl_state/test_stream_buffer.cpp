// gl::StreamBuffer: every write lands in an aligned region that no write since the
// region's segment was last fenced shares, holds exactly what was written, and a write
// larger than a segment grows the storage. (That queued draws never read a later write's
// bytes is what conformance [batch] checks through arealight and pcss.)
#include <catch2/catch.hpp>

#include "gl/stream_buffer.hpp"
#include "host/egl_context.hpp"

#include <cstdint>
#include <vector>

using antumbra::gl::StreamBuffer;

namespace {

std::vector<uint32_t> pattern(size_t words, uint32_t seed) {
    std::vector<uint32_t> v(words);
    for (size_t i = 0; i < words; ++i) v[i] = seed * 2654435761u + uint32_t(i);
    return v;
}

std::vector<uint32_t> read_back(const GladGLContext& gl, const StreamBuffer::Range& r) {
    std::vector<uint32_t> v(size_t(r.size) / 4);
    gl.GetNamedBufferSubData(r.buffer, r.offset, r.size, v.data());
    return v;
}

}  // namespace

TEST_CASE("stream buffer: aligned, disjoint regions within a cycle, each holding its write", "[stream_buffer]") {
    antumbra::host::EglContext egl(false);
    const GladGLContext& gl = egl.gl();
    GLint alignment = 0;
    gl.GetIntegerv(GL_SHADER_STORAGE_BUFFER_OFFSET_ALIGNMENT, &alignment);
    StreamBuffer stream;
    std::vector<StreamBuffer::Range> ranges;
    const size_t words = 250;  // 1000 bytes: not a multiple of any alignment
    for (uint32_t k = 0; k < 400; ++k) {
        const std::vector<uint32_t> data = pattern(words, k);
        const StreamBuffer::Range r = stream.write(gl, data.data(), data.size() * 4);
        INFO("write " << k << " at " << r.offset);
        CHECK(r.offset % alignment == 0);
        CHECK(r.size == GLsizeiptr(data.size() * 4));
        CHECK(r.offset + r.size <= GLintptr(stream.capacity_bytes()));
        CHECK(read_back(gl, r) == data);
        ranges.push_back(r);
    }
    // Within the writes of one pass over the segments, no two regions overlap.
    const GLintptr segment = GLintptr(stream.capacity_bytes() / StreamBuffer::kSegments);
    const size_t per_cycle = size_t((segment / 1024) * (StreamBuffer::kSegments - 1));
    for (size_t i = 0; i + 1 < ranges.size(); ++i)
        for (size_t j = i + 1; j < ranges.size() && j < i + per_cycle; ++j) {
            const bool disjoint = ranges[i].offset + ranges[i].size <= ranges[j].offset ||
                                  ranges[j].offset + ranges[j].size <= ranges[i].offset;
            if (!disjoint) FAIL("writes " << i << " and " << j << " share bytes");
        }
    // 400 KB through a 64 KiB ring: its regions were reused (after their fences).
    CHECK(ranges.back().offset < ranges[ranges.size() / 2].offset + GLintptr(stream.capacity_bytes()));
    CHECK(stream.capacity_bytes() == 64u * 1024u);
    CHECK(gl.GetError() == GL_NO_ERROR);
}

TEST_CASE("stream buffer: a write larger than a segment grows the storage", "[stream_buffer]") {
    antumbra::host::EglContext egl(false);
    const GladGLContext& gl = egl.gl();
    StreamBuffer stream;
    const std::vector<uint32_t> small = pattern(16, 1), large = pattern(100000, 2);
    const StreamBuffer::Range a = stream.write(gl, small.data(), small.size() * 4);
    CHECK(read_back(gl, a) == small);
    const StreamBuffer::Range b = stream.write(gl, large.data(), large.size() * 4);
    CHECK(stream.capacity_bytes() >= StreamBuffer::kSegments * large.size() * 4);
    CHECK(read_back(gl, b) == large);
    const StreamBuffer::Range c = stream.write(gl, small.data(), small.size() * 4);
    CHECK(read_back(gl, c) == small);
    CHECK(gl.GetError() == GL_NO_ERROR);
}
