// Owning wrappers for GL object names: each deletes its object through the GladGLContext
// that made it, so a plugin never leaks a name and never frees one it does not own.
#pragma once

#include <glad/gl.h>

#include <utility>

namespace antumbra::gl {

template <typename Traits>
class Object {
public:
    Object() = default;
    Object(const GladGLContext& gl, GLuint name) : gl_(&gl), name_(name) {}
    Object(const Object&) = delete;
    Object& operator=(const Object&) = delete;
    Object(Object&& o) noexcept : gl_(o.gl_), name_(std::exchange(o.name_, 0u)) {}
    Object& operator=(Object&& o) noexcept {
        if (this != &o) {
            reset();
            gl_ = o.gl_;
            name_ = std::exchange(o.name_, 0u);
        }
        return *this;
    }
    ~Object() { reset(); }

    void reset() {
        if (name_ != 0 && gl_) Traits::destroy(*gl_, name_);
        name_ = 0;
    }
    GLuint get() const { return name_; }
    explicit operator bool() const { return name_ != 0; }

private:
    const GladGLContext* gl_ = nullptr;
    GLuint name_ = 0;
};

struct BufferTraits { static void destroy(const GladGLContext& gl, GLuint n) { gl.DeleteBuffers(1, &n); } };
struct TextureTraits { static void destroy(const GladGLContext& gl, GLuint n) { gl.DeleteTextures(1, &n); } };
struct FramebufferTraits { static void destroy(const GladGLContext& gl, GLuint n) { gl.DeleteFramebuffers(1, &n); } };
struct RenderbufferTraits { static void destroy(const GladGLContext& gl, GLuint n) { gl.DeleteRenderbuffers(1, &n); } };
struct VertexArrayTraits { static void destroy(const GladGLContext& gl, GLuint n) { gl.DeleteVertexArrays(1, &n); } };
struct SamplerTraits { static void destroy(const GladGLContext& gl, GLuint n) { gl.DeleteSamplers(1, &n); } };
struct QueryTraits { static void destroy(const GladGLContext& gl, GLuint n) { gl.DeleteQueries(1, &n); } };
struct ProgramTraits { static void destroy(const GladGLContext& gl, GLuint n) { gl.DeleteProgram(n); } };

using Buffer = Object<BufferTraits>;
using Texture = Object<TextureTraits>;
using Framebuffer = Object<FramebufferTraits>;
using Renderbuffer = Object<RenderbufferTraits>;
using VertexArray = Object<VertexArrayTraits>;
using Sampler = Object<SamplerTraits>;
using Query = Object<QueryTraits>;
using Program = Object<ProgramTraits>;

// Creation with the direct-state-access entry points, which make the object without
// binding it (so nothing of the host's binding state moves).
inline Buffer make_buffer(const GladGLContext& gl) { GLuint n = 0; gl.CreateBuffers(1, &n); return Buffer(gl, n); }
inline Texture make_texture(const GladGLContext& gl, GLenum target) { GLuint n = 0; gl.CreateTextures(target, 1, &n); return Texture(gl, n); }
inline Framebuffer make_framebuffer(const GladGLContext& gl) { GLuint n = 0; gl.CreateFramebuffers(1, &n); return Framebuffer(gl, n); }
inline Renderbuffer make_renderbuffer(const GladGLContext& gl) { GLuint n = 0; gl.CreateRenderbuffers(1, &n); return Renderbuffer(gl, n); }
inline VertexArray make_vertex_array(const GladGLContext& gl) { GLuint n = 0; gl.CreateVertexArrays(1, &n); return VertexArray(gl, n); }
inline Sampler make_sampler(const GladGLContext& gl) { GLuint n = 0; gl.CreateSamplers(1, &n); return Sampler(gl, n); }
inline Query make_query(const GladGLContext& gl, GLenum target) { GLuint n = 0; gl.CreateQueries(target, 1, &n); return Query(gl, n); }

}  // namespace antumbra::gl
