#include "harness.hpp"

#include "host/image_io.hpp"

#include "gl/state.hpp"

#include "plugin/frame_math.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <stdexcept>

namespace shadowtest {

using antumbra::host::check;

Gl& Gl::get() {
    static Gl g;
    return g;
}

// Tests of other map techniques (arealight, pcss) built on this harness name theirs here,
// each with a leading comma.
#ifndef ANTUMBRA_EXTRA_TEST_PLUGINS
#define ANTUMBRA_EXTRA_TEST_PLUGINS
#endif

Gl::Gl() {
    library = std::make_unique<antumbra::host::Library>(0, ANTUMBRA_LOG_ERROR);
#ifndef ANTUMBRA_VOLUMES_PLUGIN
#define ANTUMBRA_VOLUMES_PLUGIN ""
#endif
    for (const char* path : {ANTUMBRA_SHADOWMAP_PLUGIN, ANTUMBRA_CUBEMAP_PLUGIN, ANTUMBRA_NONE_PLUGIN,
                             ANTUMBRA_VOLUMES_PLUGIN ANTUMBRA_EXTRA_TEST_PLUGINS}) {
        if (!*path) continue;
        antumbra_plugin* p = nullptr;
        check(antumbra_plugin_load(library->get(), path, &p), library->get(), std::string("loading ") + path);
    }
}

World::World(Scene scene) : scene_(std::move(scene)) {
    Gl& g = Gl::get();
    registered_ = std::make_unique<antumbra::host::RegisteredScene>(g.context(), scene_);
    renderer_ = std::make_unique<antumbra::host::SceneRenderer>(g.gl(), scene_);
}

void World::update_light(size_t i, const antumbra_light_desc& desc) {
    scene_.lights.at(i) = desc;
    check(antumbra_light_update(handle(), light(i), &desc), Gl::get().context(), "antumbra_light_update");
}

void World::update_instance(size_t i, const glm::dmat4& model, uint32_t flags) {
    auto& inst = scene_.instances.at(i);
    inst.model = model;
    inst.flags = flags;
    antumbra_instance_desc d{};
    d.struct_size = sizeof d;
    d.flags = flags;
    d.mesh = registered_->meshes().at(inst.mesh);
    std::memcpy(d.model, glm::value_ptr(model), sizeof d.model);
    check(antumbra_instance_update(handle(), registered_->instances().at(i), &d), Gl::get().context(),
          "antumbra_instance_update");  // the renderer reads scene_, already updated
}

antumbra::shadow::ShadowScene World::shadow_scene() const {
    antumbra::shadow::ShadowScene s;
    for (const auto& inst : scene_.instances) {
        if (inst.flags & ANTUMBRA_INSTANCE_HIDDEN) continue;
        const auto& m = scene_.meshes[inst.mesh];
        antumbra::shadow::Box object, world;
        for (size_t v = 0; v + 2 < m.positions.size(); v += 3)
            object.add(glm::dvec3(m.positions[v], m.positions[v + 1], m.positions[v + 2]));
        for (const glm::dvec3& c : object.corners()) world.add(glm::dvec3(inst.model * glm::dvec4(c, 1.0)));
        s.add(world, !(inst.flags & ANTUMBRA_INSTANCE_NO_CAST), !(inst.flags & ANTUMBRA_INSTANCE_NO_RECEIVE));
    }
    if (s.receivers.empty()) {
        s.receivers = s.everything;
        for (auto& ib : s.instances) ib.receives = true;
    }
    return s;
}

Technique::Technique(const std::string& plugin) {
    Gl& g = Gl::get();
    plugin_ = g.plugin(plugin);
    check(antumbra_technique_create(g.context(), plugin_, &t_), g.context(), "antumbra_technique_create");
}

Technique::~Technique() { antumbra_technique_destroy(t_); }

Technique& Technique::set(const std::string& param, double value) {
    Gl& g = Gl::get();
    uint32_t id = 0;
    check(antumbra_plugin_find_param(plugin_, param.c_str(), &id), g.context(), "find_param " + param);
    check(antumbra_technique_set_param(t_, id, value), g.context(), "set_param " + param);
    return *this;
}

double Technique::param(const std::string& name) const {
    Gl& g = Gl::get();
    uint32_t id = 0;
    check(antumbra_plugin_find_param(plugin_, name.c_str(), &id), g.context(), "find_param " + name);
    double v = 0;
    check(antumbra_technique_get_param(t_, id, &v), g.context(), "get_param " + name);
    return v;
}

Frame render(World& world, Technique& technique, antumbra_light light, const Camera& camera,
             const RenderOptions& options) {
    Gl& g = Gl::get();
    const GladGLContext& gl = g.gl();
    antumbra::host::GBuffer gbuffer(gl, camera.width, camera.height);
    world.renderer().draw_gbuffer(gbuffer, camera);
    antumbra_frame_desc frame = gbuffer.frame(camera);
    if (!options.with_normals) frame.normal_texture = 0;
    const float sentinel = -7.0f;
    gl.ClearTexImage(gbuffer.visibility(), 0, GL_RED, GL_FLOAT, &sentinel);
    Frame f;
    f.width = camera.width;
    f.height = camera.height;
    f.stats.struct_size = sizeof f.stats;
    f.stats.flags = options.stats_flags;
    f.prepare_stats.struct_size = sizeof f.prepare_stats;
    std::optional<antumbra::gl::StateSnapshot> before;
    if (options.check_state) before = antumbra::gl::StateSnapshot::capture(gl, antumbra::gl::StateScope::everything(gl));
    if (options.prepare_first)
        check(antumbra_technique_prepare(technique.get(), world.handle(), light, &frame, &f.prepare_stats), g.context(),
              "antumbra_technique_prepare");
    check(antumbra_technique_render(technique.get(), world.handle(), light, &frame, &f.stats), g.context(),
          "antumbra_technique_render");
    if (before)
        f.state_changes =
            before->differences(antumbra::gl::StateSnapshot::capture(gl, antumbra::gl::StateScope::everything(gl)));
    f.visibility = antumbra::host::read_red_float(gl, gbuffer.visibility(), f.width, f.height);
    f.depth = antumbra::host::read_depth(gl, gbuffer.depth_stencil(), f.width, f.height);
    antumbra::host::read_ids(gl, gbuffer.ids(), f.width, f.height, f.instance, f.primitive);
    {
        std::vector<float> rgba(size_t(f.width) * size_t(f.height) * 4);
        gl.GetTextureImage(gbuffer.normals(), 0, GL_RGBA, GL_FLOAT, GLsizei(rgba.size() * 4), rgba.data());
        f.normal.resize(size_t(f.width) * size_t(f.height));
        for (size_t i = 0; i < f.normal.size(); ++i) f.normal[i] = glm::vec3(rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2]);
    }
    const glm::dmat4 inv = glm::inverse(camera.projection * camera.view);
    const bool zero_to_one = camera.depth_range == ANTUMBRA_DEPTH_ZERO_TO_ONE;
    f.world.resize(f.depth.size());
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) {
            const size_t i = f.index(x, y);
            const double d = f.depth[i];
            const glm::dvec4 ndc((x + 0.5) / f.width * 2.0 - 1.0, (y + 0.5) / f.height * 2.0 - 1.0,
                                 zero_to_one ? d : d * 2.0 - 1.0, 1.0);
            const glm::dvec4 w = inv * ndc;
            f.world[i] = glm::dvec3(w) / w.w;
        }
    return f;
}

