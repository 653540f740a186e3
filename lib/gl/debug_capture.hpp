// Routes the KHR_debug messages raised by the library's own GL calls to a handler for the
// duration of one call, then puts the host's callback back (the host's callback and user
// pointer are state the library must not change).
#pragma once

#include <glad/gl.h>

#include <functional>

namespace antumbra::gl {

class DebugCapture {
public:
    using Handler = std::function<void(GLenum source, GLenum type, GLenum severity,
                                       const char* message)>;
    // Does nothing when `enabled` is false or the context lacks KHR_debug.
    DebugCapture(const GladGLContext& gl, bool enabled, Handler handler);
    ~DebugCapture();
    DebugCapture(const DebugCapture&) = delete;
    DebugCapture& operator=(const DebugCapture&) = delete;

private:
    static void GLAD_API_PTR forward(GLenum source, GLenum type, GLuint id, GLenum severity,
                                     GLsizei length, const GLchar* message, const void* user);
    const GladGLContext& gl_;
    bool active_ = false;
    Handler handler_;
    void* host_callback_ = nullptr;
    void* host_user_ = nullptr;
    GLboolean host_output_ = GL_FALSE;
};

}  // namespace antumbra::gl
