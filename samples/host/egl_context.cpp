#include "host/egl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <stdexcept>

namespace antumbra::host {

namespace {
std::string egl_error(const char* what) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s failed (EGL error 0x%04X)", what, eglGetError());
    return buf;
}
GLADapiproc load_gl(const char* name) { return reinterpret_cast<GLADapiproc>(eglGetProcAddress(name)); }
}  // namespace

EglContext::EglContext(bool debug) {
    auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    EGLDisplay dpy = EGL_NO_DISPLAY;
    if (get_platform_display)
        dpy = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (dpy == EGL_NO_DISPLAY) dpy = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (dpy == EGL_NO_DISPLAY) throw std::runtime_error(egl_error("eglGetPlatformDisplay(surfaceless)"));
    EGLint major = 0, minor = 0;
    if (!eglInitialize(dpy, &major, &minor)) throw std::runtime_error(egl_error("eglInitialize"));
    if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error(egl_error("eglBindAPI(EGL_OPENGL_API)"));
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4,
                              EGL_CONTEXT_MINOR_VERSION, 5,
                              EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                              EGL_CONTEXT_OPENGL_DEBUG, debug ? EGL_TRUE : EGL_FALSE,
                              EGL_NONE};
    EGLContext ctx = eglCreateContext(dpy, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
    if (ctx == EGL_NO_CONTEXT) throw std::runtime_error(egl_error("eglCreateContext(OpenGL 4.5 core)"));
    if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx))
        throw std::runtime_error(egl_error("eglMakeCurrent(surfaceless)"));
    display_ = dpy;
    context_ = ctx;
    if (!gladLoadGLContext(&gl_, load_gl)) throw std::runtime_error("could not load GL entry points");
}

EglContext::~EglContext() {
    if (!display_) return;
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
}

void EglContext::make_current() const {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_);
}

void EglContext::release_current() const {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

std::string EglContext::renderer() const {
    const auto* r = reinterpret_cast<const char*>(gl_.GetString(GL_RENDERER));
    const auto* v = reinterpret_cast<const char*>(gl_.GetString(GL_VERSION));
    return std::string(r ? r : "?") + " / " + (v ? v : "?");
}

antumbra_proc EglContext::get_proc_address(void*, const char* name) {
    return reinterpret_cast<antumbra_proc>(eglGetProcAddress(name));
}

}  // namespace antumbra::host