std::vector<size_t> batch_differs_from_singles(World& world, Technique& batched,
                                               const std::vector<antumbra_light>& lights, const Camera& camera,
                                               const std::vector<Frame>& singles) {
    const GladGLContext& gl = Gl::get().gl();
    const Frame& ref = singles.front();
    antumbra::host::GBuffer gbuffer(gl, ref.width, ref.height);
    world.renderer().draw_gbuffer(gbuffer, camera);
    GLuint masks = 0;
    gl.CreateTextures(GL_TEXTURE_2D_ARRAY, 1, &masks);
    gl.TextureStorage3D(masks, 1, GL_R32F, ref.width, ref.height, GLsizei(lights.size()));
    antumbra_frame_desc frame = gbuffer.frame(camera);
    frame.output_texture = 0;
    antumbra_light_outputs out{};
    out.struct_size = sizeof out;
    out.kind = ANTUMBRA_LIGHT_OUTPUTS_TEXTURE_ARRAY;
    out.array_texture = masks;
    const antumbra_status result = antumbra_technique_render_lights(
        batched.get(), world.handle(), lights.data(), uint32_t(lights.size()), &frame, &out, nullptr, nullptr);
    std::vector<float> got(size_t(ref.width) * size_t(ref.height) * lights.size());
    if (result == ANTUMBRA_OK)
        gl.GetTextureImage(masks, 0, GL_RED, GL_FLOAT, GLsizei(got.size() * sizeof(float)), got.data());
    gl.DeleteTextures(1, &masks);
    check(result, Gl::get().context(), "antumbra_technique_render_lights");
    std::vector<size_t> differ(lights.size(), 0);
    for (size_t l = 0; l < lights.size(); ++l) {
        const size_t n = singles[l].visibility.size();
        for (size_t i = 0; i < n; ++i) differ[l] += std::memcmp(&got[l * n + i], &singles[l].visibility[i], sizeof(float)) != 0;
    }
    return differ;
}

