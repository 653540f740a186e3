#include "host/egl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <stdexcept>
#include <vector>

namespace antumbra::host {

namespace {

std::string egl_error(const char* what) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s failed (EGL error 0x%04X)", what, eglGetError());
    return buf;
}

GLADapiproc load_gl(const char* name) { return reinterpret_cast<GLADapiproc>(eglGetProcAddress(name)); }

bool has_extension(const char* list, const char* name) {
    if (!list) return false;
    const size_t n = std::strlen(name);
    for (const char* p = std::strstr(list, name); p; p = std::strstr(p + 1, name))
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

// One display to try, in order of preference.
struct Candidate {
    EGLDisplay display = EGL_NO_DISPLAY;
    std::string description;
};

// Every EGL device the loader reports that is not a CPU rasterizer, NVIDIA's first
// (a machine may also show Mesa's DRM devices beside the one we were lent). Empty when the
// loader lacks device enumeration (older Mesa: then only the surfaceless platform is there).
std::vector<Candidate> hardware_devices(std::vector<std::string>& seen) {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_extension(client, "EGL_EXT_device_enumeration") && !has_extension(client, "EGL_EXT_device_base"))
        return {};
    if (!has_extension(client, "EGL_EXT_platform_device")) return {};
    auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    auto query_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
    auto platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!query_devices || !query_string || !platform_display) return {};
    EGLint count = 0;
    if (!query_devices(0, nullptr, &count) || count <= 0) return {};
    std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count));
    if (!query_devices(count, devices.data(), &count)) return {};
    std::vector<Candidate> nvidia, other;
    for (EGLint i = 0; i < count; ++i) {
        const char* ext = query_string(devices[size_t(i)], EGL_EXTENSIONS);
        const bool software = has_extension(ext, "EGL_MESA_device_software");
        const char* vendor = has_extension(ext, "EGL_EXT_device_query_name") ? query_string(devices[size_t(i)], EGL_VENDOR)
                                                                              : nullptr;
        const char* drm = has_extension(ext, "EGL_EXT_device_drm") ? query_string(devices[size_t(i)], EGL_DRM_DEVICE_FILE_EXT)
                                                                    : nullptr;
        const bool is_nvidia = has_extension(ext, "EGL_NV_device_cuda") || (vendor && std::strstr(vendor, "NVIDIA"));
        std::string d = "EGL device " + std::to_string(i) + " of " + std::to_string(count) + " (";
        d += vendor ? vendor : is_nvidia ? "NVIDIA" : software ? "Mesa software" : "unnamed vendor";
        if (drm) d += std::string(", ") + drm;
        if (is_nvidia) d += ", EGL_NV_device_cuda";
        d += ")";
        seen.push_back(d);
        if (software) continue;
        Candidate c{platform_display(EGL_PLATFORM_DEVICE_EXT, devices[size_t(i)], nullptr), d};
        if (c.display == EGL_NO_DISPLAY) continue;
        (is_nvidia ? nvidia : other).push_back(c);
    }
    nvidia.insert(nvidia.end(), other.begin(), other.end());
    return nvidia;
}

// Mesa's surfaceless platform (llvmpipe here), then the default display (which NVIDIA's
// EGL also serves headless).
std::vector<Candidate> platform_displays() {
    auto platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    std::vector<Candidate> out;
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (platform_display && has_extension(client, "EGL_MESA_platform_surfaceless"))
        out.push_back({platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr),
                       "Mesa surfaceless platform"});
    out.push_back({eglGetDisplay(EGL_DEFAULT_DISPLAY), "EGL default display"});
    return out;
}

// A current 4.5 core context on `display`, or EGL_NO_CONTEXT with the reason in `error`
// (the display is then terminated).
EGLContext make_context(EGLDisplay display, bool debug, std::string& error) {
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) {
        error = egl_error("eglInitialize");
        return EGL_NO_CONTEXT;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        error = egl_error("eglBindAPI(EGL_OPENGL_API)");
        eglTerminate(display);
        return EGL_NO_CONTEXT;
    }
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4,
                              EGL_CONTEXT_MINOR_VERSION, 5,
                              EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                              EGL_CONTEXT_OPENGL_DEBUG, debug ? EGL_TRUE : EGL_FALSE,
                              EGL_NONE};
    EGLContext ctx = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
    if (ctx == EGL_NO_CONTEXT) {
        error = egl_error("eglCreateContext(OpenGL 4.5 core)");
        eglTerminate(display);
        return EGL_NO_CONTEXT;
    }
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
        error = egl_error("eglMakeCurrent(surfaceless)");
        eglDestroyContext(display, ctx);
        eglTerminate(display);
        return EGL_NO_CONTEXT;
    }
    return ctx;
}

}  // namespace

bool is_software_renderer(const std::string& renderer) {
    for (const char* name : {"llvmpipe", "softpipe", "swrast", "SwiftShader", "Software Rasterizer"})
        if (renderer.find(name) != std::string::npos) return true;
    return false;
}

EglContext::EglContext(bool debug, DevicePolicy policy) {
    std::vector<std::string> seen;
    std::vector<Candidate> candidates = hardware_devices(seen);
    // Also when a GPU is required: a vendor without device enumeration may still offer it
    // there (the renderer check below refuses llvmpipe).
    for (const Candidate& c : platform_displays()) candidates.push_back(c);

    std::string failures;
    for (const Candidate& c : candidates) {
        if (c.display == EGL_NO_DISPLAY) {
            failures += "\n  " + c.description + ": no display (" + egl_error("eglGetPlatformDisplay") + ")";
            continue;
        }
        std::string error;
        EGLContext ctx = make_context(c.display, debug, error);
        if (ctx == EGL_NO_CONTEXT) {
            failures += "\n  " + c.description + ": " + error;
            continue;
        }
        display_ = c.display;
        context_ = ctx;
        device_ = c.description;
        if (!gladLoadGLContext(&gl_, load_gl)) {
            failures += "\n  " + c.description + ": could not load GL entry points";
        } else if (policy == DevicePolicy::RequireHardware && software()) {
            failures += "\n  " + c.description + ": renders with " + renderer() + ", a CPU rasterizer";
        } else {
            return;
        }
        eglMakeCurrent(c.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(c.display, ctx);
        eglTerminate(c.display);
        display_ = context_ = nullptr;
        gl_ = GladGLContext{};
    }
    std::string found;
    for (const std::string& s : seen) found += "\n  " + s;
    if (policy == DevicePolicy::RequireHardware)
        throw std::runtime_error(
            "no hardware GPU gives an OpenGL 4.5 core context: EGL reported " +
            (seen.empty() ? std::string("no devices (the loader lacks EGL_EXT_device_enumeration / "
                                        "EGL_EXT_platform_device, or no vendor library is installed)")
                          : "these devices:" + found) +
            (failures.empty() ? std::string() : "\ntried:" + failures) +
            "\n(to accept a software renderer, do not require a GPU: antumbra-bench without --require-gpu, "
            "scripts/gpu-benchmark --local)");
    throw std::runtime_error("no EGL display gives an OpenGL 4.5 core context:" + failures);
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

bool EglContext::software() const { return is_software_renderer(renderer()); }

antumbra_proc EglContext::get_proc_address(void*, const char* name) {
    return reinterpret_cast<antumbra_proc>(eglGetProcAddress(name));
}

}  // namespace antumbra::host
