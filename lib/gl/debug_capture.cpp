#include "gl/debug_capture.hpp"

namespace antumbra::gl {

DebugCapture::DebugCapture(const GladGLContext& gl, bool enabled, Handler handler)
    : gl_(gl), handler_(std::move(handler)) {
    if (!enabled || !gl_.DebugMessageCallback) return;
    gl_.GetPointerv(GL_DEBUG_CALLBACK_FUNCTION, &host_callback_);
    gl_.GetPointerv(GL_DEBUG_CALLBACK_USER_PARAM, &host_user_);
    host_output_ = gl_.IsEnabled(GL_DEBUG_OUTPUT);
    gl_.DebugMessageCallback(&DebugCapture::forward, this);
    gl_.Enable(GL_DEBUG_OUTPUT);
    active_ = true;
}

DebugCapture::~DebugCapture() {
    if (!active_) return;
    gl_.DebugMessageCallback(reinterpret_cast<GLDEBUGPROC>(host_callback_), host_user_);
    if (!host_output_) gl_.Disable(GL_DEBUG_OUTPUT);
}

void GLAD_API_PTR DebugCapture::forward(GLenum source, GLenum type, GLuint, GLenum severity,
                                        GLsizei, const GLchar* message, const void* user) {
    const auto* self = static_cast<const DebugCapture*>(user);
    if (self->handler_) self->handler_(source, type, severity, message);
}

}  // namespace antumbra::gl
