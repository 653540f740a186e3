// antumbra-state-cost: what the plugin base's state guard costs per call on this GL: the
// GL queries one capture issues (glGet*, glIsEnabled*), the GL calls one restore issues,
// and the wall time of capture + restore (median of batches), for the scope a plugin uses
// (gl::StateScope{}) and for everything the context has (the conformance suite's).
// Measured by wrapping the host's own GladGLContext entry points with counters.
#include "gl/state.hpp"
#include "host/egl_context.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

namespace {

long g_queries = 0;
long g_calls = 0;
GladGLContext g_real;

// One counting trampoline per entry point that capture/restore may call.
#define COUNTED(kind, ret, name, params, args)                                   \
    ret GLAD_API_PTR counted_##name params {                                         \
        ++g_##kind;                                                              \
        return g_real.name args;                                                 \
    }
COUNTED(queries, GLboolean, IsEnabled, (GLenum a), (a))
COUNTED(queries, GLboolean, IsEnabledi, (GLenum a, GLuint b), (a, b))
COUNTED(queries, void, GetIntegerv, (GLenum a, GLint* b), (a, b))
COUNTED(queries, void, GetFloatv, (GLenum a, GLfloat* b), (a, b))
COUNTED(queries, void, GetBooleanv, (GLenum a, GLboolean* b), (a, b))
COUNTED(queries, void, GetIntegeri_v, (GLenum a, GLuint b, GLint* c), (a, b, c))
COUNTED(queries, void, GetInteger64i_v, (GLenum a, GLuint b, GLint64* c), (a, b, c))
COUNTED(queries, void, GetFloati_v, (GLenum a, GLuint b, GLfloat* c), (a, b, c))
COUNTED(queries, void, GetDoublei_v, (GLenum a, GLuint b, GLdouble* c), (a, b, c))
COUNTED(queries, void, GetBooleani_v, (GLenum a, GLuint b, GLboolean* c), (a, b, c))
COUNTED(queries, void, GetPointerv, (GLenum a, void** b), (a, b))
COUNTED(calls, void, Enable, (GLenum a), (a))
COUNTED(calls, void, Disable, (GLenum a), (a))
COUNTED(calls, void, Enablei, (GLenum a, GLuint b), (a, b))
COUNTED(calls, void, Disablei, (GLenum a, GLuint b), (a, b))
COUNTED(calls, void, ActiveTexture, (GLenum a), (a))
COUNTED(calls, void, BindTexture, (GLenum a, GLuint b), (a, b))
COUNTED(calls, void, BindSampler, (GLuint a, GLuint b), (a, b))
COUNTED(calls, void, BindBuffer, (GLenum a, GLuint b), (a, b))
COUNTED(calls, void, BindBufferBase, (GLenum a, GLuint b, GLuint c), (a, b, c))
COUNTED(calls, void, BindBufferRange, (GLenum a, GLuint b, GLuint c, GLintptr d, GLsizeiptr e), (a, b, c, d, e))
COUNTED(calls, void, BindImageTexture,
        (GLuint a, GLuint b, GLint c, GLboolean d, GLint e, GLenum f, GLenum g), (a, b, c, d, e, f, g))
COUNTED(calls, void, ColorMaski, (GLuint a, GLboolean b, GLboolean c, GLboolean d, GLboolean e), (a, b, c, d, e))
COUNTED(calls, void, PixelStorei, (GLenum a, GLint b), (a, b))
#undef COUNTED

GladGLContext counting(const GladGLContext& real) {
    g_real = real;
    GladGLContext c = real;
#define WRAP(name) c.name = counted_##name
    WRAP(IsEnabled); WRAP(IsEnabledi); WRAP(GetIntegerv); WRAP(GetFloatv); WRAP(GetBooleanv);
    WRAP(GetIntegeri_v); WRAP(GetInteger64i_v); WRAP(GetFloati_v); WRAP(GetDoublei_v); WRAP(GetBooleani_v);
    WRAP(GetPointerv); WRAP(Enable); WRAP(Disable); WRAP(Enablei); WRAP(Disablei); WRAP(ActiveTexture);
    WRAP(BindTexture); WRAP(BindSampler); WRAP(BindBuffer); WRAP(BindBufferBase); WRAP(BindBufferRange);
    WRAP(BindImageTexture); WRAP(ColorMaski); WRAP(PixelStorei);
#undef WRAP
    return c;
}

void measure(const char* label, const GladGLContext& real, const antumbra::gl::StateScope& scope) {
    using namespace antumbra::gl;
    const GladGLContext gl = counting(real);
    g_queries = g_calls = 0;
    const StateSnapshot s = StateSnapshot::capture(gl, scope);
    const long capture_queries = g_queries;
    g_queries = g_calls = 0;
    s.restore(gl);
    const long restore_queries = g_queries, restore_counted_calls = g_calls;

    // Time with the plain entry points: median of 15 batches of 200 capture + restore.
    std::vector<double> us;
    for (int batch = 0; batch < 15; ++batch) {
        real.Finish();
        const auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < 200; ++i) StateSnapshot::capture(real, scope).restore(real);
        real.Finish();
        const auto t1 = std::chrono::steady_clock::now();
        us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count() / 200.0);
    }
    std::sort(us.begin(), us.end());
    std::printf("%-28s capture: %4ld queries   restore: %4ld queries, %4ld counted GL calls   "
                "capture+restore: %.1f us (median of 15 x 200)\n",
                label, capture_queries, restore_queries, restore_counted_calls, us[us.size() / 2]);
}

}  // namespace

int main() {
    antumbra::host::EglContext egl(false);
    const GladGLContext& gl = egl.gl();
    measure("plugin scope (StateScope{})", gl, antumbra::gl::StateScope{});
    measure("everything (conformance)", gl, antumbra::gl::StateScope::everything(gl));
    return 0;
}
