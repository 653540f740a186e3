#include "gl/loader.hpp"

#include <cstring>

namespace antumbra::gl {

namespace {
struct LoaderClosure {
    antumbra_get_proc_address_fn fn;
    void* user;
};

GLADapiproc load_through_host(void* closure, const char* name) {
    const auto* c = static_cast<const LoaderClosure*>(closure);
    return reinterpret_cast<GLADapiproc>(c->fn(c->user, name));
}
}  // namespace

bool load(GladGLContext& gl, antumbra_get_proc_address_fn get_proc_address, void* user,
          std::string& error) {
    std::memset(&gl, 0, sizeof gl);
    if (!get_proc_address) {
        error = "get_proc_address is NULL";
        return false;
    }
    LoaderClosure closure{get_proc_address, user};
    const int version = gladLoadGLContextUserPtr(&gl, load_through_host, &closure);
    if (version == 0) {
        error = "could not load OpenGL: is a GL context current on this thread?";
        return false;
    }
    if (GLAD_VERSION_MAJOR(version) < 4 ||
        (GLAD_VERSION_MAJOR(version) == 4 && GLAD_VERSION_MINOR(version) < 5)) {
        error = "OpenGL 4.5 core is required, the current context is " +
                std::to_string(GLAD_VERSION_MAJOR(version)) + "." +
                std::to_string(GLAD_VERSION_MINOR(version));
        return false;
    }
    return true;
}

}  // namespace antumbra::gl
