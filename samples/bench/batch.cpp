#include "batch.hpp"

#include "host/camera.hpp"
#include "host/gbuffer.hpp"

#include "measure.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

using namespace antumbra::host;

namespace bench {

namespace {

constexpr int kLights = 8;

// A plane with a ring of spheres, and 8 lights of `type` (spot or point) on a circle above,
// each over its own sphere: spots aimed at it with a range of 8, point lights with a
// range of 3.6 (each lights a disc of the ground around its sphere, overlapping its
// neighbours').
Scene eight_lights_scene(antumbra_light_type type) {
    Scene s;
    s.name = type == ANTUMBRA_LIGHT_POINT ? "eight_points" : "eight_spots";
    s.add_instance(s.add_mesh(make_plane(5.0, 4)), glm::dmat4(1.0), glm::vec3(0.8f), "ground");
    const uint32_t sphere = s.add_mesh(make_sphere_with_triangles(0.3, 4000));
    for (int i = 0; i < kLights; ++i) {
        const double a = 6.2831853 * i / kLights;
        const glm::dvec3 centre(2.2 * std::cos(a), 0.6, 2.2 * std::sin(a));
        s.add_instance(sphere, glm::translate(glm::dmat4(1.0), centre), glm::vec3(0.7f), "sphere");
        antumbra_light_desc l{};
        l.struct_size = sizeof l;
        l.type = type;
        const glm::dvec3 p = centre * 1.2 + glm::dvec3(0.0, 2.4, 0.0);
        const glm::dvec3 target(centre.x, 0.0, centre.z);
        const glm::dvec3 d = glm::normalize(target - p);
        for (int k = 0; k < 3; ++k) {
            l.position[k] = p[k];
            l.direction[k] = d[k];
        }
        l.spot_angle = 0.55;
        l.range = type == ANTUMBRA_LIGHT_POINT ? 3.6 : 8.0;
        s.lights.push_back(l);
    }
    return s;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

void check(antumbra_status st, antumbra_context* ctx, const char* what) {
    if (st != ANTUMBRA_OK)
        throw std::runtime_error(std::string(what) + ": " + antumbra_get_error_message(ctx));
}

// One light type's scene: none, then every map technique handling the type.
void run_batch_of(antumbra_light_type type, const Options& o, Library& lib, const EglContext& egl,
                  nlohmann::json& records) {
    const char* const type_name = type == ANTUMBRA_LIGHT_POINT ? "point" : "spot";
    const GladGLContext& gl = egl.gl();
    Scene scene = eight_lights_scene(type);
    RegisteredScene registered(lib.get(), scene);
    SceneRenderer renderer(gl, scene);
    GBuffer gbuffer(gl, o.width, o.height);
    const Camera camera = orbit_camera(scene.bounds(), 0.6, 0.7, o.width, o.height);
    antumbra_frame_desc frame = gbuffer.frame(camera);
    std::vector<antumbra_light> lights = registered.lights();

    GLuint masks = 0;
    gl.CreateTextures(GL_TEXTURE_2D_ARRAY, 1, &masks);
    gl.TextureStorage3D(masks, 1, GL_R8, o.width, o.height, kLights);
    std::vector<GLuint> views(kLights);  // single calls write the same layers, as 2D views
    gl.GenTextures(kLights, views.data());
    for (int i = 0; i < kLights; ++i) gl.TextureView(views[i], GL_TEXTURE_2D, masks, GL_R8, 0, 1, GLuint(i), 1);

    // One frame: the G-buffer, then the shadow work, finished; timed by the wall clock or,
    // with --timing cpu, by this process's CPU time (llvmpipe's threads included), which
    // other processes on a shared machine disturb less.
    auto time_frame = [&](const std::function<void()>& shadows) {
        gl.Finish();
        const auto t0 = std::chrono::steady_clock::now();
        const double c0 = process_cpu_ms();
        renderer.draw_gbuffer(gbuffer, camera);
        shadows();
        gl.Finish();
        const double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        return o.cpu_timing ? process_cpu_ms() - c0 : wall;
    };
    // The configurations of one technique take turns frame by frame, so a change of the
    // machine's load during the run falls on all of them alike; each keeps its own instance
    // (and cache). Returns each one's median.
    auto time_interleaved = [&](const std::vector<std::function<void()>>& configs) {
        std::vector<std::vector<double>> ms(configs.size());
        for (int f = 0; f < o.warmup + o.frames; ++f)
            for (size_t c = 0; c < configs.size(); ++c) {
                const double t = time_frame(configs[c]);
                if (f >= o.warmup) ms[c].push_back(t);
            }
        std::vector<double> medians;
        for (auto& m : ms) medians.push_back(median(m));
        return medians;
    };
    // Where a configuration's time goes, from the technique's own statistics (timer queries,
    // which the library flushes as llvmpipe needs): its map passes, its resolve passes, and
    // the rest of the calls' wall-clock time (validation, state guards, fitting, culling,
    // binding: the per-call setup). Collected in frames of their own, since the queries'
    // flushes change how the work overlaps.
    struct Parts {
        double maps = 0, resolve = 0, calls = 0;
        double draws = 0, passes = 0;  // draw calls and passes issued
    };
    auto add_parts = [](const antumbra_stats& st, Parts& parts) {
        for (uint32_t k = 0; k < st.pass_count && k < ANTUMBRA_MAX_PASSES; ++k)
            (std::string(st.passes[k].name) == "resolve" ? parts.resolve : parts.maps) += st.passes[k].gpu_ms;
        parts.draws += st.draw_calls;
        parts.passes += st.pass_count;
    };
    auto stats_for = [](Parts* parts) {
        antumbra_stats st{};
        st.struct_size = sizeof st;
        st.flags = ANTUMBRA_STATS_GPU_TIME;
        return parts ? st : antumbra_stats{};
    };
    auto singles = [&](antumbra_technique* t, Parts* parts = nullptr) {
        const auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < kLights; ++i) {
            antumbra_frame_desc one = frame;
            one.output_texture = views[i];
            antumbra_stats st = stats_for(parts);
            check(antumbra_technique_render(t, registered.get(), lights[i], &one, parts ? &st : nullptr), lib.get(),
                  "render");
            if (parts) add_parts(st, *parts);
        }
        if (parts) {
            gl.Finish();
            parts->calls += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        }
    };
    auto batch = [&](antumbra_technique* t, Parts* parts = nullptr) {
        const auto t0 = std::chrono::steady_clock::now();
        antumbra_frame_desc none_out = frame;
        none_out.output_texture = 0;
        antumbra_light_outputs out{};
        out.struct_size = sizeof out;
        out.kind = ANTUMBRA_LIGHT_OUTPUTS_TEXTURE_ARRAY;
        out.array_texture = masks;
        antumbra_stats st = stats_for(parts);
        check(antumbra_technique_render_lights(t, registered.get(), lights.data(), kLights, &none_out, &out,
                                               parts ? &st : nullptr, nullptr),
              lib.get(), "render_lights");
        if (parts) {
            add_parts(st, *parts);
            gl.Finish();
            parts->calls += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        }
    };

    std::printf("batch: %d %s lights, %dx%d, median of %d frames (%s time), %s\n", kLights, type_name, o.width,
                o.height, o.frames, o.cpu_timing ? "process CPU" : "wall-clock", egl.renderer().c_str());
    antumbra_technique* none = nullptr;
    check(antumbra_technique_create(lib.get(), lib.plugin("none"), &none), lib.get(), "create none");
    const double none_ms = time_interleaved({[&] { batch(none); }})[0];
    std::printf("  %-10s %-32s %9s %9s\n", "technique", "configuration", "ms", "x none");
    std::printf("  %-10s %-32s %9.2f %9.2f\n", "none", "batch of 8", none_ms, 1.0);
    records.push_back({{"technique", "none"}, {"configuration", "batch"}, {"lights", kLights},
                       {"light_type", type_name}, {"frame_ms", none_ms}, {"ratio_to_none", 1.0}});

    for (antumbra_plugin* p : lib.plugins()) {
        antumbra_technique_info info{};
        info.struct_size = sizeof info;
        antumbra_plugin_get_info(p, &info);
        if (!(info.light_types & ANTUMBRA_LIGHT_BIT(type)) || std::string(info.name) == "none") continue;
        if (!o.techniques.empty() && std::find(o.techniques.begin(), o.techniques.end(), info.name) == o.techniques.end())
            continue;
        if (info.flags & ANTUMBRA_TECHNIQUE_NEEDS_STENCIL) continue;  // counting techniques: not map techniques
        // Each configuration keeps its own instance (and cache) and takes its turn frame by
        // frame; none takes its turn too, so the ratios divide medians of the same stretch.
        struct Config {
            const char* what;
            antumbra_technique* t;
            bool batched;
            bool remade;  // every map re-made each frame (all lights invalidated: all moved)
        };
        std::vector<Config> configs;
        auto add = [&](const char* what, bool batched, bool remade) -> antumbra_technique* {
            antumbra_technique* t = nullptr;
            check(antumbra_technique_create(lib.get(), p, &t), lib.get(), "create");
            configs.push_back({what, t, batched, remade});
            return t;
        };
        add("8 single renders", false, false);
        add("one batch call", true, false);
        add("8 singles, maps re-made", false, true);
        add("one batch, maps re-made", true, true);
        check(antumbra_technique_set_cache_budget(add("8 singles, 1-byte budget", false, false), 1), lib.get(),
              "budget");
        // A technique that can bound its resolve to each light's reach is also timed without
        // that bound, so what the bound saves shows in the same run.
        uint32_t reach_bound = 0;
        if (antumbra_plugin_find_param(p, "reach_bound", &reach_bound) == ANTUMBRA_OK)
            check(antumbra_technique_set_param(add("8 singles, reach_bound 0", false, false), reach_bound, 0.0),
                  lib.get(), "reach_bound");
        // Likewise maps re-made with every caster drawn, for a technique that culls them.
        uint32_t caster_culling = 0;
        if (antumbra_plugin_find_param(p, "caster_culling", &caster_culling) == ANTUMBRA_OK)
            check(antumbra_technique_set_param(add("8 singles, re-made, casters all", false, true), caster_culling,
                                               0.0),
                  lib.get(), "caster_culling");
        // And the batch without its tiled light culling (the light list drawn over the union
        // of the lights' rectangles), cached and re-made, for a technique that tiles.
        uint32_t tile_culling = 0;
        std::vector<size_t> part_configs = {0, 1, 2, 3};  // whose parts are measured
        if (antumbra_plugin_find_param(p, "tile_culling", &tile_culling) == ANTUMBRA_OK) {
            for (bool remade : {false, true}) {
                part_configs.push_back(configs.size());
                check(antumbra_technique_set_param(
                          add(remade ? "one batch, re-made, tile_culling 0" : "one batch, tile_culling 0", true, remade),
                          tile_culling, 0.0),
                      lib.get(), "tile_culling");
            }
        }
        auto run = [&](const Config& c, Parts* parts) {
            if (c.remade)
                check(antumbra_technique_invalidate(c.t, registered.get(), antumbra_light{}), lib.get(), "invalidate");
            if (c.batched) batch(c.t, parts);
            else singles(c.t, parts);
        };
        std::vector<std::function<void()>> runs = {[&] { batch(none); }};
        for (const Config& c : configs) runs.push_back([&, c] { run(c, nullptr); });
        const std::vector<double> m = time_interleaved(runs);
        // The parts of the four main configurations (and the untiled batches): medians over
        // `frames` frames each.
        std::vector<Parts> parts(part_configs.size());
        for (size_t c = 0; c < parts.size(); ++c) {
            std::vector<Parts> frames(size_t(std::max(o.frames, 1)));
            for (Parts& f : frames) run(configs[part_configs[c]], &f);
            auto median_of = [&](double Parts::*field) {
                std::vector<double> v;
                for (const Parts& f : frames) v.push_back(f.*field);
                return median(v);
            };
            parts[c] = {median_of(&Parts::maps), median_of(&Parts::resolve), median_of(&Parts::calls),
                        median_of(&Parts::draws), median_of(&Parts::passes)};
        }
        // What clearing 8 maps of this technique's resolution costs alone (part of the maps),
        // as the layered pass clears them: one framebuffer clear over every layer.
        double clear_ms = 0.0, clear_layers_ms = 0.0;
        const int map_layers = type == ANTUMBRA_LIGHT_POINT ? 6 * kLights : kLights;  // a cube: 6 faces
        uint32_t resolution_id = 0;
        double resolution = 0.0;
        if (antumbra_plugin_find_param(p, "resolution", &resolution_id) == ANTUMBRA_OK &&
            antumbra_technique_get_param(configs[0].t, resolution_id, &resolution) == ANTUMBRA_OK && resolution > 0) {
            GLuint depth = 0;
            gl.CreateTextures(GL_TEXTURE_2D_ARRAY, 1, &depth);
            gl.TextureStorage3D(depth, 1, GL_DEPTH_COMPONENT32F, GLsizei(resolution), GLsizei(resolution), map_layers);
            GLuint fbo = 0;
            gl.CreateFramebuffers(1, &fbo);
            gl.NamedFramebufferTexture(fbo, GL_DEPTH_ATTACHMENT, depth, 0);
            gl.NamedFramebufferDrawBuffer(fbo, GL_NONE);
            const float far_depth = 0.0f;
            auto time_clear = [&](const std::function<void()>& clear) {
                std::vector<double> v;
                for (int f = 0; f < o.warmup + o.frames; ++f) {
                    gl.Finish();
                    const auto t0 = std::chrono::steady_clock::now();
                    clear();
                    gl.Finish();
                    if (f >= o.warmup)
                        v.push_back(
                            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
                }
                return median(v);
            };
            clear_ms = time_clear([&] { gl.ClearNamedFramebufferfv(fbo, GL_DEPTH, 0, &far_depth); });
            // And layer by layer, each attached alone (as a 2D map's framebuffer is).
            clear_layers_ms = time_clear([&] {
                for (int i = 0; i < map_layers; ++i) {
                    gl.NamedFramebufferTextureLayer(fbo, GL_DEPTH_ATTACHMENT, depth, 0, i);
                    gl.ClearNamedFramebufferfv(fbo, GL_DEPTH, 0, &far_depth);
                }
                gl.NamedFramebufferTexture(fbo, GL_DEPTH_ATTACHMENT, depth, 0);
            });
            gl.DeleteFramebuffers(1, &fbo);
            gl.DeleteTextures(1, &depth);
        }
        const double none_here = m[0];
        auto ms_of = [&](const std::string& what) {
            for (size_t i = 0; i < configs.size(); ++i)
                if (what == configs[i].what) return m[i + 1];
            return 0.0;
        };
        for (const Config& c : configs) antumbra_technique_destroy(c.t);
        std::printf("  %-10s %-32s %9.2f %9.2f\n", "none", "batch of 8 (interleaved)", none_here, 1.0);
        for (size_t i = 0; i < configs.size(); ++i) {
            const double ms = m[i + 1];
            std::printf("  %-10s %-32s %9.2f %9.2f\n", info.name, configs[i].what, ms, ms / none_here);
            records.push_back({{"technique", info.name}, {"configuration", configs[i].what}, {"lights", kLights},
                               {"light_type", type_name}, {"frame_ms", ms}, {"ratio_to_none", ms / none_here}, {"none_ms", none_here}});
        }
        const double single_ms = ms_of("8 single renders"), remade_ms = ms_of("8 singles, maps re-made");
        std::printf("  %-10s batch / singles = %.3f (maps cached), %.3f (maps re-made); cached / re-made = %.3f\n",
                    info.name, ms_of("one batch call") / single_ms, ms_of("one batch, maps re-made") / remade_ms,
                    single_ms / remade_ms);
        if (ms_of("one batch, tile_culling 0") > 0.0)
            std::printf("  %-10s batch tiled / untiled = %.3f (maps cached), %.3f (maps re-made)\n", info.name,
                        ms_of("one batch call") / ms_of("one batch, tile_culling 0"),
                        ms_of("one batch, maps re-made") / ms_of("one batch, re-made, tile_culling 0"));
        if (ms_of("8 singles, reach_bound 0") > 0.0)
            std::printf("  %-10s singles bounded / whole viewport = %.3f\n", info.name,
                        single_ms / ms_of("8 singles, reach_bound 0"));
        // How much of the screen each light's cone lights: a pixel outside it pays for no
        // lookup only where the shader can skip it. Read from the last masks: the resolve
        // writes 0 on a surface outside the cone and range, 1 on the background, so a pixel
        // that is 1 in every layer is background.
        {
            const size_t pixels = size_t(o.width) * size_t(o.height);
            std::vector<float> all(pixels * kLights);
            gl.GetTextureImage(masks, 0, GL_RED, GL_FLOAT, GLsizei(all.size() * sizeof(float)), all.data());
            size_t background = 0;
            for (size_t px = 0; px < pixels; ++px) {
                bool one = true;
                for (int l = 0; l < kLights && one; ++l) one = all[size_t(l) * pixels + px] == 1.0f;
                background += one;
            }
            double lit = 0.0;
            for (int l = 0; l < kLights; ++l) {
                size_t n = 0;
                for (size_t px = 0; px < pixels; ++px) n += all[size_t(l) * pixels + px] > 0.0f;
                lit += double(n - std::min(n, background)) / double(pixels) / kLights;
            }
            std::printf("  %-10s surface lit within a light's reach, mean of the %d lights: %.1f %% of the screen "
                        "(background %.1f %%)\n",
                        info.name, kLights, 100.0 * lit, 100.0 * double(background) / double(pixels));
        }
        std::printf("  %-10s where the time goes (wall-clock ms, median of %d frames with timer queries):\n", info.name,
                    o.frames);
        std::printf("  %-10s %-34s %9s %9s %9s %9s %7s %7s\n", "", "configuration", "maps", "resolve", "setup", "calls",
                    "passes", "draws");
        for (size_t c = 0; c < parts.size(); ++c) {
            const Parts& q = parts[c];
            const double setup = q.calls - q.maps - q.resolve;
            const char* what = configs[part_configs[c]].what;
            std::printf("  %-10s %-34s %9.2f %9.2f %9.2f %9.2f %7.0f %7.0f\n", "", what, q.maps, q.resolve, setup,
                        q.calls, q.passes, q.draws);
            records.push_back({{"technique", info.name}, {"configuration", what}, {"lights", kLights},
                               {"light_type", type_name}, {"parts_ms", {{"maps", q.maps}, {"resolve", q.resolve}, {"setup", setup},
                                             {"calls", q.calls}}},
                               {"passes", q.passes}, {"draw_calls", q.draws}});
        }
        if (clear_ms > 0.0)
            std::printf("  %-10s clearing %d %s of %d^2 alone: %.2f ms (layered framebuffer), %.2f ms (layer by layer)\n",
                        "", kLights, type == ANTUMBRA_LIGHT_POINT ? "cube maps (6 faces each)" : "maps",
                        int(resolution), clear_ms, clear_layers_ms);
        if (ms_of("8 singles, re-made, casters all") > 0.0)
            std::printf("  %-10s re-made maps, casters culled / all drawn = %.3f\n", info.name,
                        remade_ms / ms_of("8 singles, re-made, casters all"));
    }
    antumbra_technique_destroy(none);
    gl.DeleteTextures(kLights, views.data());
    gl.DeleteTextures(1, &masks);
}

}  // namespace

int run_batch(const Options& o, Library& lib, const EglContext& egl) {
    nlohmann::json records = nlohmann::json::array();
    for (antumbra_light_type type : {ANTUMBRA_LIGHT_SPOT, ANTUMBRA_LIGHT_POINT}) {
        if (o.batch_light_type != 0 && o.batch_light_type != type) continue;
        run_batch_of(type, o, lib, egl, records);
    }
    std::filesystem::create_directories(o.report);
    std::ofstream(std::filesystem::path(o.report) / "batch.json") << records.dump(2) << "\n";
    return 0;
}

}  // namespace bench
