// `ssao`: screen-space ambient occlusion from the host's depth (and normals, when given),
// writing ambient accessibility (1 open, 0 occluded) into the host's output texture. The
// thesis's variants and the modern anchor side by side, each with the four halo
// treatments; the two-layer one renders a second depth layer from the scene's meshes
// (lib/plugin/second_depth_layer). Passes, in order, each only when the settings call
// for it:
//   second depth layer   scene meshes: next front face and back face behind the host's depth (two_layer)
//   occlusion            AO grid (full or half resolution)
//   blur                 depth-aware bilateral, one 2D pass
//   resolve              half resolution to the host's pixels, depth-aware
//   outline              the occlusion again at full resolution, only where the resolve
//                        found grid pixels off the pixel's surface (half resolution, `outlines`)
// The last pass writes the host's output. Design and measurements: docs/ssao.md.
#include "kernels.hpp"
#include "settings.hpp"
#include "shaders.hpp"

#include "plugin/frame_math.hpp"
#include "shadow/glsl.hpp"
#include "plugin/render_target.hpp"
#include "plugin/screen_frame.hpp"
#include "plugin/second_depth_layer.hpp"

#include "gl/shader.hpp"
#include "plugin/negotiation.hpp"
#include "plugin/technique_base.hpp"

#include <algorithm>
#include <map>
#include <string>
#include <tuple>
#include <utility>

namespace {

using namespace antumbra;
using plugin::set_uniform;

class Ssao final : public plugin::Technique {
public:
    using Technique::Technique;

protected:
    antumbra_status prepare(const antumbra_call&) override { return ANTUMBRA_OK; }
    antumbra_status render(const antumbra_call& call) override;
    uint64_t gpu_memory() const override {
        return layer_.bytes() + occlusion_.bytes() + blurred_.bytes() + 4ull * uint64_t(outline_mask_w_) * uint64_t(outline_mask_h_);
    }

private:
    GLuint occlusion_program(ssao::Method method, ssao::Halo halo, bool host_normals, bool grid_output,
                             std::string& error);
    // `grid_output`: the pass writes the AO grid (packed texels), else the host's output.
    GLuint program(gl::Program& slot, const char* main, bool grid_output, std::string& error);
    GLuint resolve_program(bool host_normals, bool outline_pass, std::string& error);
    // Attaches the outline mask's depth buffer (sized for the host's output) to the bound
    // output framebuffer; false when it is incomplete.
    bool attach_outline_mask(const antumbra_plugin_frame& frame);
    // Binds `texture` to `unit` for texelFetch (no sampler: its own parameters apply).
    void bind_grid_texture(int unit, GLuint texture) const;
    void draw_fullscreen();

