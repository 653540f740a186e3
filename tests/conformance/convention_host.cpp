#include "convention_host.hpp"

#include "host/image_io.hpp"

#include "gl/objects.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

using namespace antumbra::host;

namespace conformance {

namespace {

constexpr float kSentinel = -3.0f;

// The camera of the matrix: the suite's view of its scene, with the projection rebuilt in
// the convention's depth range and far plane and the view following the world offset.
Camera camera_for(const HostConvention& c) {
    Camera cam = conformance_camera(conformance_scene(), ConventionHost::kWidth, ConventionHost::kHeight);
    const glm::dmat4& p = cam.projection;
    const double n = p[3][2] / (p[2][2] - 1.0), f = p[3][2] / (p[2][2] + 1.0);
    const double fovy = 2.0 * std::atan(1.0 / p[1][1]);
    cam.depth_range = c.depth_range;
    cam.projection = perspective(fovy, double(cam.width) / double(cam.height), n, c.infinite_far ? 0.0 : f,
                                 c.depth_range);
    cam.view = cam.view * glm::translate(glm::dmat4(1.0), -c.world_offset);
    return cam;
}

bool has_stencil(const GladGLContext& gl, GLuint texture) {
    GLint bits = 0;
    gl.GetTextureLevelParameteriv(texture, 0, GL_TEXTURE_STENCIL_SIZE, &bits);
    return bits > 0;
}

// The host's G-buffer normals re-encoded as n * 0.5 + 0.5 in a 10-bit unorm texture.
antumbra::gl::Texture unsigned_normals(const GladGLContext& gl, const GBuffer& gb) {
    const int w = gb.width(), h = gb.height();
    std::vector<float> n(size_t(w) * size_t(h) * 4);
    gl.GetTextureImage(gb.normals(), 0, GL_RGBA, GL_FLOAT, GLsizei(n.size() * 4), n.data());
    for (size_t i = 0; i < n.size(); ++i) n[i] = (i % 4 == 3) ? 1.0f : n[i] * 0.5f + 0.5f;
    antumbra::gl::Texture t = antumbra::gl::make_texture(gl, GL_TEXTURE_2D);
    gl.TextureStorage2D(t.get(), 1, GL_RGB10_A2, w, h);
    gl.TextureSubImage2D(t.get(), 0, 0, 0, w, h, GL_RGBA, GL_FLOAT, n.data());
    return t;
}

}  // namespace

struct ConventionHost::World {
    glm::dvec3 offset;
    Scene scene;
    std::unique_ptr<RegisteredScene> registered;
    std::unique_ptr<SceneRenderer> renderer;
};

ConventionHost& ConventionHost::get() {
    static ConventionHost host;
    return host;
}

ConventionHost::World& ConventionHost::world_at(const glm::dvec3& offset) {
    for (auto& w : worlds_)
        if (w->offset == offset) return *w;
    Fixture& f = Fixture::get();
    auto w = std::make_unique<World>();
    w->offset = offset;
    w->scene = conformance_scene();
    if (offset != glm::dvec3(0.0)) w->scene.translate(offset);
    w->registered = std::make_unique<RegisteredScene>(f.context(), w->scene);
    w->renderer = std::make_unique<SceneRenderer>(f.gl(), w->scene);
    worlds_.push_back(std::move(w));
    return *worlds_.back();
}

ConventionResult ConventionHost::render(const HostConvention& c, antumbra_light_type light_type,
                                        const std::vector<std::pair<uint32_t, double>>& params) {
    Fixture& f = Fixture::get();
    const GladGLContext& gl = f.gl();
    World& world = world_at(c.world_offset);
    const Camera cam = camera_for(c);
    const bool offset_viewport = c.viewport_x != 0 || c.viewport_y != 0;
    const int target_w = kWidth + c.viewport_x + (offset_viewport ? 11 : 0);
    const int target_h = kHeight + c.viewport_y + (offset_viewport ? 7 : 0);
    const int vp[4] = {c.viewport_x, c.viewport_y, kWidth, kHeight};

    GBufferOptions options;
    options.depth_format = c.depth_format;
    GBuffer gb(gl, target_w, target_h, options);
    world.renderer->draw_gbuffer(gb, cam, vp);
    antumbra_frame_desc frame = gb.frame(cam, 0xFF, vp);
    // A depth-only texture has no stencil: the technique gets the host's separate
    // depth-stencil attachment holding the same scene's depth, as an engine that copies
    // depth into a sampled texture would hand over (a setting may count in the stencil).
    std::unique_ptr<GBuffer> stencil_target;
    if (!has_stencil(gl, gb.depth_stencil())) {
        stencil_target = std::make_unique<GBuffer>(gl, target_w, target_h);
        world.renderer->draw_gbuffer(*stencil_target, cam, vp);
        frame.depth_stencil.name = stencil_target->depth_stencil();
    }
    antumbra::gl::Texture encoded;
    if (c.normals == NormalInput::kUnsigned) {
        encoded = unsigned_normals(gl, gb);
        frame.normal_texture = encoded.get();
        frame.normal_encoding = ANTUMBRA_NORMALS_UNSIGNED;
    } else if (c.normals == NormalInput::kNone) {
        frame.normal_texture = 0;
    }
    gl.ClearTexImage(gb.visibility(), 0, GL_RED, GL_FLOAT, &kSentinel);
    (void)f.drain_gl_errors();

    // Mid-frame, the host has its G-buffer bound with its own depth convention.
    const antumbra::gl::StateSnapshot pristine = f.snapshot();
    const bool reversed = c.depth_range == ANTUMBRA_DEPTH_ZERO_TO_ONE;
    gl.BindFramebuffer(GL_FRAMEBUFFER, gb.framebuffer());
    gl.Viewport(vp[0], vp[1], vp[2], vp[3]);
    gl.ClipControl(GL_LOWER_LEFT, reversed ? GL_ZERO_TO_ONE : GL_NEGATIVE_ONE_TO_ONE);
    gl.DepthFunc(reversed ? GL_GREATER : GL_LESS);
    gl.ClearDepth(reversed ? 0.0 : 1.0);
    gl.Enable(GL_DEPTH_TEST);
    gl.Enable(GL_CULL_FACE);
    const antumbra::gl::StateSnapshot before = f.snapshot();

    ConventionResult r;
    {
        Technique t;
        for (const auto& [id, value] : params)
            check(antumbra_technique_set_param(t.get(), id, value), f.context(), "antumbra_technique_set_param");
        const antumbra_light light =
            light_type == ANTUMBRA_LIGHT_NONE ? antumbra_light{0} : world.registered->lights()[light_type - 1];
        r.status = antumbra_technique_render(t.get(), world.registered->get(), light, &frame, nullptr);
        r.message = antumbra_get_error_message(f.context());
        r.state_changes = before.differences(f.snapshot());
    }
    pristine.restore(gl);
    r.gl_errors = f.drain_gl_errors();

    const std::vector<float> all = read_red_float(gl, gb.visibility(), target_w, target_h);
    r.mask.reserve(size_t(kWidth) * kHeight);
    for (int y = 0; y < target_h; ++y)
        for (int x = 0; x < target_w; ++x) {
            const float v = all[size_t(y) * size_t(target_w) + size_t(x)];
            if (x >= vp[0] && x < vp[0] + vp[2] && y >= vp[1] && y < vp[1] + vp[3])
                r.mask.push_back(v);
            else
                r.written_outside += v != kSentinel;
        }
    return r;
}

}  // namespace conformance
