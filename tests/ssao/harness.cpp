#include "harness.hpp"

#include "host/gbuffer.hpp"
#include "host/image_io.hpp"
#include "host/reference_bridge.hpp"

#include "gl/objects.hpp"
#include "gl/state.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>

namespace ssaotest {

using antumbra::host::check;

namespace {

struct Gl {
    static Gl& get() {
        static Gl g;
        return g;
    }
    antumbra::host::EglContext egl{false};
    std::unique_ptr<antumbra::host::Library> library;
    antumbra_plugin* plugin = nullptr;

private:
    Gl() {
        library = std::make_unique<antumbra::host::Library>(0, ANTUMBRA_LOG_ERROR);
        check(antumbra_plugin_load(library->get(), ANTUMBRA_SSAO_PLUGIN, &plugin), library->get(), "loading ssao");
    }
};

}  // namespace

struct AoWorld::Registered {
    antumbra::host::RegisteredScene scene;
    antumbra::host::SceneRenderer renderer;
};

AoWorld::AoWorld(Scene scene) : scene_(std::move(scene)) {
    Gl& g = Gl::get();
    registered_.reset(new Registered{antumbra::host::RegisteredScene(g.library->get(), scene_),
                                     antumbra::host::SceneRenderer(g.egl.gl(), scene_)});
    tracer_ = std::make_unique<antumbra::reference::Tracer>(antumbra::host::to_reference(scene_));
}

AoWorld::~AoWorld() = default;

AoFrame AoWorld::render(const Camera& camera, const Params& params, bool with_normals,
                        std::vector<std::string>* state_changes) {
    Gl& g = Gl::get();
    const GladGLContext& gl = g.egl.gl();
    antumbra_context* ctx = g.library->get();
    antumbra_technique* t = nullptr;
    check(antumbra_technique_create(ctx, g.plugin, &t), ctx, "antumbra_technique_create");
    for (const auto& [name, value] : params) {
        uint32_t id = 0;
        check(antumbra_plugin_find_param(g.plugin, name.c_str(), &id), ctx, "find_param " + name);
        check(antumbra_technique_set_param(t, id, value), ctx, "set_param " + name);
    }
    antumbra::host::GBuffer gbuffer(gl, camera.width, camera.height);
    registered_->renderer.draw_gbuffer(gbuffer, camera);
    antumbra_frame_desc frame = gbuffer.frame(camera);
    if (!with_normals) frame.normal_texture = 0;
    antumbra::gl::Buffer host_buffer;
    std::optional<antumbra::gl::StateSnapshot> before;
    if (state_changes) {
        host_buffer = antumbra::gl::make_buffer(gl);
        gl.NamedBufferData(host_buffer.get(), 64, nullptr, GL_STATIC_DRAW);
        gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, host_buffer.get());
        gl.BindBuffer(GL_DRAW_INDIRECT_BUFFER, host_buffer.get());
        gl.Enable(GL_PROGRAM_POINT_SIZE);
        gl.PointSize(3.0f);
        before = antumbra::gl::StateSnapshot::capture(gl, antumbra::gl::StateScope::everything(gl));
    }
    const antumbra_status st = antumbra_technique_render(t, registered_->scene.get(), antumbra_light{0}, &frame, nullptr);
    if (state_changes) {
        *state_changes = before->differences(antumbra::gl::StateSnapshot::capture(gl, antumbra::gl::StateScope::everything(gl)));
        gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, 0);
        gl.BindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
        gl.Disable(GL_PROGRAM_POINT_SIZE);
        gl.PointSize(1.0f);
    }
    const std::string message = st ? antumbra_get_error_message(ctx) : "";
    antumbra_technique_destroy(t);
    if (st) throw std::runtime_error("antumbra_technique_render: " + message);

    AoFrame f;
    f.width = camera.width;
    f.height = camera.height;
    f.ao = antumbra::host::read_red_float(gl, gbuffer.visibility(), f.width, f.height);
    antumbra::host::read_ids(gl, gbuffer.ids(), f.width, f.height, f.instance, f.primitive);
    f.raster = antumbra::host::raster_surfaces(gl, gbuffer);
    const std::vector<float> depth = antumbra::host::read_depth(gl, gbuffer.depth_stencil(), f.width, f.height);
    const glm::dmat4 inverse = glm::inverse(camera.projection * camera.view);
    const bool zero_to_one = camera.depth_range == ANTUMBRA_DEPTH_ZERO_TO_ONE;
    f.world.resize(depth.size());
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) {
            const double d = depth[f.index(x, y)];
            const glm::dvec4 ndc((x + 0.5) / f.width * 2.0 - 1.0, (y + 0.5) / f.height * 2.0 - 1.0,
                                 zero_to_one ? d : d * 2.0 - 1.0, 1.0);
            const glm::dvec4 w = inverse * ndc;
            f.world[f.index(x, y)] = glm::dvec3(w) / w.w;
        }
    return f;
}

