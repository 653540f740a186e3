#include "plugin/technique_base.hpp"

#include "gl/loader.hpp"

#include <cstdio>
#include <exception>

namespace antumbra::plugin {

antumbra_status Technique::init() {
    std::string error;
    if (!gl::load(gl_, host_.get_proc_address, host_.get_proc_address_user, error))
        return fail(ANTUMBRA_ERROR_UNSUPPORTED, error);
    return ANTUMBRA_OK;
}

antumbra_status Technique::run(const antumbra_call& call, bool render_call) {
    antumbra_status st = ANTUMBRA_OK;
    const gl::StateSnapshot host_state = gl::StateSnapshot::capture(gl_, state_scope());
    try {
        gl::set_default_render_state(gl_);
        profiler_.begin(gl_, call.stats);
        st = render_call ? render(call) : prepare(call);
        profiler_.end(gpu_memory());
    } catch (const std::bad_alloc&) {
        st = fail(ANTUMBRA_ERROR_OUT_OF_MEMORY, "out of memory");
    } catch (const std::exception& e) {
        st = fail(ANTUMBRA_ERROR_PLUGIN, std::string("internal error: ") + e.what());
    } catch (...) {
        st = fail(ANTUMBRA_ERROR_PLUGIN, "internal error");
    }
    host_state.restore(gl_);
    return st;
}

antumbra_status Technique::fail(antumbra_status status, const std::string& message) const {
    if (host_.set_error) host_.set_error(&host_, message.c_str());
    return status;
}

void Technique::log(antumbra_log_level level, const std::string& message) const {
    if (host_.log) host_.log(&host_, level, message.c_str());
}

antumbra_status Technique::bind_output(const antumbra_frame_desc& frame, bool with_depth_stencil) {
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

namespace {
// The fields every kind of parameter fills; an enum adds its labels.
antumbra_param_info describe(uint32_t id, const char* name, const char* description, antumbra_param_type type,
                             uint32_t flags, double min_value, double max_value, double default_value,
                             const double* sweep = nullptr, uint32_t sweep_count = 0) {
    antumbra_param_info p{};
    p.struct_size = sizeof p;
    p.id = id;
    p.name = name;
    p.description = description;
    p.type = type;
    p.flags = flags;
    p.min_value = min_value;
    p.max_value = max_value;
    p.default_value = default_value;
    p.sweep_values = sweep;
    p.sweep_count = sweep_count;
    return p;
}
}  // namespace

antumbra_param_info param_bool(uint32_t id, const char* name, const char* description, bool default_value,
                               uint32_t flags) {
    return describe(id, name, description, ANTUMBRA_PARAM_BOOL, flags, 0, 1, default_value ? 1 : 0);
}

antumbra_param_info param_int(uint32_t id, const char* name, const char* description, int min_value,
                              int max_value, int default_value, uint32_t flags, const double* sweep,
                              uint32_t sweep_count) {
    return describe(id, name, description, ANTUMBRA_PARAM_INT, flags, min_value, max_value, default_value, sweep,
                    sweep_count);
}

antumbra_param_info param_float(uint32_t id, const char* name, const char* description, double min_value,
                                double max_value, double default_value, uint32_t flags, const double* sweep,
                                uint32_t sweep_count) {
    return describe(id, name, description, ANTUMBRA_PARAM_FLOAT, flags, min_value, max_value, default_value, sweep,
                    sweep_count);
}

antumbra_param_info param_enum(uint32_t id, const char* name, const char* description,
                               const char* const* labels, uint32_t label_count, uint32_t default_value,
                               uint32_t flags, const double* sweep, uint32_t sweep_count) {
    antumbra_param_info p = describe(id, name, description, ANTUMBRA_PARAM_ENUM, flags, 0,
                                     label_count ? double(label_count - 1) : 0.0, default_value, sweep, sweep_count);
    p.enum_labels = labels;
    p.enum_count = label_count;
    return p;
}

}  // namespace antumbra::plugin
