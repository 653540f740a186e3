// A buffer rewritten many times per frame (per-light or per-batch data for shader storage
// or uniform blocks) whose writes never touch bytes a queued command may still read.
//
// Why not glNamedBufferData per upload: GL promises that re-specifying a buffer leaves
// queued commands reading the old contents, but Mesa turns a re-specification of the same
// size into an in-place write, and llvmpipe 22.3 then does not wait for fragment shaders
// of queued draws that read the buffer as an SSBO: a mask rendered just before the next
// upload read some of the next upload's data (arealight and pcss masks differed between
// identical runs; none did with LP_NUM_THREADS=0 or a glFinish before each upload).
//
// Instead: one persistently mapped, coherent storage split into kSegments segments used
// in turn. Each write() takes the next aligned region of the current segment; leaving a
// segment places a fence after every command issued so far, and a segment is written
// again only after its fence has signalled (by then, on a GPU, a long time ago: the wait
// costs nothing in steady state). A write larger than a segment grows the storage; the
// old storage is released only after the commands queued on it have finished.
//
// Rules: [gl] every call on the context that made it. A Range stays valid for every
// command issued before the next write() (issue the draws that read it first). Not
// copyable; the destructor unmaps and deletes (context current).
#pragma once

#include "gl/objects.hpp"

#include <glad/gl.h>

#include <cstddef>
#include <cstdint>

namespace antumbra::gl {

class StreamBuffer {
public:
    struct Range {
        GLuint buffer = 0;
        GLintptr offset = 0;
        GLsizeiptr size = 0;
    };

    StreamBuffer() = default;
    StreamBuffer(const StreamBuffer&) = delete;
    StreamBuffer& operator=(const StreamBuffer&) = delete;
    ~StreamBuffer();

    // Copies `bytes` (> 0) of `data` into a region that no queued command reads and
    // returns it; aligned for shader storage and uniform block bindings.
    Range write(const GladGLContext& gl, const void* data, size_t bytes);

    // glBindBufferRange(target, index, range...).
    static void bind(const GladGLContext& gl, GLenum target, GLuint index, const Range& range);

    uint64_t capacity_bytes() const { return capacity_; }

    static constexpr int kSegments = 4;

private:
    void allocate(const GladGLContext& gl, size_t capacity);
    void release();
    static void wait(const GladGLContext& gl, GLsync fence);

    const GladGLContext* gl_ = nullptr;
    Buffer buffer_;
    unsigned char* mapped_ = nullptr;
    size_t capacity_ = 0;   // kSegments segments of capacity_ / kSegments bytes
    size_t alignment_ = 0;  // of offsets for SSBO and UBO bindings
    size_t head_ = 0;       // next free byte
    int segment_ = 0;       // the segment head_ is in
    GLsync fences_[kSegments] = {};  // placed when leaving each segment; 0 = free
};

}  // namespace antumbra::gl
