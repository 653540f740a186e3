// volumes-cost: what the volumes variants cost relative to `none`, measured the way the
// benchmark measures a frame (G-buffer, light update, technique, shading; glFinish and the
// wall clock), but with every configuration interleaved round by round so that the load
// of a shared machine falls on all of them alike. Per configuration: the median over
// rounds of each round's median frame, its ratio to `none` in the same round, the median
// technique-only time (glFinish before and after antumbra_technique_render), and, from one
// extra frame with statistics (its passes and draws include the volume_fill pass that only
// statistics run), the fragments rasterized by the volumes, the fragments that changed the
// count, passes, draw calls, GPU memory and GPU time per pass. Writes Markdown to stdout.
//
//   volumes-cost [--scene FILE.glb]... [--light point|directional|spot] [--resolution WxH]
//                [--rounds N] [--frames N] [--views N]
#include "host/antumbra_bridge.hpp"
#include "host/camera.hpp"
#include "host/egl_context.hpp"
#include "host/gbuffer.hpp"
#include "host/gltf_loader.hpp"
#include "host/shading.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

using namespace antumbra::host;

namespace {

struct Options {
    std::vector<std::string> scenes;
    std::string light = "point";
    int width = 640, height = 360, rounds = 5, frames = 5, views = 2;
};

struct Configuration {
    std::string label;
    antumbra_plugin* plugin;
    int construction = -1, counting = -1;  // -1: not a volumes configuration
};

double now_ms() {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

int usage() {
    std::fprintf(stderr, "usage: volumes-cost [--scene FILE.glb]... [--light point|directional|spot] "
                         "[--resolution WxH] [--rounds N] [--frames N] [--views N]\n");
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (i + 1 >= argc) return usage();
        const std::string v = argv[++i];
        if (a == "--scene") o.scenes.push_back(v);
        else if (a == "--light") o.light = v;
        else if (a == "--resolution" && std::sscanf(v.c_str(), "%dx%d", &o.width, &o.height) == 2) {}
        else if (a == "--rounds") o.rounds = std::max(1, std::atoi(v.c_str()));
        else if (a == "--frames") o.frames = std::max(1, std::atoi(v.c_str()));
        else if (a == "--views") o.views = std::clamp(std::atoi(v.c_str()), 1, 4);
        else return usage();
    }
    if (o.scenes.empty()) return usage();
    try {
        EglContext egl(false);
        const GladGLContext& gl = egl.gl();
        Library lib;
        lib.scan_plugins();
        std::vector<Configuration> configs = {{"none", lib.plugin("none")}};
        const char* constructions[] = {"per_triangle", "silhouette"};
        const char* countings[] = {"z_pass", "z_fail", "automatic"};
        for (int c = 0; c < 2; ++c)
            for (int k = 0; k < 3; ++k)
                configs.push_back({std::string(constructions[c]) + " " + countings[k], lib.plugin("volumes"), c, k});
        uint32_t construction_id = 0, counting_id = 0;
        check(antumbra_plugin_find_param(lib.plugin("volumes"), "construction", &construction_id), lib.get(), "param");
        check(antumbra_plugin_find_param(lib.plugin("volumes"), "counting", &counting_id), lib.get(), "param");

        std::printf("renderer: %s, %dx%d, %d rounds x %d frames, light %s\n\n", egl.renderer().c_str(), o.width,
                    o.height, o.rounds, o.frames, o.light.c_str());
        std::printf("| scene | view | configuration | frame ms | x none | technique ms | volume fragments | "
                    "count changes | passes | draws | GPU memory | GPU ms by pass |\n"
                    "|---|---|---|---|---|---|---|---|---|---|---|---|\n");
        for (const std::string& file : o.scenes) {
            Scene scene;
            load_gltf(file, scene);
            const Bounds b = scene.bounds();
            scene.lights = {o.light == "directional" ? directional_light_for(b)
                            : o.light == "spot"      ? spot_light_for(b)
                                                     : point_light_for(b)};
            RegisteredScene registered(lib.get(), scene);
            SceneRenderer renderer(gl, scene);
            GBuffer gbuffer(gl, o.width, o.height);
            Shader shader(gl);
            std::vector<Camera> views = standard_views(b, o.width, o.height);
            views.resize(size_t(o.views));
            const antumbra_light light = registered.lights()[0];
            for (const Camera& view : views) {
                std::vector<antumbra_technique*> techniques;
                for (const Configuration& c : configs) {
                    antumbra_technique* t = nullptr;
                    check(antumbra_technique_create(lib.get(), c.plugin, &t), lib.get(), "create");
                    if (c.construction >= 0) {
                        check(antumbra_technique_set_param(t, construction_id, c.construction), lib.get(), "set");
                        check(antumbra_technique_set_param(t, counting_id, c.counting), lib.get(), "set");
                    }
                    techniques.push_back(t);
                }
                // One frame as the benchmark draws it; returns (frame ms, technique ms).
                auto frame = [&](antumbra_technique* t, antumbra_stats* stats) {
                    gl.Finish();
                    const double t0 = now_ms();
                    renderer.draw_gbuffer(gbuffer, view);
                    check(antumbra_light_update(registered.get(), light, &scene.lights[0]), lib.get(), "light");
                    antumbra_frame_desc f = gbuffer.frame(view);
                    gl.Finish();
                    const double t1 = now_ms();
                    check(antumbra_technique_render(t, registered.get(), light, &f, stats), lib.get(), "render");
                    gl.Finish();
                    const double t2 = now_ms();
                    shader.shade(gbuffer, view, scene.lights[0], gbuffer.visibility());
                    gl.Finish();
                    return std::make_pair(now_ms() - t0, t2 - t1);
                };
                std::vector<std::vector<double>> frame_medians(configs.size()), technique_medians(configs.size()),
                    ratios(configs.size());
                for (int round = 0; round < o.rounds; ++round) {
                    std::vector<double> this_round(configs.size());
                    for (size_t c = 0; c < configs.size(); ++c) {
                        frame(techniques[c], nullptr);  // warm-up
                        std::vector<double> fr, te;
                        for (int n = 0; n < o.frames; ++n) {
                            const auto [f_ms, t_ms] = frame(techniques[c], nullptr);
                            fr.push_back(f_ms);
                            te.push_back(t_ms);
                        }
                        this_round[c] = median(fr);
                        frame_medians[c].push_back(this_round[c]);
                        technique_medians[c].push_back(median(te));
                    }
                    for (size_t c = 0; c < configs.size(); ++c) ratios[c].push_back(this_round[c] / this_round[0]);
                }
                for (size_t c = 0; c < configs.size(); ++c) {
                    antumbra_stats s{};
                    s.struct_size = sizeof s;
                    s.flags = ANTUMBRA_STATS_SAMPLES | ANTUMBRA_STATS_GPU_TIME;
                    frame(techniques[c], &s);
                    uint64_t fill = 0, changes = 0;
                    std::string by_pass;
                    for (uint32_t p = 0; p < std::min<uint32_t>(s.pass_count, ANTUMBRA_MAX_PASSES); ++p) {
                        if (!std::strcmp(s.passes[p].name, "volume_fill")) fill = s.passes[p].samples_passed;
                        if (!std::strcmp(s.passes[p].name, "volumes")) changes = s.passes[p].samples_passed;
                        char part[64];
                        std::snprintf(part, sizeof part, "%s%s %.1f", by_pass.empty() ? "" : ", ", s.passes[p].name,
                                      s.passes[p].gpu_ms);
                        by_pass += part;
                    }
                    std::printf("| %s | %s | %s | %.2f | %.2f | %.2f | %llu | %llu | %u | %u | %.1f MB | %s |\n",
                                scene.name.empty() ? file.c_str() : scene.name.c_str(), view.name.c_str(),
                                configs[c].label.c_str(), median(frame_medians[c]), median(ratios[c]),
                                median(technique_medians[c]), static_cast<unsigned long long>(fill),
                                static_cast<unsigned long long>(changes), s.pass_count, s.draw_calls,
                                double(s.gpu_memory_bytes) / (1024.0 * 1024.0), by_pass.c_str());
                    std::fflush(stdout);
                }
                for (antumbra_technique* t : techniques) antumbra_technique_destroy(t);
            }
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "volumes-cost: %s\n", e.what());
        return 1;
    }
    return 0;
}
