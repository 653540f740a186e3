#include "harness.hpp"

#include "host/image_io.hpp"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

using namespace antumbra::host;

namespace volumes_test {

const char* construction_name(int c) { return c == kPerTriangle ? "per_triangle" : "silhouette"; }
const char* counting_name(int c) { return c == kZPass ? "z_pass" : c == kZFail ? "z_fail" : "automatic"; }

World& World::get() {
    static World w;
    return w;
}

const char* volumes_plugin_path() { return VOLUMES_PLUGIN_PATH; }

World::World() { library_ = std::make_unique<Library>(0, ANTUMBRA_LOG_ERROR); }

antumbra_plugin* World::plugin(const std::string& path) {
    antumbra_plugin*& p = plugins_[path];
    if (!p) check(antumbra_plugin_load(library_->get(), path.c_str(), &p), library_->get(), "antumbra_plugin_load(" + path + ")");
    return p;
}

uint32_t World::param_id(const char* name, const std::string& path) {
    uint32_t id = 0;
    check(antumbra_plugin_find_param(plugin(path), name, &id), library_->get(), std::string("find_param ") + name);
    return id;
}

bool World::has_param(const char* name, const std::string& path) {
    uint32_t id = 0;
    return antumbra_plugin_find_param(plugin(path), name, &id) == ANTUMBRA_OK;
}

SceneUnderTest::SceneUnderTest(Scene scene, int width, int height, GBufferOptions options, std::string plugin_path)
    : scene_(std::move(scene)), width_(width), height_(height), plugin_path_(std::move(plugin_path)) {
    World& w = World::get();
    registered_ = std::make_unique<RegisteredScene>(w.context(), scene_);
    renderer_ = std::make_unique<SceneRenderer>(w.gl(), scene_);
    gbuffer_ = std::make_unique<GBuffer>(w.gl(), width, height, options);
}

Frame SceneUnderTest::render(const Camera& camera, const RenderOptions& o) {
    World& w = World::get();
    const GladGLContext& gl = w.gl();
    renderer_->draw_gbuffer(*gbuffer_, camera);
    if (o.stencil_before) {
        gl.BindFramebuffer(GL_FRAMEBUFFER, gbuffer_->framebuffer());
        gl.StencilMask(0xFF);
        const GLint value = o.stencil_before;
        gl.ClearBufferiv(GL_STENCIL, 0, &value);
        gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    }

    antumbra_technique* technique = o.technique;
    if (!technique)
        check(antumbra_technique_create(w.context(), w.plugin(plugin_path_), &technique), w.context(),
              "technique_create");
    std::vector<std::pair<std::string, double>> params = o.params;
    if (w.has_param("construction", plugin_path_)) params.emplace_back("construction", o.construction);
    if (w.has_param("counting", plugin_path_)) params.emplace_back("counting", o.counting);
    for (const auto& [name, value] : params)
        check(antumbra_technique_set_param(technique, w.param_id(name.c_str(), plugin_path_), value), w.context(),
              "set " + name);

    Frame f;
    f.width = width_;
    f.height = height_;
    antumbra_frame_desc desc = gbuffer_->frame(camera, o.stencil_mask);
    f.stats.struct_size = sizeof f.stats;
    f.stats.flags = o.stats ? (ANTUMBRA_STATS_GPU_TIME | ANTUMBRA_STATS_SAMPLES) : 0;
    f.status = antumbra_technique_render(technique, registered_->get(), registered_->lights().at(o.light), &desc,
                                         &f.stats);
    f.message = antumbra_get_error_message(w.context());
    if (!o.technique) antumbra_technique_destroy(technique);

    f.visibility = read_red_float(gl, gbuffer_->visibility(), width_, height_);
    f.stencil = read_stencil(gl, gbuffer_->depth_stencil(), width_, height_);
    f.depth = read_depth(gl, gbuffer_->depth_stencil(), width_, height_);
    read_ids(gl, gbuffer_->ids(), width_, height_, f.instance, f.primitive);
    return f;
}

void report(const std::string& line) {
    if (const char* v = std::getenv("VOLUMES_TEST_VERBOSE"); v && *v) std::printf("%s\n", line.c_str());
}

Camera camera_at(const glm::dvec3& eye, const glm::dvec3& target, int width, int height, double near_plane,
                 double far_plane, uint32_t depth_range, double fovy) {
    Camera c;
    c.width = width;
    c.height = height;
    c.depth_range = depth_range;
    c.view = look_at(eye, target);
    c.projection = perspective(fovy, double(width) / double(height), near_plane, far_plane, depth_range);
    return c;
}

}  // namespace volumes_test
