// A headless OpenGL 4.5 core context on EGL's surfaceless platform (no window, no display
// server), the way every test and sample of antumbra gets its GL.
#pragma once

#include <antumbra/antumbra.h>
#include <glad/gl.h>

#include <string>

namespace antumbra::host {

class EglContext {
public:
    // Creates the context and makes it current on this thread; throws std::runtime_error
    // with EGL's reason when that fails. `debug` asks for a KHR_debug debug context.
    explicit EglContext(bool debug = true);
    ~EglContext();
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;

    void make_current() const;
    // Leaves this thread with no GL context current (what a host does between frames on a
    // worker thread; the tests use it to call the library without a context).
    void release_current() const;
    // The host's own GL entry points (separate from the library's and each plugin's).
    const GladGLContext& gl() const { return gl_; }
    std::string renderer() const;

    // For antumbra_context_desc::get_proc_address.
    static antumbra_proc get_proc_address(void* user, const char* name);

private:
    void* display_ = nullptr;
    void* context_ = nullptr;
    GladGLContext gl_{};
};

}  // namespace antumbra::host
