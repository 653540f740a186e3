#include "gl/stream_buffer.hpp"

#include <algorithm>
#include <cstring>

namespace antumbra::gl {

namespace {

constexpr size_t kMinCapacity = size_t(64) << 10;

size_t round_up(size_t value, size_t multiple) { return (value + multiple - 1) / multiple * multiple; }

}  // namespace

StreamBuffer::~StreamBuffer() { release(); }

void StreamBuffer::wait(const GladGLContext& gl, GLsync fence) {
    // Flush once so the fence is submitted, then wait as long as it takes: the region is
    // about to be overwritten, and going on early would be the very race this avoids.
    GLbitfield flags = GL_SYNC_FLUSH_COMMANDS_BIT;
    for (;;) {
        const GLenum r = gl.ClientWaitSync(fence, flags, GLuint64(1000000000));
        if (r != GL_TIMEOUT_EXPIRED) break;  // signalled, or WAIT_FAILED (lost context)
        flags = 0;
    }
    gl.DeleteSync(fence);
}

void StreamBuffer::release() {
    if (!gl_) return;
    const GladGLContext& gl = *gl_;
    for (GLsync& f : fences_) {
        if (f) gl.DeleteSync(f);
        f = nullptr;
    }
    if (buffer_ && mapped_) gl.UnmapNamedBuffer(buffer_.get());
    mapped_ = nullptr;
    buffer_.reset();
    capacity_ = 0;
}

void StreamBuffer::allocate(const GladGLContext& gl, size_t capacity) {
    if (buffer_) {
        // The old storage may still be read by queued commands: release it once they are done.
        wait(gl, gl.FenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0));
        release();
    }
    gl_ = &gl;
    if (alignment_ == 0) {
        GLint ssbo = 0, ubo = 0;
        gl.GetIntegerv(GL_SHADER_STORAGE_BUFFER_OFFSET_ALIGNMENT, &ssbo);
        gl.GetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &ubo);
        alignment_ = size_t(std::max({ssbo, ubo, 16}));
    }
    const GLbitfield map = GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
    buffer_ = make_buffer(gl);
    gl.NamedBufferStorage(buffer_.get(), GLsizeiptr(capacity), nullptr, map | GL_DYNAMIC_STORAGE_BIT);
    mapped_ = static_cast<unsigned char*>(gl.MapNamedBufferRange(buffer_.get(), 0, GLsizeiptr(capacity), map));
    capacity_ = capacity;
    head_ = 0;
    segment_ = 0;
}

StreamBuffer::Range StreamBuffer::write(const GladGLContext& gl, const void* data, size_t bytes) {
    bytes = std::max<size_t>(bytes, 1);
    const size_t need = round_up(bytes, alignment_ ? alignment_ : 256);
    if (!buffer_ || need > capacity_ / kSegments) {
        size_t capacity = kMinCapacity;
        while (capacity / kSegments < need) capacity *= 2;
        allocate(gl, std::max(capacity, capacity_ * 2));
    }
    const size_t segment_bytes = capacity_ / kSegments;
    const size_t aligned_head = round_up(head_, alignment_);
    if (aligned_head + need > size_t(segment_ + 1) * segment_bytes) {
        // Leave this segment: a fence after everything issued so far (every command that
        // reads it), then take the next one once its own fence says it is free.
        fences_[segment_] = gl.FenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
        segment_ = (segment_ + 1) % kSegments;
        if (fences_[segment_]) {
            wait(gl, fences_[segment_]);
            fences_[segment_] = nullptr;
        }
        head_ = size_t(segment_) * segment_bytes;
    } else {
        head_ = aligned_head;
    }
    Range range{buffer_.get(), GLintptr(head_), GLsizeiptr(bytes)};
    if (mapped_) {
        std::memcpy(mapped_ + head_, data, bytes);
    } else {
        gl.NamedBufferSubData(buffer_.get(), range.offset, range.size, data);  // mapping refused: still correct
    }
    head_ += need;
    return range;
}

void StreamBuffer::bind(const GladGLContext& gl, GLenum target, GLuint index, const Range& range) {
    gl.BindBufferRange(target, index, range.buffer, range.offset, range.size);
}

}  // namespace antumbra::gl