HostBindings::HostBindings() {
    const GladGLContext& gl = Gl::get().gl();
    gl.CreateBuffers(4, buffers);
    for (GLuint b : buffers) gl.NamedBufferData(b, 64, nullptr, GL_STATIC_DRAW);
    for (GLuint slot = 0; slot < 3; ++slot) gl.BindBufferRange(GL_SHADER_STORAGE_BUFFER, slot, buffers[slot], 0, 32);
    gl.BindBuffer(GL_DRAW_INDIRECT_BUFFER, buffers[3]);
    gl.CreateVertexArrays(1, &vao);
    gl.BindVertexArray(vao);
    gl.CreateTextures(GL_TEXTURE_CUBE_MAP_ARRAY, 1, &cube_array);
    gl.TextureStorage3D(cube_array, 1, GL_R8, 4, 4, 6);
    gl.BindTextureUnit(2, cube_array);
}

HostBindings::~HostBindings() {
    const GladGLContext& gl = Gl::get().gl();
    gl.BindTextureUnit(2, 0);
    gl.DeleteTextures(1, &cube_array);
    gl.BindVertexArray(0);
    gl.DeleteVertexArrays(1, &vao);
    for (GLuint slot = 0; slot < 3; ++slot) gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, slot, 0);
    gl.BindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
    gl.DeleteBuffers(4, buffers);
}

BatchTargets::BatchTargets(World& world, const Camera& camera, size_t count, float sentinel)
    : gbuffer(Gl::get().gl(), camera.width, camera.height), outputs(count), width(camera.width),
      height(camera.height) {
    const GladGLContext& gl = Gl::get().gl();
    world.renderer().draw_gbuffer(gbuffer, camera);
    frame = gbuffer.frame(camera);
    frame.output_texture = 0;
    gl.CreateTextures(GL_TEXTURE_2D, GLsizei(outputs.size()), outputs.data());
    for (GLuint o : outputs) {
        gl.TextureStorage2D(o, 1, GL_R32F, width, height);
        gl.ClearTexImage(o, 0, GL_RED, GL_FLOAT, &sentinel);
    }
    out.struct_size = sizeof out;
    out.kind = ANTUMBRA_LIGHT_OUTPUTS_TEXTURES;
    out.textures = outputs.data();
}

BatchTargets::~BatchTargets() {
    Gl::get().gl().DeleteTextures(GLsizei(outputs.size()), outputs.data());
}

std::vector<float> BatchTargets::read(size_t i) const {
    return antumbra::host::read_red_float(Gl::get().gl(), outputs[i], width, height);
}

antumbra_cache_info cache_info(const Technique& t) {
    antumbra_cache_info info{};
    info.struct_size = sizeof info;
    check(antumbra_technique_get_cache_info(t.get(), &info), Gl::get().context(), "antumbra_technique_get_cache_info");
    return info;
}

Camera look_camera(const glm::dvec3& eye, const glm::dvec3& target, int size, double fovy, double near_plane,
                   double far_plane, const glm::dvec3& up) {
    Camera c;
    c.width = size;
    c.height = size;
    c.view = antumbra::host::look_at(eye, target, up);
    c.projection = antumbra::host::perspective(fovy, 1.0, near_plane, far_plane);
    return c;
}

