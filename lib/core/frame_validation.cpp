// Checking a frame before a plugin sees it: every way a host can hand over a bad frame
// ends here with a status and a message that names the field, not inside a plugin.
#include "core/internal.hpp"

#include "gl/targets.hpp"

namespace antumbra::core {

namespace {

std::string size_text(int64_t w, int64_t h) { return std::to_string(w) + "x" + std::to_string(h); }

}  // namespace

antumbra_status validate_frame(antumbra_context& context, const antumbra_plugin_api& api,
                               const antumbra_frame_desc* f, const char* function) {
    // Every message names the call it came from, in the log and in the stored message alike.
    struct Prefixed {
        antumbra_context& ctx;
        const char* fn;
        antumbra_status fail(antumbra_status st, const std::string& message) const {
            return ctx.fail(st, std::string(fn) + ": " + message);
        }
    } ctx{context, function};
    if (!f) return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, "frame is NULL");
    if (antumbra_status st = check_struct_size(context, std::string(function) + ": frame", f->struct_size,
                                               sizeof(antumbra_frame_desc)))
        return st;
    if (!all_finite(f->view, 16)) return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, "frame->view has NaN or Inf");
    if (!all_finite(f->projection, 16))
        return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, "frame->projection has NaN or Inf");
    if (is_singular(f->view)) return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, "frame->view is singular");
    if (is_singular(f->projection))
        return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, "frame->projection is singular");
    if (f->depth_range > ANTUMBRA_DEPTH_ZERO_TO_ONE)
        return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, "frame->depth_range is not an ANTUMBRA_DEPTH_* value");
    if (f->normal_encoding > ANTUMBRA_NORMALS_UNSIGNED)
        return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, "frame->normal_encoding is not an ANTUMBRA_NORMALS_* value");
    const int32_t* vp = f->viewport;
    if (vp[2] <= 0 || vp[3] <= 0)
        return ctx.fail(ANTUMBRA_ERROR_OUT_OF_RANGE, "frame->viewport is empty (" + size_text(vp[2], vp[3]) + ")");
    if (vp[0] < 0 || vp[1] < 0)
        return ctx.fail(ANTUMBRA_ERROR_OUT_OF_RANGE, "frame->viewport starts at a negative offset");
    // In 64 bits: x + width of two int32 may not fit in one.
    const int64_t need_w = int64_t(vp[0]) + vp[2], need_h = int64_t(vp[1]) + vp[3];

    const GladGLContext& gl = context.gl;
    if (f->depth_texture == 0)
        return ctx.fail(ANTUMBRA_ERROR_MISSING_TARGET, "frame->depth_texture is 0: the camera depth is required");
    const gl::ImageInfo depth = gl::describe_texture(gl, f->depth_texture);
    if (!depth.exists || depth.target != GL_TEXTURE_2D)
        return ctx.fail(ANTUMBRA_ERROR_MISSING_TARGET,
                        "frame->depth_texture " + std::to_string(f->depth_texture) + " is not a 2D texture");
    if (depth.depth_bits == 0)
        return ctx.fail(ANTUMBRA_ERROR_MISSING_TARGET, "frame->depth_texture has format " +
                                                           gl::format_name(depth.internal_format) +
                                                           ", not a depth format");
    if (depth.width < need_w || depth.height < need_h)
        return ctx.fail(ANTUMBRA_ERROR_MISSING_TARGET, "frame->depth_texture is " + size_text(depth.width, depth.height) +
                                                           ", smaller than the viewport needs (" +
                                                           size_text(need_w, need_h) + ")");

    if (f->output_texture == 0)
        return ctx.fail(ANTUMBRA_ERROR_MISSING_TARGET, "frame->output_texture is 0: an output texture is required");
    const gl::ImageInfo out = gl::describe_texture(gl, f->output_texture);
    if (!out.exists || out.target != GL_TEXTURE_2D)
        return ctx.fail(ANTUMBRA_ERROR_MISSING_TARGET,
                        "frame->output_texture " + std::to_string(f->output_texture) + " is not a 2D texture");
    if (!out.color_renderable || out.depth_bits > 0)
        return ctx.fail(ANTUMBRA_ERROR_MISSING_TARGET, "frame->output_texture has format " +
                                                           gl::format_name(out.internal_format) +
                                                           ", which is not colour-renderable");
    if (out.width < need_w || out.height < need_h)
        return ctx.fail(ANTUMBRA_ERROR_MISSING_TARGET, "frame->output_texture is " + size_text(out.width, out.height) +
                                                           ", smaller than the viewport needs (" +
                                                           size_text(need_w, need_h) + ")");

    if (f->normal_texture != 0) {
        const gl::ImageInfo n = gl::describe_texture(gl, f->normal_texture);
        if (!n.exists || n.target != GL_TEXTURE_2D || n.depth_bits > 0)
            return ctx.fail(ANTUMBRA_ERROR_MISSING_TARGET,
                            "frame->normal_texture " + std::to_string(f->normal_texture) + " is not a 2D colour texture");
        if (n.width < need_w || n.height < need_h)
            return ctx.fail(ANTUMBRA_ERROR_MISSING_TARGET, "frame->normal_texture is " + size_text(n.width, n.height) +
                                                               ", smaller than the viewport needs");
    } else if (api.flags & ANTUMBRA_TECHNIQUE_NEEDS_NORMALS) {
        return ctx.fail(ANTUMBRA_ERROR_MISSING_TARGET,
                        std::string("technique '") + api.name + "' needs frame->normal_texture");
    }

    if (f->depth_stencil.target != 0 && f->depth_stencil.target != ANTUMBRA_GL_TEXTURE_2D &&
        f->depth_stencil.target != ANTUMBRA_GL_RENDERBUFFER)
        return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT,
                        "frame->depth_stencil.target must be GL_TEXTURE_2D (0) or GL_RENDERBUFFER");
    if (f->depth_stencil.name != 0) {
        const bool rb = f->depth_stencil.target == ANTUMBRA_GL_RENDERBUFFER;
        const gl::ImageInfo ds = rb ? gl::describe_renderbuffer(gl, f->depth_stencil.name)
                                    : gl::describe_texture(gl, f->depth_stencil.name);
        if (!ds.exists || (!rb && ds.target != GL_TEXTURE_2D))
            return ctx.fail(ANTUMBRA_ERROR_MISSING_TARGET, "frame->depth_stencil " + std::to_string(f->depth_stencil.name) +
                                                               " is not a " + (rb ? "renderbuffer" : "2D texture"));
        if (ds.depth_bits == 0)
            return ctx.fail(ANTUMBRA_ERROR_MISSING_TARGET, "frame->depth_stencil has format " +
                                                               gl::format_name(ds.internal_format) + ", without depth");
        if (ds.width < need_w || ds.height < need_h)
            return ctx.fail(ANTUMBRA_ERROR_MISSING_TARGET, "frame->depth_stencil is " + size_text(ds.width, ds.height) +
                                                               ", smaller than the viewport needs");
        if (f->stencil_mask != 0 && ds.stencil_bits == 0)
            return ctx.fail(ANTUMBRA_ERROR_MISSING_TARGET,
                            "frame->stencil_mask grants bits but frame->depth_stencil has no stencil");
        if (ds.stencil_bits > 0 && ds.stencil_bits < 32 && (f->stencil_mask >> ds.stencil_bits) != 0)
            return ctx.fail(ANTUMBRA_ERROR_OUT_OF_RANGE, "frame->stencil_mask grants bits beyond the " +
                                                             std::to_string(ds.stencil_bits) + " stencil bits");
    }
    if (api.flags & ANTUMBRA_TECHNIQUE_NEEDS_STENCIL) {
        if (f->depth_stencil.name == 0)
            return ctx.fail(ANTUMBRA_ERROR_MISSING_TARGET, std::string("technique '") + api.name +
                                                               "' needs frame->depth_stencil (the host's depth-stencil attachment)");
        if ((f->stencil_mask & 1u) == 0)
            return ctx.fail(ANTUMBRA_ERROR_MISSING_TARGET,
                            std::string("technique '") + api.name +
                                "' counts in the stencil and needs frame->stencil_mask to grant bit 0 "
                                "(the lowest contiguous run of granted bits is used)");
    }
    return ANTUMBRA_OK;
}

}  // namespace antumbra::core
