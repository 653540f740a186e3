#include "fixture.hpp"

#include "host/image_io.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cstdio>
#include <stdexcept>

using namespace antumbra::host;

namespace conformance {

namespace {
std::string g_plugin_path;

// The [batch] test's further lights: another sun, and spots and point lights with ranges
// over the box and the sphere, overlapping (type, position, aim, range).
struct ExtraLight {
    antumbra_light_type type;
    glm::dvec3 position, target;
    double range;
};
const ExtraLight kBatchExtraLights[] = {
    {ANTUMBRA_LIGHT_DIRECTIONAL, {-1.0, 3.0, 0.5}, {0.0, 0.0, 0.0}, 0.0},
    {ANTUMBRA_LIGHT_SPOT, {-1.0, 2.4, 0.8}, {-0.5, 0.0, 0.2}, 4.0},
    {ANTUMBRA_LIGHT_SPOT, {0.2, 2.6, -0.9}, {0.2, 0.0, 0.1}, 3.5},
    {ANTUMBRA_LIGHT_POINT, {0.9, 2.0, 0.6}, {0.0, 0.0, 0.0}, 3.5},
    {ANTUMBRA_LIGHT_POINT, {-0.8, 1.9, -0.7}, {0.0, 0.0, 0.0}, 3.0},
};

antumbra_light_desc light_of(antumbra_light_type type) {
    antumbra_light_desc d{};
    d.struct_size = sizeof d;
    d.type = type;
    const double pos[3] = {0.6, 3.0, 0.9};
    const glm::dvec3 dir = glm::normalize(glm::dvec3(-0.25, -1.0, -0.2));
    for (int k = 0; k < 3; ++k) {
        d.position[k] = pos[k];
        d.direction[k] = dir[k];
    }
    d.spot_angle = 0.7;
    d.size[0] = 0.6;
    d.size[1] = 0.4;
    return d;
}
}  // namespace

Scene conformance_scene_geometry() {
    // A ground plane, a box standing on it and a sphere floating above: shadows on the
    // ground, on the box, and a caster that touches nothing.
    Scene scene;
    scene.name = "conformance";
    const uint32_t plane = scene.add_mesh(make_plane(2.5, 4));
    scene.add_instance(plane, glm::dmat4(1.0), glm::vec3(0.8f), "ground");
    const uint32_t box = scene.add_mesh(make_box(glm::dvec3(0.4, 0.5, 0.3)));
    scene.add_instance(box, glm::translate(glm::dmat4(1.0), glm::dvec3(-0.5, 0.5, 0.2)), glm::vec3(0.7f), "box");
    const uint32_t sphere = scene.add_mesh(make_uv_sphere(0.35, 12, 24));
    scene.add_instance(sphere, glm::translate(glm::dmat4(1.0), glm::dvec3(0.6, 1.2, -0.2)), glm::vec3(0.7f), "sphere");
    return scene;
}

Scene conformance_scene() {
    Scene scene = conformance_scene_geometry();
    for (uint32_t t = ANTUMBRA_LIGHT_DIRECTIONAL; t < ANTUMBRA_LIGHT_TYPE_COUNT; ++t) scene.lights.push_back(light_of(t));
    return scene;
}

Camera conformance_camera(const Scene& scene, int width, int height) {
    return orbit_camera(scene.bounds(), 0.5, 0.6, width, height, 0.8);
}

const std::string& plugin_path() { return g_plugin_path; }
void set_plugin_path(const std::string& path) { g_plugin_path = path; }

Fixture& Fixture::get() {
    static Fixture f;
    return f;
}

Fixture::Fixture() {
    const GladGLContext& g = gl();
    g.Enable(GL_DEBUG_OUTPUT);
    g.Enable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    g.DebugMessageCallback(&Fixture::on_debug, this);

    library_ = std::make_unique<Library>(0, kLogSilent);
    check(antumbra_plugin_load(library_->get(), g_plugin_path.c_str(), &plugin_), library_->get(),
          "antumbra_plugin_load('" + g_plugin_path + "')");
    info_.struct_size = sizeof info_;
    check(antumbra_plugin_get_info(plugin_, &info_), library_->get(), "antumbra_plugin_get_info");

    scene_ = conformance_scene_geometry();
    for (uint32_t t = ANTUMBRA_LIGHT_DIRECTIONAL; t < ANTUMBRA_LIGHT_TYPE_COUNT; ++t) {
        scene_.lights.push_back(light_of(t));
        light_types_.push_back(t);
        light_names_.push_back(light_type_name(t));
    }
    one_per_type_ = scene_.lights.size();
    int extra = 0;
    for (const ExtraLight& e : kBatchExtraLights) {
        antumbra_light_desc d = light_of(e.type);
        const glm::dvec3 dir = glm::normalize(e.target - e.position);
        for (int k = 0; k < 3; ++k) {
            d.position[k] = e.position[k];
            d.direction[k] = dir[k];
        }
        d.range = e.range;
        d.spot_angle = 0.55;
        scene_.lights.push_back(d);
        light_types_.push_back(e.type);
        light_names_.push_back(std::string(light_type_name(e.type)) + " #" + std::to_string(++extra) +
                               (e.range > 0.0 ? " (range " + std::to_string(e.range).substr(0, 3) + ")" : ""));
    }
    registered_ = std::make_unique<RegisteredScene>(library_->get(), scene_);
    renderer_ = std::make_unique<SceneRenderer>(g, scene_);
    gbuffer_ = std::make_unique<GBuffer>(g, viewport_[0] + viewport_[2] + 7, viewport_[1] + viewport_[3] + 4);
    camera_ = conformance_camera(scene_, viewport_[2], viewport_[3]);
    redraw_gbuffer();
}

void GLAD_API_PTR Fixture::on_debug(GLenum, GLenum type, GLuint, GLenum, GLsizei, const GLchar* message,
                                    const void* user) {
    if (type != GL_DEBUG_TYPE_ERROR) return;
    static_cast<const Fixture*>(user)->gl_errors_.emplace_back(message);
}

std::vector<antumbra_light> Fixture::supported_lights() const {
    if (is_ao()) return {antumbra_light{0}};
    std::vector<antumbra_light> out;
    for (size_t i = 0; i < one_per_type_; ++i)
        if (info_.light_types & ANTUMBRA_LIGHT_BIT(light_types_[i])) out.push_back(registered_->lights()[i]);
    return out;
}

std::vector<antumbra_light> Fixture::batch_lights() const {
    std::vector<antumbra_light> out = supported_lights();
    if (is_ao()) return out;
    for (size_t i = one_per_type_; i < light_types_.size(); ++i)
        if (info_.light_types & ANTUMBRA_LIGHT_BIT(light_types_[i])) out.push_back(registered_->lights()[i]);
    return out;
}

std::vector<antumbra_light_type> Fixture::supported_light_types() const {
    std::vector<antumbra_light_type> out;
    for (size_t i = 0; i < one_per_type_; ++i)
        if (info_.light_types & ANTUMBRA_LIGHT_BIT(light_types_[i])) out.push_back(light_types_[i]);
    return out;
}

antumbra_light Fixture::unsupported_light() const {
    if (is_ao()) return registered_->lights()[0];  // AO takes no light at all
    for (size_t i = 0; i < one_per_type_; ++i)
        if (!(info_.light_types & ANTUMBRA_LIGHT_BIT(light_types_[i]))) return registered_->lights()[i];
    return antumbra_light{0};
}

const char* Fixture::light_name(antumbra_light light) const {
    for (size_t i = 0; i < light_types_.size(); ++i)
        if (registered_->lights()[i].id == light.id) return light_names_[i].c_str();
    return "none";
}

antumbra_frame_desc Fixture::frame(uint32_t stencil_mask) const {
    return gbuffer_->frame(camera_, stencil_mask, viewport_);
}

void Fixture::redraw_gbuffer() const {
    renderer_->draw_gbuffer(*gbuffer_, camera_, viewport_);
}

void Fixture::fill_output(float value) const {
    gl().ClearTexImage(gbuffer_->visibility(), 0, GL_RED, GL_FLOAT, &value);
}

std::vector<float> Fixture::read_output() const {
    return read_red_float(gl(), gbuffer_->visibility(), gbuffer_->width(), gbuffer_->height());
}

std::vector<std::string> Fixture::drain_gl_errors() const {
    std::vector<std::string> out;
    out.swap(gl_errors_);
    for (GLenum e = gl().GetError(); e != GL_NO_ERROR; e = gl().GetError()) {
        char buf[48];
        std::snprintf(buf, sizeof buf, "glGetError() = 0x%04X", e);
        out.emplace_back(buf);
    }
    return out;
}

antumbra::gl::StateSnapshot Fixture::snapshot() const {
    return antumbra::gl::StateSnapshot::capture(gl(), antumbra::gl::StateScope::everything(gl()));
}

Technique::Technique() {
    Fixture& f = Fixture::get();
    check(antumbra_technique_create(f.context(), f.plugin(), &t), f.context(), "antumbra_technique_create");
}

Technique::~Technique() { antumbra_technique_destroy(t); }

HostState::HostState(const GladGLContext& g) : gl(g) {
    gl.CreateFramebuffers(1, &fbo);
    gl.CreateTextures(GL_TEXTURE_2D, 1, &color);
    gl.TextureStorage2D(color, 1, GL_RGBA8, 16, 16);
    gl.NamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, color, 0);
    gl.CreateVertexArrays(1, &vao);
    gl.CreateBuffers(1, &buffer);
    gl.NamedBufferStorage(buffer, 4096, nullptr, GL_DYNAMIC_STORAGE_BIT);
    gl.CreateTextures(GL_TEXTURE_2D, 1, &tex2d);
    gl.TextureStorage2D(tex2d, 1, GL_RGBA8, 4, 4);
    gl.CreateTextures(GL_TEXTURE_CUBE_MAP, 1, &cube);
    gl.TextureStorage2D(cube, 1, GL_RGBA8, 4, 4);
    gl.CreateTextures(GL_TEXTURE_2D_ARRAY, 1, &array);
    gl.TextureStorage3D(array, 1, GL_RGBA8, 4, 4, 2);
    gl.CreateSamplers(1, &sampler);
    const char* vs = "#version 450 core\nvoid main() { gl_Position = vec4(0.0); }\n";
    const GLuint shader = gl.CreateShader(GL_VERTEX_SHADER);
    gl.ShaderSource(shader, 1, &vs, nullptr);
    gl.CompileShader(shader);
    program = gl.CreateProgram();
    gl.AttachShader(program, shader);
    gl.LinkProgram(program);
    gl.DeleteShader(shader);
}