Camera orthographic_camera(const glm::dvec3& eye, const glm::dvec3& target, int size, double half_width) {
    Camera c;
    c.width = c.height = size;
    c.view = antumbra::host::look_at(eye, target);
    c.projection = glm::ortho(-half_width, half_width, -half_width, half_width, 0.1, 60.0);
    return c;
}

Camera reversed_infinite_camera(const glm::dvec3& eye, const glm::dvec3& target, int size) {
    Camera c;
    c.width = c.height = size;
    c.view = antumbra::host::look_at(eye, target);
    c.projection = antumbra::host::perspective(0.9, 1.0, 0.05, 0.0, ANTUMBRA_DEPTH_ZERO_TO_ONE);
    c.depth_range = ANTUMBRA_DEPTH_ZERO_TO_ONE;
    return c;
}

antumbra_plugin_light_desc plugin_light_desc(const antumbra_light_desc& d) {
    antumbra_plugin_light_desc p{};
    p.struct_size = sizeof p;
    p.type = d.type;
    for (int k = 0; k < 3; ++k) {
        p.position[k] = d.position[k];
        p.direction[k] = d.direction[k];
    }
    p.range = d.range;
    p.spot_angle = d.spot_angle;
    return p;
}

antumbra::shadow::MapSettings settings_of(const Technique& t) {
    using namespace antumbra::shadow;
    static const std::pair<uint32_t, const char*> kShared[] = {
        {kParamResolution, "resolution"},   {kParamDepthFormat, "depth_format"}, {kParamBiasMode, "bias_mode"},
        {kParamConstantBias, "constant_bias"}, {kParamSlopeBias, "slope_bias"}, {kParamNormalOffset, "normal_offset"},
        {kParamFilter, "filter"},           {kParamFilterRadius, "filter_radius"},
        {kParamPoissonSamples, "poisson_samples"}};
    std::vector<uint32_t> ids;
    std::vector<double> values;
    for (const auto& [id, name] : kShared) {
        ids.push_back(id);
        values.push_back(t.param(name));
    }
    antumbra_call call{};
    call.params = values.data();
    call.param_ids = ids.data();
    call.param_count = uint32_t(ids.size());
    return read_settings(call);
}

antumbra::shadow::LightSpace directional_fit(const World& world, const glm::dvec3& direction, const Camera& camera,
                                             const antumbra::shadow::MapSettings& settings) {
    antumbra::shadow::CameraFrustum cam;
    cam.view = camera.view;
    cam.projection = camera.projection;
    cam.zero_to_one = camera.depth_range == ANTUMBRA_DEPTH_ZERO_TO_ONE;
    return antumbra::shadow::fit_directional(world.shadow_scene(), glm::normalize(direction), cam,
                                             antumbra::shadow::map_layout(settings));
}

void save_mask(const std::string& name, const Frame& frame) {
    const char* dir = std::getenv("ANTUMBRA_TEST_OUT");
    if (!dir || !*dir) return;
    std::filesystem::create_directories(dir);
    antumbra::host::write_png_gray(std::string(dir) + "/" + name + ".png", frame.width, frame.height, frame.visibility);
}

uint32_t pass_draws(const Frame& f, const char* name) {
    for (uint32_t p = 0; p < f.stats.pass_count && p < ANTUMBRA_MAX_PASSES; ++p)
        if (std::string(f.stats.passes[p].name) == name) return f.stats.passes[p].draw_calls;
    return 0;
}

Scene ground_with_three_boxes() {
    Scene s;
    s.add_instance(s.add_mesh(antumbra::host::make_plane(6.0, 6)), glm::dmat4(1.0), glm::vec3(0.8f), "ground");
    const uint32_t box = s.add_mesh(antumbra::host::make_box({0.3, 0.3, 0.3}));
    for (const glm::dvec3& at : {glm::dvec3(0.0, 0.3, 0.0), glm::dvec3(2.5, 0.3, 1.0), glm::dvec3(-2.0, 0.3, -2.5)})
        s.add_instance(box, glm::translate(glm::dmat4(1.0), at), glm::vec3(0.7f), "box");
    return s;
}

}  // namespace shadowtest
