#include "scaling.hpp"

#include "measure.hpp"
#include "progress.hpp"

#include "host/gbuffer.hpp"
#include "host/shading.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

using namespace antumbra::host;

namespace bench {

namespace {

struct Point {
    std::string axis;       // "triangles", "lights", "resolution"
    double x;               // the amount of work
    std::string technique;
    double frame_ms;
    double ratio_to_none;
};

// A plane with a sphere over it and `light_count` lights of `type` (point or spot) on a
// circle above, aimed at the sphere.
Scene sphere_scene(size_t triangles, int light_count, antumbra_light_type type) {
    Scene s;
    s.name = "sphere_" + std::to_string(triangles);
    s.add_instance(s.add_mesh(make_plane(3.0, 4)), glm::dmat4(1.0), glm::vec3(0.8f), "ground");
    s.add_instance(s.add_mesh(make_sphere_with_triangles(0.8, triangles)),
                   glm::translate(glm::dmat4(1.0), glm::dvec3(0, 1.0, 0)), glm::vec3(0.7f), "sphere");
    const Bounds b = s.bounds();
    for (int i = 0; i < light_count; ++i) {
        antumbra_light_desc l = type == ANTUMBRA_LIGHT_SPOT ? spot_light_for(b) : point_light_for(b);
        const double a = 6.2831853 * i / std::max(light_count, 1);
        l.position[0] = b.center().x + 1.8 * std::cos(a);
        l.position[2] = b.center().z + 1.8 * std::sin(a);
        l.position[1] = 2.6;
        if (type == ANTUMBRA_LIGHT_SPOT) {
            const glm::dvec3 d = glm::normalize(glm::dvec3(0, 1.0, 0) - glm::dvec3(l.position[0], l.position[1], l.position[2]));
            l.direction[0] = d.x;
            l.direction[1] = d.y;
            l.direction[2] = d.z;
            l.spot_angle = 0.9;
        }
        s.lights.push_back(l);
    }
    return s;
}

// The techniques to scale, each with the light type it is measured under: a point light
// where it handles one, else a spot light (a shadow map of a directional light would be
// refitted to the view and hide the growth of the scene).
struct Scaled {
    antumbra_plugin* plugin;
    antumbra_light_type light;
};
std::vector<Scaled> techniques_to_scale(const Library& lib, const Options& o) {
    std::vector<Scaled> out;
    for (antumbra_plugin* p : lib.plugins()) {
        antumbra_technique_info info{};
        info.struct_size = sizeof info;
        antumbra_plugin_get_info(p, &info);
        const std::string name = info.name;
        if (!o.techniques.empty() && name != "none" &&
            std::find(o.techniques.begin(), o.techniques.end(), name) == o.techniques.end())
            continue;
        if (info.light_types & ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_POINT)) out.push_back({p, ANTUMBRA_LIGHT_POINT});
        else if (info.light_types & ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_SPOT)) out.push_back({p, ANTUMBRA_LIGHT_SPOT});
    }
    return out;
}

std::string name_of(antumbra_plugin* p) {
    antumbra_technique_info info{};
    info.struct_size = sizeof info;
    antumbra_plugin_get_info(p, &info);
    return info.name;
}

// Frame time of `plugin` at its defaults on `scene` (every light rendered each frame).
double frame_ms(Library& lib, const EglContext& egl, const Scene& scene, antumbra_plugin* plugin, int w, int h,
                const Options& o) {
    const GladGLContext& gl = egl.gl();
    RegisteredScene registered(lib.get(), scene);
    SceneRenderer renderer(gl, scene);
    GBuffer gbuffer(gl, w, h);
    Shader shader(gl);
    const Camera camera = standard_views(scene.bounds(), w, h).front();
    antumbra_technique* tech = nullptr;
    check(antumbra_technique_create(lib.get(), plugin, &tech), lib.get(), "antumbra_technique_create");
    std::vector<double> wall, gpu;
    GpuClock gpu_clock(gl);
    for (int i = 0; i < o.warmup + o.frames; ++i) {
        gl.Finish();
        const auto t0 = std::chrono::steady_clock::now();
        gpu_clock.start();
        renderer.draw_gbuffer(gbuffer, camera);
        antumbra_frame_desc f = gbuffer.frame(camera);
        for (size_t l = 0; l < registered.lights().size(); ++l) {
            antumbra_light_update(registered.get(), registered.lights()[l], &scene.lights[l]);
            check(antumbra_technique_render(tech, registered.get(), registered.lights()[l], &f, nullptr), lib.get(),
                  "render");
            shader.shade(gbuffer, camera, scene.lights[l], gbuffer.visibility());
        }
        gpu_clock.stop();
        gl.Finish();
        if (i < o.warmup) continue;
        wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        gpu.push_back(gpu_clock.elapsed_ms());
    }
    antumbra_technique_destroy(tech);
    return summary(o.gpu_timing ? gpu : wall).median_ms;
}

}  // namespace