HostState::~HostState() {
    gl.DeleteFramebuffers(1, &fbo);
    gl.DeleteTextures(1, &color);
    gl.DeleteVertexArrays(1, &vao);
    gl.DeleteBuffers(1, &buffer);
    gl.DeleteTextures(1, &tex2d);
    gl.DeleteTextures(1, &cube);
    gl.DeleteTextures(1, &array);
    gl.DeleteSamplers(1, &sampler);
    gl.DeleteProgram(program);
}

void HostState::apply() const {
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.UseProgram(program);
    gl.BindVertexArray(vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, buffer);
    gl.BindBufferRange(GL_UNIFORM_BUFFER, 0, buffer, 256, 512);
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, buffer);
    gl.BindBuffer(GL_PIXEL_PACK_BUFFER, buffer);
    gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, buffer);
    gl.BindBuffer(GL_QUERY_BUFFER, buffer);
    for (GLenum unit = 0; unit < 8; ++unit) {
        gl.ActiveTexture(GL_TEXTURE0 + unit);
        gl.BindTexture(GL_TEXTURE_2D, tex2d);
        gl.BindTexture(GL_TEXTURE_CUBE_MAP, cube);
        gl.BindTexture(GL_TEXTURE_2D_ARRAY, array);
        gl.BindSampler(unit, sampler);
    }
    gl.ActiveTexture(GL_TEXTURE3);
    gl.BindImageTexture(2, tex2d, 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA8);
    gl.Enable(GL_BLEND);
    gl.BlendFuncSeparate(GL_ONE, GL_ONE, GL_SRC_ALPHA, GL_ZERO);
    gl.BlendEquationSeparate(GL_MAX, GL_FUNC_ADD);
    gl.BlendColor(0.1f, 0.2f, 0.3f, 0.4f);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_GREATER);
    gl.DepthMask(GL_FALSE);
    gl.Enable(GL_STENCIL_TEST);
    gl.StencilFuncSeparate(GL_FRONT, GL_NOTEQUAL, 3, 0x7F);
    gl.StencilFuncSeparate(GL_BACK, GL_LEQUAL, 1, 0x3F);
    gl.StencilOpSeparate(GL_FRONT, GL_INCR, GL_DECR, GL_INVERT);
    gl.StencilOpSeparate(GL_BACK, GL_REPLACE, GL_INCR_WRAP, GL_DECR_WRAP);
    gl.StencilMaskSeparate(GL_FRONT, 0x3C);
    gl.StencilMaskSeparate(GL_BACK, 0xC3);
    gl.Enable(GL_CULL_FACE);
    gl.CullFace(GL_FRONT);
    gl.FrontFace(GL_CW);
    gl.Enable(GL_SCISSOR_TEST);
    gl.Scissor(1, 2, 3, 4);
    gl.Viewport(7, 9, 11, 13);
    gl.DepthRange(0.25, 0.75);
    gl.Enable(GL_POLYGON_OFFSET_FILL);
    gl.PolygonOffset(1.5f, 2.5f);
    gl.ClipControl(GL_UPPER_LEFT, GL_ZERO_TO_ONE);
    gl.ColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
    gl.ClearColor(0.3f, 0.6f, 0.9f, 0.5f);
    gl.ClearDepth(0.25);
    gl.ClearStencil(7);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 2);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 8);
    gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 7);
    gl.PixelStorei(GL_PACK_SKIP_ROWS, 1);
    gl.Enable(GL_PRIMITIVE_RESTART);
    gl.PrimitiveRestartIndex(77);
    gl.ProvokingVertex(GL_FIRST_VERTEX_CONVENTION);
    gl.Enable(GL_DEPTH_CLAMP);
    gl.Enable(GL_PROGRAM_POINT_SIZE);
    gl.PointSize(3.0f);
    gl.Enable(GL_RASTERIZER_DISCARD);
    gl.PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    gl.Enable(GL_FRAMEBUFFER_SRGB);
    gl.PatchParameteri(GL_PATCH_VERTICES, 4);
}

std::string status_text(antumbra_status s) {
    return std::string(antumbra_status_name(s)) + " (" + std::to_string(s) + ")";
}

}  // namespace conformance