    std::map<std::tuple<int, int, bool, bool>, gl::Program> occlusion_programs_;
    std::map<std::pair<bool, bool>, gl::Program> resolve_programs_;
    gl::Program blur_to_grid_program_, blur_to_output_program_;
    gl::Renderbuffer outline_mask_;
    int outline_mask_w_ = 0, outline_mask_h_ = 0;
    gl::VertexArray empty_vao_;
    plugin::ScreenFrame screen_frame_;
    plugin::SecondDepthLayer layer_;
    plugin::RenderTarget occlusion_, blurred_;
    ssao::Method kernel_method_{};
    int kernel_count_ = 0;
    std::vector<glm::vec3> kernel_;
};

namespace {
std::string grid_output_define(bool grid_output) {
    return std::string("#define GRID_OUTPUT ") + (grid_output ? "1" : "0") + "\n";
}
std::string pass_source(const char* main, bool with_normal = false) {
    return std::string(plugin::kGlslScreenFrame) + ssao::kGridTexel + (with_normal ? ssao::kReceiverNormal : "") + main;
}
std::string host_normals_define(bool host_normals) {
    return std::string("#define HOST_NORMALS ") + (host_normals ? "1" : "0") + "\n";
}
}  // namespace

GLuint Ssao::occlusion_program(ssao::Method method, ssao::Halo halo, bool host_normals, bool grid_output,
                               std::string& error) {
    const auto key = std::make_tuple(int(method), int(halo), host_normals, grid_output);
    auto it = occlusion_programs_.find(key);
    if (it != occlusion_programs_.end()) return it->second.get();
    const std::string defines = "#define METHOD " + std::to_string(int(method)) + "\n#define HALO " +
                                std::to_string(int(halo)) + "\n" + host_normals_define(host_normals) +
                                grid_output_define(grid_output);
    gl::Program p = gl::build_program(gl(),
                                      {{GL_VERTEX_SHADER, gl::kFullscreenVertexShader},
                                       {GL_FRAGMENT_SHADER, pass_source(ssao::kOcclusionPass, true)}},
                                      defines, error);
    if (!p) return 0;
    const GLuint name = p.get();
    occlusion_programs_.emplace(key, std::move(p));
    return name;
}

GLuint Ssao::program(gl::Program& slot, const char* main, bool grid_output, std::string& error) {
    if (!slot)
        slot = gl::build_program(gl(),
                                 {{GL_VERTEX_SHADER, gl::kFullscreenVertexShader}, {GL_FRAGMENT_SHADER, pass_source(main)}},
                                 grid_output_define(grid_output), error);
    return slot.get();
}

GLuint Ssao::resolve_program(bool host_normals, bool outline_pass, std::string& error) {
    gl::Program& slot = resolve_programs_[{host_normals, outline_pass}];
    if (!slot)
        slot = gl::build_program(gl(),
                                 {{GL_VERTEX_SHADER, gl::kFullscreenVertexShader},
                                  {GL_FRAGMENT_SHADER, pass_source(ssao::kResolvePass, true)}},
                                 grid_output_define(false) + host_normals_define(host_normals) +
                                     "#define OUTLINE_PASS " + (outline_pass ? "1" : "0") + "\n",
                                 error);
    return slot.get();
}

bool Ssao::attach_outline_mask(const antumbra_plugin_frame& frame) {
    // The host's output may be larger than the viewport: the mask covers it up to the
    // viewport's far corner, so the framebuffer's drawable area holds the viewport.
    const int w = frame.viewport[0] + frame.viewport[2], h = frame.viewport[1] + frame.viewport[3];
    if (!outline_mask_ || w != outline_mask_w_ || h != outline_mask_h_) {
        outline_mask_ = gl::make_renderbuffer(gl());
        gl().NamedRenderbufferStorage(outline_mask_.get(), GL_DEPTH_COMPONENT32F, w, h);
        outline_mask_w_ = w;
        outline_mask_h_ = h;
    }
    // bind_output() has bound its framebuffer, and detaches this again at its next call
    // (its depth-stencil point covers the depth point).
    GLint fbo = 0;
    gl().GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fbo);
    gl().NamedFramebufferRenderbuffer(GLuint(fbo), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, outline_mask_.get());
    return gl().CheckNamedFramebufferStatus(GLuint(fbo), GL_DRAW_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
}

void Ssao::bind_grid_texture(int unit, GLuint texture) const {
    gl().BindTextureUnit(GLuint(unit), texture);
    gl().BindSampler(GLuint(unit), 0);
}

void Ssao::draw_fullscreen() {
    if (!empty_vao_) empty_vao_ = gl::make_vertex_array(gl());
    gl().BindVertexArray(empty_vao_.get());
    gl().DrawArrays(GL_TRIANGLES, 0, 3);
    profiler().count_draw(1);
}

antumbra_status Ssao::render(const antumbra_call& call) {
    const ssao::Settings s = ssao::read_settings(call);
    const antumbra_plugin_frame& frame = *call.frame;
    const int* vp = frame.viewport;
    const int grid_w = (vp[2] + s.scale - 1) / s.scale, grid_h = (vp[3] + s.scale - 1) / s.scale;
    const bool blur = s.blur > 0;
    const bool half = s.scale > 1;
    std::string error;

    const bool outlines = s.recompute_outlines();
    // Where outlines are recomputed the second layer is made at full resolution: the
    // samples that matter there fall beside the outline, where a layer pixel of the AO
    // grid stands for the host pixel next to it, on the other side half the time (halo
    // scene, disc, corner, 16 samples, blur 2: a cut of 52 % with the grid's layer, 59 %
    // with this; docs/ssao.md).
    const int layer_scale = outlines ? 1 : s.scale;
    GLuint layer = 0;
    if (s.halo == ssao::Halo::two_layer) {
        // Back faces just behind the first surface (a 2 % of the radius margin keeps a
        // coplanar back side of a one-sided sheet out) bound the first surface's solid.
        layer = layer_.render(gl(), profiler(), *call.scene, frame, layer_scale, s.min_separation * s.radius,
                              0.02 * s.radius, s.layer_back_faces, error);
        if (!layer) return fail(ANTUMBRA_ERROR_GL, "ssao: " + error);
    }

    // The chain: occlusion -> [blur] -> [resolve]. Every pass but the last writes the grid.
    const bool grid_targets = blur || half;
    const GLuint occlusion = occlusion_program(s.method, s.halo, frame.normal_texture != 0, grid_targets, error);
    const GLuint blur_pass = !blur ? 0
                             : half ? program(blur_to_grid_program_, ssao::kBlurPass, true, error)
                                    : program(blur_to_output_program_, ssao::kBlurPass, false, error);
    const bool host_normals = frame.normal_texture != 0;
    const GLuint resolve = half ? resolve_program(host_normals, outlines, error) : 0;
    // The outline pass: the occlusion program that writes the host's output, at full resolution.
    const GLuint outline_pass = outlines ? occlusion_program(s.method, s.halo, host_normals, false, error) : 0;
    if (!occlusion || (blur && !blur_pass) || (half && !resolve) || (outlines && !outline_pass))
        return fail(ANTUMBRA_ERROR_GL, "ssao: " + error);
    if (grid_targets && (!occlusion_.ensure(gl(), grid_w, grid_h, GL_R32UI, false) ||
                         (blur && half && !blurred_.ensure(gl(), grid_w, grid_h, GL_R32UI, false))))
        return fail(ANTUMBRA_ERROR_GL, "ssao: an occlusion framebuffer is incomplete");

    // Draws into the host's output (origin: the viewport's corner) or a grid target.
    auto target = [&](plugin::RenderTarget* grid, GLuint program) -> antumbra_status {
        if (grid) {
            grid->bind(gl());
            gl().ProgramUniform2i(program, gl().GetUniformLocation(program, "u_target_origin"), 0, 0);
        } else {
            if (antumbra_status st = bind_output(frame, false)) return st;
            gl().ProgramUniform2i(program, gl().GetUniformLocation(program, "u_target_origin"), vp[0], vp[1]);
        }
        gl().ProgramUniform2i(program, gl().GetUniformLocation(program, "u_grid_size"), grid_w, grid_h);
        set_uniform(gl(), program, "u_radius", s.radius);
        set_uniform(gl(), program, "u_scale", s.scale);
        gl().UseProgram(program);
        return ANTUMBRA_OK;
    };

    profiler().begin_pass("occlusion");
    if (antumbra_status st = target(grid_targets ? &occlusion_ : nullptr, occlusion)) return st;
    screen_frame_.bind(gl(), occlusion, frame);
    const glm::dmat4 projection = plugin::to_dmat4(frame.projection);
    if (kernel_count_ != s.samples || kernel_method_ != s.method) {
        kernel_ = ssao::sample_kernel(s.method, s.samples);
        kernel_count_ = s.samples;
        kernel_method_ = s.method;
    }
    // What the occlusion pass and the outline pass share.
    auto occlusion_uniforms = [&](GLuint program, bool quad_filter, int rotations) {
        set_uniform(gl(), program, "u_view_to_clip", projection);
        set_uniform(gl(), program, "u_pixels_per_unit", 0.5 * vp[3] * projection[1][1]);
        set_uniform(gl(), program, "u_samples", s.samples);
        set_uniform(gl(), program, "u_layer_scale", layer_scale);
        set_uniform(gl(), program, "u_quad_filter", quad_filter ? 1 : 0);
        set_uniform(gl(), program, "u_rotations", rotations);
        set_uniform(gl(), program, "u_thickness", s.thickness * s.radius);
        gl().ProgramUniform3fv(program, gl().GetUniformLocation(program, "u_kernel"), GLsizei(kernel_.size()),
                               &kernel_[0][0]);
    };
    occlusion_uniforms(occlusion, !blur && half, 1);
    if (layer) bind_grid_texture(ssao::kUnitSecondLayer, layer);
    draw_fullscreen();
    profiler().end_pass();

    const plugin::RenderTarget* grid = &occlusion_;
    if (blur) {
        profiler().begin_pass("blur");
        if (antumbra_status st = target(half ? &blurred_ : nullptr, blur_pass)) return st;
        screen_frame_.bind(gl(), blur_pass, frame);
        set_uniform(gl(), blur_pass, "u_blur_radius", s.blur);
        bind_grid_texture(ssao::kUnitGrid, occlusion_.texture());
        draw_fullscreen();
        grid = &blurred_;
        profiler().end_pass();
    }

    if (half) {
        profiler().begin_pass("resolve");
        if (antumbra_status st = target(nullptr, resolve)) return st;
        if (outlines) {
            if (!attach_outline_mask(frame)) return fail(ANTUMBRA_ERROR_GL, "ssao: the outline mask's framebuffer is incomplete");
            gl().Enable(GL_DEPTH_TEST);
            gl().DepthFunc(GL_ALWAYS);
            gl().DepthMask(GL_TRUE);
        }
        screen_frame_.bind(gl(), resolve, frame);
        bind_grid_texture(ssao::kUnitGrid, grid->texture());
        draw_fullscreen();
        profiler().end_pass();
    }

    if (outlines) {
        // Only the marked pixels pass the depth test (the mark is 1, the rest 0; the
        // triangle lies at window depth 0.5, or 0 under a zero-to-one clip control), so the
        // full-resolution occlusion runs where the upsample would mix the two sides of an
        // outline; the early depth test skips the rest.
        profiler().begin_pass("outline");
        if (antumbra_status st = target(nullptr, outline_pass)) return st;
        if (!attach_outline_mask(frame)) return fail(ANTUMBRA_ERROR_GL, "ssao: the outline mask's framebuffer is incomplete");
        gl().Enable(GL_DEPTH_TEST);
        gl().DepthFunc(GL_LESS);
        gl().DepthMask(GL_FALSE);
        gl().ProgramUniform2i(outline_pass, gl().GetUniformLocation(outline_pass, "u_grid_size"), vp[2], vp[3]);
        set_uniform(gl(), outline_pass, "u_scale", 1);
        screen_frame_.bind(gl(), outline_pass, frame);
        const int wanted = s.method == ssao::Method::horizon ? ssao::kOutlineSamplesHorizon : ssao::kOutlineSamplesDisc;
        occlusion_uniforms(outline_pass, false, std::clamp(wanted / s.samples, 1, ssao::kMaxOutlineRotations));
        if (layer) bind_grid_texture(ssao::kUnitSecondLayer, layer);
        draw_fullscreen();
        gl().Disable(GL_DEPTH_TEST);
        gl().DepthMask(GL_TRUE);
        profiler().end_pass();
    }
    return ANTUMBRA_OK;
}

const plugin::Description kDescription = {
    "ssao",
    "Screen-space ambient occlusion: crytek, hemisphere, the thesis's disc and horizon-based (GTAO-style) "
    "methods; halo fixes up to a second depth layer rendered from the scene.",
    "1.0.0",
    ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_NONE),
    ANTUMBRA_OUTPUT_AMBIENT_OCCLUSION,
    ANTUMBRA_TECHNIQUE_USES_NORMALS | ANTUMBRA_TECHNIQUE_FRACTIONAL,
    ssao::param_table(),
};

}  // namespace

ANTUMBRA_PLUGIN(Ssao, kDescription)