int run_scaling(const Options& o, Library& lib, const EglContext& egl) {
    const std::vector<size_t> triangles = o.quick ? std::vector<size_t>{1000, 16000}
                                                  : std::vector<size_t>{1000, 4000, 16000, 64000, 256000, 1000000};
    const std::vector<int> light_counts = o.quick ? std::vector<int>{1, 2} : std::vector<int>{1, 2, 4, 8};
    const std::vector<std::pair<int, int>> sizes =
        o.quick ? std::vector<std::pair<int, int>>{{160, 90}, {320, 180}}
                : std::vector<std::pair<int, int>>{{320, 180}, {640, 360}, {1280, 720}, {1920, 1080}};
    const std::vector<Scaled> techniques = techniques_to_scale(lib, o);
    antumbra_plugin* none = lib.plugin("none");
    std::vector<antumbra_light_type> light_types;
    for (const Scaled& t : techniques)
        if (std::find(light_types.begin(), light_types.end(), t.light) == light_types.end()) light_types.push_back(t.light);
    Progress progress((triangles.size() + light_counts.size() + sizes.size()) *
                      (techniques.size() + light_types.size()));
    std::vector<Point> points;
    // Each technique's ratio is taken against `none` with the same lights at the same point.
    auto sweep = [&](const std::string& axis, double x, size_t tris, int lights, int w, int h) {
        std::map<antumbra_light_type, double> none_ms;
        for (antumbra_light_type type : light_types) {
            progress.step(axis + " " + std::to_string(int64_t(x)) + " none");
            none_ms[type] = frame_ms(lib, egl, sphere_scene(tris, lights, type), none, w, h, o);
        }
        for (const Scaled& t : techniques) {
            const std::string name = name_of(t.plugin);
            if (name == "none") continue;
            progress.step(axis + " " + std::to_string(int64_t(x)) + " " + name);
            const double ms = frame_ms(lib, egl, sphere_scene(tris, lights, t.light), t.plugin, w, h, o);
            points.push_back({axis, x, name, ms, ms / none_ms[t.light]});
        }
        points.push_back({axis, x, "none", none_ms[ANTUMBRA_LIGHT_POINT], 1.0});
    };
    for (size_t t : triangles)
        sweep("triangles", double(sphere_scene(t, 1, ANTUMBRA_LIGHT_POINT).triangle_count()), t, 1, o.width, o.height);
    for (int n : light_counts) sweep("lights", n, 16000, n, o.width, o.height);
    for (auto [w, h] : sizes) sweep("resolution", double(w) * h, 16000, 1, w, h);

    nlohmann::json out;
    out["renderer"] = egl.renderer();
    out["device"] = egl.device();
    out["timing"] = o.gpu_timing ? "gpu" : "wall";
    out["warmup"] = o.warmup;
    out["frames"] = o.frames;
    out["points"] = nlohmann::json::array();
    std::printf("%-11s %12s %-12s %10s %8s\n", "axis", "amount", "technique", "frame ms", "x none");
    for (const Point& p : points) {
        out["points"].push_back(
            {{"axis", p.axis}, {"x", p.x}, {"technique", p.technique}, {"frame_ms", p.frame_ms},
             {"ratio_to_none", p.ratio_to_none}, {"renderer", out["renderer"]}});
        std::printf("%-11s %12.0f %-12s %10.2f %8.2f\n", p.axis.c_str(), p.x, p.technique.c_str(), p.frame_ms,
                    p.ratio_to_none);
    }
    std::filesystem::create_directories(o.report);
    const std::string path = o.report + "/scaling.json";
    std::ofstream(path) << out.dump(2) << "\n";
    std::printf("\nscaling: %s\n", path.c_str());
    if (!o.no_report) {
        const std::string cmd = std::string(ANTUMBRA_PYTHON) + " " + ANTUMBRA_REPORT_SCRIPT + " --scaling '" + path +
                                "' --out '" + o.report + "'";
        if (std::system(cmd.c_str()) != 0) return 1;
        std::printf("plot: %s/scaling.png\n", o.report.c_str());
    }
    return 0;
}

}  // namespace bench
