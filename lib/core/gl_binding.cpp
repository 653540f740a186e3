// Which GL context is current. The library only ever gets function pointers, which in
// Mesa, NVIDIA and AMD dispatch to whatever context is current: with none current they do
// nothing (and a mesh registered then gets buffer name 0, which crashes the driver at the
// first draw), with an unshared one they act on the host's unrelated objects. A labelled
// buffer made at creation tells the three cases apart with two queries that raise no error.
#include "core/internal.hpp"

#include <cstdio>

namespace antumbra::core {

void create_gl_sentinel(antumbra_context& ctx) {
    const GladGLContext& gl = ctx.gl;
    char label[64];
    std::snprintf(label, sizeof label, "antumbra context %p", static_cast<void*>(&ctx));
    ctx.gl_sentinel_label = label;
    gl.CreateBuffers(1, &ctx.gl_sentinel);
    gl.ObjectLabel(GL_BUFFER, ctx.gl_sentinel, -1, label);
}

void delete_gl_sentinel(antumbra_context& ctx) {
    if (ctx.gl_sentinel && require_own_gl(ctx, nullptr) == ANTUMBRA_OK) ctx.gl.DeleteBuffers(1, &ctx.gl_sentinel);
    ctx.gl_sentinel = 0;
}

antumbra_status require_own_gl(antumbra_context& ctx, const char* function) {
    const GladGLContext& gl = ctx.gl;
    if (!gl.GetString(GL_VERSION)) {
        if (!function) return ANTUMBRA_ERROR_UNSUPPORTED;
        return ctx.fail(ANTUMBRA_ERROR_UNSUPPORTED, std::string(function) +
                                                        ": no GL context is current on this thread; make the one "
                                                        "this antumbra context was created on current first");
    }
    bool ours = ctx.gl_sentinel != 0 && gl.IsBuffer(ctx.gl_sentinel);
    if (ours) {
        char label[64] = {};
        GLsizei length = 0;
        gl.GetObjectLabel(GL_BUFFER, ctx.gl_sentinel, sizeof label, &length, label);
        ours = ctx.gl_sentinel_label == std::string(label, size_t(length));
    }
    if (ours) return ANTUMBRA_OK;
    if (!function) return ANTUMBRA_ERROR_INVALID_STATE;
    return ctx.fail(ANTUMBRA_ERROR_INVALID_STATE,
                    std::string(function) +
                        ": the current GL context is not the one this antumbra context was created on and "
                        "shares no objects with it");
}

}  // namespace antumbra::core
