#include "plugin/technique_base.hpp"

#include "gl/loader.hpp"

#include <cstdio>
#include <exception>
#include <optional>

namespace antumbra::plugin {

antumbra_status Technique::init() {
    std::string error;
    if (!gl::load(gl_, host_.get_proc_address, host_.get_proc_address_user, error))
        return fail(ANTUMBRA_ERROR_UNSUPPORTED, error);
    return ANTUMBRA_OK;
}

antumbra_status Technique::run(const antumbra_call& call, bool render_call) noexcept {
    // The views are frozen: a library that handed anything else (a host struct of another
    // size) would have this plugin read the wrong bytes.
    if (call.frame->struct_size != sizeof(antumbra_plugin_frame) ||
        (call.light && call.light->desc.struct_size != sizeof(antumbra_plugin_light_desc)) ||
        (call.stats && call.stats->struct_size != sizeof(antumbra_plugin_stats)))
        return fail(ANTUMBRA_ERROR_PLUGIN, "the library handed views of sizes this plugin was not built for (frame " +
                                               std::to_string(call.frame->struct_size) + ", expected " +
                                               std::to_string(sizeof(antumbra_plugin_frame)) + ")");
    return guarded(render_call ? "render" : "prepare", [this] { return state_scope(); }, [&] {
        profiler_.begin(gl_, call.stats);
        const antumbra_status st = render_call ? render(call) : prepare(call);
        profiler_.end(gpu_memory());
        return st;
    });
}

antumbra_status Technique::guarded(const char* where, const std::function<gl::StateScope()>& scope,
                                   const std::function<antumbra_status()>& body) noexcept {
    antumbra_status st = ANTUMBRA_OK;
    // The snapshot's storage is allocated before it changes anything (the active texture
    // unit), so a capture that throws leaves the host's state as it was.
    std::optional<gl::StateSnapshot> host_state;
    try {
        host_state.emplace(gl::StateSnapshot::capture(gl_, scope()));
        gl::set_default_render_state(gl_);
        st = body();
    } catch (...) {
        profiler_.abort();
        st = report_current_exception(host_, where);
    }
    if (host_state) host_state->restore(gl_);
    return st;
}

antumbra_status report_current_exception(const antumbra_host& host, const char* where) noexcept {
    std::string message = std::string("internal error in ") + where + ": ";
    try {
        throw;
    } catch (const std::bad_alloc&) {
        message += "out of memory (std::bad_alloc)";
    } catch (const std::exception& e) {
        message += e.what();
    } catch (...) {
        message += "an exception not derived from std::exception";
    }
    if (host.set_error) host.set_error(&host, message.c_str());
    if (host.log) host.log(&host, ANTUMBRA_LOG_ERROR, message.c_str());
    return ANTUMBRA_ERROR_PLUGIN;
}

antumbra_status Technique::fail(antumbra_status status, const std::string& message) const {
    if (host_.set_error) host_.set_error(&host_, message.c_str());
    return status;
}

void Technique::log(antumbra_log_level level, const std::string& message) const {
    if (host_.log) host_.log(&host_, level, message.c_str());
}

antumbra_status Technique::bind_output(const antumbra_plugin_frame& frame, bool with_depth_stencil) {
    if (!output_fbo_) output_fbo_ = gl::make_framebuffer(gl_);
    const GLuint fbo = output_fbo_.get();
    gl_.NamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, frame.output_texture, 0);
    if (with_depth_stencil) {
        if (frame.depth_stencil.target == ANTUMBRA_GL_RENDERBUFFER)
            gl_.NamedFramebufferRenderbuffer(fbo, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                             frame.depth_stencil.name);
        else
            gl_.NamedFramebufferTexture(fbo, GL_DEPTH_STENCIL_ATTACHMENT, frame.depth_stencil.name, 0);
    } else {
        gl_.NamedFramebufferTexture(fbo, GL_DEPTH_STENCIL_ATTACHMENT, 0, 0);
    }
    gl_.NamedFramebufferDrawBuffer(fbo, GL_COLOR_ATTACHMENT0);
    const GLenum status = gl_.CheckNamedFramebufferStatus(fbo, GL_DRAW_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        return fail(ANTUMBRA_ERROR_GL, "the output framebuffer is incomplete (status 0x" +
                                           [&] {
                                               char b[8];
                                               std::snprintf(b, sizeof b, "%04X", status);
                                               return std::string(b);
                                           }() +
                                           ")");
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
    const int32_t* vp = frame.viewport;
    gl_.ViewportIndexedf(0, float(vp[0]), float(vp[1]), float(vp[2]), float(vp[3]));
    gl_.ScissorIndexed(0, vp[0], vp[1], vp[2], vp[3]);
    gl_.Enablei(GL_SCISSOR_TEST, 0);
    gl_.ColorMaski(0, GL_TRUE, GL_FALSE, GL_FALSE, GL_FALSE);
    return ANTUMBRA_OK;
}

}  // namespace antumbra::plugin