const antumbra::reference::VisibilityImage& AoWorld::reference(const Camera& camera, double radius, int samples,
                                                               uint64_t seed) {
    const std::string key = std::to_string(camera.width) + "x" + std::to_string(camera.height) + " " +
                            std::to_string(radius) + " " + std::to_string(samples) + " " + std::to_string(seed) +
                            " " + std::to_string(camera.view[3][0]) + std::to_string(camera.view[3][1]) +
                            std::to_string(camera.view[3][2]) + std::to_string(camera.view[0][0]);
    auto it = references_.find(key);
    if (it != references_.end()) return it->second;
    antumbra::reference::Settings s;
    s.ao_radius = radius;
    s.ao_samples = samples;
    s.seed = seed;
    s.threads = 2;
    s.progress = false;
    const auto cache = antumbra::reference::ResultCache::from_environment();
    return references_
        .emplace(key, antumbra::reference::ambient_occlusion_cached(*tracer_, cache,
                                                                    antumbra::host::to_reference(camera), s))
        .first->second;
}

Comparison AoWorld::compare(const AoFrame& frame, const Camera& camera, double radius, int samples,
                            const std::string& save_as) {
    const auto& ref = reference(camera, radius, samples);
    const char* dir = std::getenv("ANTUMBRA_TEST_OUT");
    if (dir && *dir && !save_as.empty()) {
        std::filesystem::create_directories(dir);
        antumbra::reference::write_signed_error_png(std::string(dir) + "/" + save_as + "_error.png", ref, frame.ao,
                                                    &frame.raster);
    }
    const antumbra::reference::Camera c = antumbra::host::to_reference(camera);
    const antumbra::reference::SurfaceImage& surfaces_seen = surfaces(camera);
    Comparison out;
    out.soft = antumbra::reference::compare_soft(ref, frame.ao, &frame.raster);
    antumbra::reference::HaloSettings halo;
    halo.separation = radius;
    out.halo = antumbra::reference::compare_halo(ref, surfaces_seen, c, frame.ao, &frame.raster, halo);
    if (dir && *dir && !save_as.empty()) {
        const std::vector<uint8_t> mask = antumbra::reference::halo_pixels(surfaces_seen, c, halo);
        antumbra::host::write_png_gray(std::string(dir) + "/" + save_as + "_halo_pixels.png", frame.width,
                                       frame.height, std::vector<float>(mask.begin(), mask.end()));
    }
    return out;
}

const antumbra::reference::SurfaceImage& AoWorld::surfaces(const Camera& camera) {
    const std::string key = std::to_string(camera.width) + " " + std::to_string(camera.view[3][0]) +
                            std::to_string(camera.view[3][1]) + std::to_string(camera.view[3][2]);
    auto it = surfaces_.find(key);
    if (it == surfaces_.end()) {
        antumbra::reference::Settings s;
        s.threads = 2;
        s.progress = false;
        it = surfaces_.emplace(key, tracer_->surfaces(antumbra::host::to_reference(camera), s)).first;
    }
    return it->second;
}

std::vector<uint8_t> AoWorld::halo_mask(const Camera& camera, double radius) {
    antumbra::reference::HaloSettings halo;
    halo.separation = radius;
    return antumbra::reference::halo_pixels(surfaces(camera), antumbra::host::to_reference(camera), halo);
}

HaloExcess halo_excess(AoWorld& with, AoWorld& without, const Camera& camera, const Params& params, double radius) {
    const std::vector<uint8_t> band = with.halo_mask(camera, radius);
    const auto& reference_with = with.reference(camera, radius);
    const auto& reference_without = without.reference(camera, radius);
    const AoFrame a = with.render(camera, params), b = without.render(camera, params);
    HaloExcess out;
    double sum_with = 0.0, sum_without = 0.0;
    for (size_t i = 0; i < band.size(); ++i) {
        // Only pixels that see the same plane in both scenes: the figure's own pixels
        // have nothing to compare with.
        if (!band[i] || !a.covered(i) || a.instance[i] != b.instance[i]) continue;
        sum_with += std::fabs(double(a.ao[i]) - reference_with.value[i]);
        sum_without += std::fabs(double(b.ao[i]) - reference_without.value[i]);
        ++out.pixels;
    }
    if (out.pixels == 0) return out;
    out.with_figure = sum_with / double(out.pixels);
    out.without_figure = sum_without / double(out.pixels);
    out.excess = out.with_figure - out.without_figure;
    return out;
}

Camera look_camera(const glm::dvec3& eye, const glm::dvec3& target, int width, int height, double fovy,
                   double near_plane, double far_plane) {
    Camera c;
    c.width = width;
    c.height = height;
    c.view = antumbra::host::look_at(eye, target);
    c.projection = antumbra::host::perspective(fovy, double(width) / height, near_plane, far_plane);
    return c;
}

void save(const std::string& name, const AoFrame& frame) {
    const char* dir = std::getenv("ANTUMBRA_TEST_OUT");
    if (!dir || !*dir) return;
    std::filesystem::create_directories(dir);
    antumbra::host::write_png_gray(std::string(dir) + "/" + name + ".png", frame.width, frame.height, frame.ao);
}

}  // namespace ssaotest
