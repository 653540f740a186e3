// The many-light scenario (many_lights.hpp). Per frame of the path: the host's G-buffer
// alone (the unshadowed frame), then the naive plan (every light, the most accurate
// technique, nothing culled or reused) and the planned one, each timed as G-buffer plus
// every light's mask, by the clock --timing names (wall, or with `cpu` this process's CPU
// time, llvmpipe's threads included) between glFinish calls; then each plan's masks
// against the ray-traced reference of that frame. The last two frames hold everything
// still, so they show what a frame costs when nothing moved.
#include "many_lights.hpp"

#include "accuracy.hpp"
#include "measure.hpp"
#include "results.hpp"

#include "host/gbuffer.hpp"
#include "host/gltf_loader.hpp"
#include "host/image_io.hpp"
#include "host/reference_bridge.hpp"

#include <antumbra/planner.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

using namespace antumbra::host;

namespace bench {
namespace {

// A model from assets/models scaled to `size` (its largest extent), standing on y = 0.
void add_model(Scene& city, const std::string& file, const glm::dvec3& at, double size, double turn) {
    Scene m;
    load_gltf(std::string(ANTUMBRA_MODEL_DIR) + "/" + file, m);
    const Bounds b = m.bounds();
    const glm::dvec3 extent = b.max - b.min;
    const double scale = size / std::max({extent.x, extent.y, extent.z});
    const glm::dmat4 place = glm::translate(glm::dmat4(1.0), at) * glm::rotate(glm::dmat4(1.0), turn, {0, 1, 0}) *
                             glm::scale(glm::dmat4(1.0), glm::dvec3(scale)) *
                             glm::translate(glm::dmat4(1.0), -glm::dvec3(b.center().x, b.min.y, b.center().z));
    for (const Instance& inst : m.instances) {
        const uint32_t mesh = city.add_mesh(m.meshes[inst.mesh]);
        city.add_instance(mesh, place * inst.model, glm::vec3(0.75f), file);
    }
}

struct City {
    Scene scene;
    std::vector<size_t> moving;          // instances that drive along a street
    std::vector<glm::dmat4> moving_start;
};

// A 4 x 4 grid of blocks (boxes of different heights) on a 40 x 40 ground, models on the
// streets, lights along them.
City build_city() {
    City c;
    Scene& s = c.scene;
    s.name = "many_lights";
    const uint32_t ground = s.add_mesh(make_plane(20.0));
    s.add_instance(ground, glm::dmat4(1.0), glm::vec3(0.8f), "ground");
    const uint32_t block = s.add_mesh(make_box({1.0, 1.0, 1.0}));
    const double spots[4] = {-12.0, -4.0, 4.0, 12.0};
    int k = 0;
    for (double x : spots)
        for (double z : spots) {
            const double h = 1.0 + 0.7 * double((k * 7) % 4);
            ++k;
            s.add_instance(block,
                           glm::translate(glm::dmat4(1.0), {x, h, z}) * glm::scale(glm::dmat4(1.0), {2.0, h, 2.0}),
                           glm::vec3(0.7f), "block");
        }
    // Models on the streets (x or z = +-8, 0).
    add_model(s, "spot/spot.glb", {-8.0, 0.0, -2.0}, 1.6, 0.3);
    add_model(s, "simple/teapot.glb", {0.0, 0.0, 8.0}, 1.4, 1.0);
    add_model(s, "simple/suzanne.glb", {8.0, 0.0, 0.0}, 1.2, -0.5);
    add_model(s, "simple/torus.glb", {-2.0, 0.0, -8.0}, 1.2, 0.0);
    const size_t first_mover = s.instances.size();
    add_model(s, "spot/spot.glb", {0.0, 0.0, -4.0}, 1.4, 1.57);
    add_model(s, "simple/sphere.glb", {8.0, 0.0, 6.0}, 1.0, 0.0);
    add_model(s, "simple/cube.glb", {-8.0, 0.0, 8.0}, 1.0, 0.0);
    for (size_t i = first_mover; i < s.instances.size(); ++i) {
        c.moving.push_back(i);
        c.moving_start.push_back(s.instances[i].model);
    }
    // 16 point and 16 spot lights along the streets, short ranges as street lights have.
    const double street[3] = {-8.0, 0.0, 8.0};
    int n = 0;
    for (double a : street)
        for (double b : {-16.0, -13.0, -10.0, -7.0, -4.0, -1.0, 2.0, 5.0, 8.0, 11.0, 14.0}) {
            if (n >= 32) break;
            const glm::dvec3 p = (n % 2 == 0) ? glm::dvec3(a, 2.6, b) : glm::dvec3(b, 2.6, a);
            antumbra_light_desc d{};
            d.struct_size = sizeof d;
            if ((n / 2) % 2 == 0) {
                d.type = ANTUMBRA_LIGHT_POINT;
                d.range = 4.5;
            } else {
                d.type = ANTUMBRA_LIGHT_SPOT;
                d.direction[1] = -1.0;
                d.direction[0] = 0.2;
                d.spot_angle = 0.7;
                d.range = 6.0;
            }
            d.position[0] = p.x;
            d.position[1] = p.y;
            d.position[2] = p.z;
            s.lights.push_back(d);
            ++n;
        }
    antumbra_light_desc sun{};
    sun.struct_size = sizeof sun;
    sun.type = ANTUMBRA_LIGHT_DIRECTIONAL;
    sun.direction[0] = -0.4;
    sun.direction[1] = -1.0;
    sun.direction[2] = -0.25;
    s.lights.push_back(sun);
    // Two area lights: a small lamp whose penumbrae stay under a pixel from the path, and a
    // wide panel over the square.
    antumbra_light_desc lamp{};
    lamp.struct_size = sizeof lamp;
    lamp.type = ANTUMBRA_LIGHT_AREA_SPHERE;
    lamp.position[0] = 8.0;
    lamp.position[1] = 3.0;
    lamp.position[2] = -8.0;
    lamp.size[0] = 0.002;
    lamp.range = 6.0;
    s.lights.push_back(lamp);
    antumbra_light_desc panel{};
    panel.struct_size = sizeof panel;
    panel.type = ANTUMBRA_LIGHT_AREA_RECT;
    panel.position[1] = 5.0;
    panel.direction[1] = -1.0;
    panel.size[0] = 3.0;
    panel.size[1] = 2.0;
    panel.range = 12.0;
    s.lights.push_back(panel);
    return c;
}

// The fixed path: low over the city, looking ahead and down; the last two frames still.
Camera path_camera(int frame, int frames, int width, int height) {
    const int moving_frames = std::max(1, frames - 2);
    const double t = double(std::min(frame, moving_frames - 1)) / double(std::max(1, moving_frames - 1));
    const glm::dvec3 eye = glm::mix(glm::dvec3(-14.0, 7.0, 14.0), glm::dvec3(6.0, 6.0, -2.0), t);
    const glm::dvec3 target = eye + glm::dvec3(7.0, -5.0, -6.0);
    Camera c;
    c.name = "frame" + std::to_string(frame);
    c.width = width;
    c.height = height;
    c.view = look_at(eye, target);
    c.projection = perspective(0.9, double(width) / double(height), 0.1, 80.0);
    return c;
}

double now_ms() {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The clock the run's ratios use (--timing wall or cpu; the scenario has no GPU basis).
double clock_ms(const Options& o) { return o.cpu_timing ? process_cpu_ms() : now_ms(); }

struct PlanRun {
    const char* name = "";
    antumbra_planner* planner = nullptr;
    antumbra_plan_policy policy{};
    std::vector<GLuint> outputs;
};

void check_call(antumbra_status st, antumbra_context* ctx, const char* what) {
    if (st != ANTUMBRA_OK) throw std::runtime_error(std::string(what) + ": " + antumbra_get_error_message(ctx));
}

double quantile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    const double at = q * double(v.size() - 1);
    const size_t lo = size_t(at), hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (v[hi] - v[lo]) * (at - double(lo));
}

// The "nothing moves" target (a frame <= 1.05x the unshadowed one) measured so that its
// noise is stated: at the path's last, still frame, `pairs` planned frames (G-buffer, plan,
// execute) and as many unshadowed ones (the G-buffer alone), interleaved in ABBA order so
// that a drift of the machine's load falls on both alike. A 2-3 ms frame on a shared machine
// varies by tens of percent between repetitions, so one median of three says nothing about
// 5 %: the record holds each side's median and the per-pair ratios' median and 10th/90th
// percentiles, and the CPU time of the plan and execute calls alone.
Record still_check(const Options& o, Library& lib, const EglContext& egl, const GladGLContext& gl,
                   GpuClock& gpu_clock, SceneRenderer& renderer, GBuffer& gbuffer, RegisteredScene& registered,
                   PlanRun& run, const Camera& camera, const antumbra_frame_desc& frame, const Scene& scene,
                   const ErrorFigures& error) {
    std::vector<double> still, none, ratio, calls, wall, cpu, gpu;
    uint32_t passes = 0;
    auto timed = [&](bool planned) {
        gl.Finish();
        const double t0 = clock_ms(o), w0 = now_ms(), frame_c0 = process_cpu_ms();
        if (planned) gpu_clock.start();
        renderer.draw_gbuffer(gbuffer, camera);
        if (planned) {
            const double c0 = process_cpu_ms();
            check_call(antumbra_plan(run.planner, registered.get(), nullptr, 0, &frame, &run.policy), lib.get(),
                       "antumbra_plan");
            check_call(antumbra_plan_execute(run.planner, registered.get(), &frame, run.outputs.data(), 0), lib.get(),
                       "antumbra_plan_execute");
            calls.push_back(process_cpu_ms() - c0);
            gpu_clock.stop();
        }
        gl.Finish();
        if (planned) {
            wall.push_back(now_ms() - w0);
            cpu.push_back(process_cpu_ms() - frame_c0);
            gpu.push_back(gpu_clock.elapsed_ms());
        }
        return clock_ms(o) - t0;
    };
    for (int k = 0; k < o.still_pairs; ++k) {
        const bool planned_first = k % 2 == 0;
        double a = timed(planned_first), b = timed(!planned_first);
        if (!planned_first) std::swap(a, b);
        still.push_back(a);
        none.push_back(b);
        ratio.push_back(a / b);
        for (uint32_t i = 0; i < antumbra_plan_entry_count(run.planner); ++i) {
            antumbra_plan_entry e{};
            e.struct_size = sizeof e;
            check_call(antumbra_plan_get_entry(run.planner, i, &e), lib.get(), "antumbra_plan_get_entry");
            passes += e.pass_count;
        }
    }
    Record r;
    r.scene = scene.name;
    r.view = camera.name;
    r.light = "all";
    r.technique = run.name;
    r.label = "still_check";
    r.frame_median = quantile(still, 0.5);
    r.frame_min = *std::min_element(still.begin(), still.end());
    r.frame_max = *std::max_element(still.begin(), still.end());
    r.ratio_to_none = quantile(ratio, 0.5);
    r.wall_median = quantile(wall, 0.5);
    r.cpu_median = quantile(cpu, 0.5);
    r.gpu_median = quantile(gpu, 0.5);
    // The still frames write nothing: their outputs, and so their error, are the last frame's.
    r.error = error;
    r.renderer = egl.renderer();
    r.triangles = scene.triangle_count();
    r.width = o.width;
    r.height = o.height;
    r.passes = passes;
    r.extra_text.push_back({"plan", "still_check"});
    r.extra_numbers.push_back({"pairs", double(o.still_pairs)});
    r.extra_numbers.push_back({"none_ms", quantile(none, 0.5)});
    r.extra_numbers.push_back({"none_p10_ms", quantile(none, 0.1)});
    r.extra_numbers.push_back({"none_p90_ms", quantile(none, 0.9)});
    r.extra_numbers.push_back({"still_p10_ms", quantile(still, 0.1)});
    r.extra_numbers.push_back({"still_p90_ms", quantile(still, 0.9)});
    r.extra_numbers.push_back({"ratio_p10", quantile(ratio, 0.1)});
    r.extra_numbers.push_back({"ratio_p90", quantile(ratio, 0.9)});
    r.extra_numbers.push_back({"ratio_of_medians", quantile(still, 0.5) / quantile(none, 0.5)});
    r.extra_numbers.push_back({"plan_and_execute_cpu_ms", quantile(calls, 0.5)});
    std::printf("still check, %d pairs: planned %.3f ms (p10 %.3f, p90 %.3f), none %.3f ms (p10 %.3f, p90 %.3f); "
                "per-pair ratio median %.3f (p10 %.3f, p90 %.3f), ratio of medians %.3f; plan+execute %.4f ms CPU; "
                "passes %u\n",
                o.still_pairs, quantile(still, 0.5), quantile(still, 0.1), quantile(still, 0.9), quantile(none, 0.5),
                quantile(none, 0.1), quantile(none, 0.9), quantile(ratio, 0.5), quantile(ratio, 0.1),
                quantile(ratio, 0.9), quantile(still, 0.5) / quantile(none, 0.5), quantile(calls, 0.5), passes);
    return r;
}

}  // namespace

Scene many_lights_city() { return build_city().scene; }

int run_many_lights(const Options& o, Library& lib, const EglContext& egl) {
    const GladGLContext& gl = egl.gl();
    GpuClock gpu_clock(gl);
    City city = build_city();
    Scene& scene = city.scene;
    RegisteredScene registered(lib.get(), scene);
    SceneRenderer renderer(gl, scene);
    GBuffer gbuffer(gl, o.width, o.height);
    const size_t light_count = scene.lights.size();
    const bool debug = std::getenv("ANTUMBRA_MANY_LIGHTS_DEBUG") != nullptr;

    PlanRun naive, planned;
    naive.name = "naive";
    planned.name = "planned";
    naive.policy.struct_size = planned.policy.struct_size = sizeof(antumbra_plan_policy);
    naive.policy.kind = ANTUMBRA_POLICY_EXACT;
    naive.policy.flags = ANTUMBRA_PLAN_NO_CULLING | ANTUMBRA_PLAN_NO_REUSE;
    // The planner at the naive plan's error plus 0.05 percentage points (hard lights) or
    // 0.01 MAE (area lights): targets relative to the most accurate configuration, which is
    // what the naive plan runs (exact for hard lights, so there the target is absolute).
    planned.policy.kind = ANTUMBRA_POLICY_MAX_ERROR;
    planned.policy.max_misclassified = 0.0005;
    planned.policy.max_mae = 0.01;
    // The G-buffer is drawn before each plan, so the planner may read the depth's bounds.
    planned.policy.flags = uint32_t(ANTUMBRA_PLAN_KEEP_OUTPUTS) |
                           (o.absolute_targets ? 0u : uint32_t(ANTUMBRA_PLAN_RELATIVE_TARGETS)) |
                           (o.no_depth_bounds ? 0u : uint32_t(ANTUMBRA_PLAN_DEPTH_BOUNDS));
    for (PlanRun* run : {&naive, &planned}) {
        antumbra_planner_desc desc{};
        desc.struct_size = sizeof desc;
        desc.calibration_path = o.calibration.empty() ? nullptr : o.calibration.c_str();
        check_call(antumbra_planner_create(lib.get(), &desc, &run->planner), lib.get(), "antumbra_planner_create");
        run->outputs.resize(light_count);
        gl.CreateTextures(GL_TEXTURE_2D, GLsizei(light_count), run->outputs.data());
        for (GLuint t : run->outputs) gl.TextureStorage2D(t, 1, GL_R32F, o.width, o.height);
    }

    std::vector<Record> records;
    const std::string report_dir = o.report;
    std::filesystem::create_directories(report_dir);
    // A warm-up pass over the whole path first (o.warmup > 0): every technique instance
    // compiles its programs at first use, which is no frame's cost. Then the measured pass,
    // from the same start.
    for (int pass = o.warmup > 0 ? 0 : 1; pass < 2; ++pass)
    for (int f = 0; f < o.path_frames; ++f) {
        const bool measured = pass == 1;
        // Moving instances drive along their street until the still frames.
        const int still_from = std::max(1, o.path_frames - 2);
        const double drive = double(std::min(f, still_from - 1)) * 1.5;
        for (size_t m = 0; m < city.moving.size(); ++m) {
            const glm::dvec3 dir = m % 2 == 0 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 0, 1);
            const glm::dmat4 moved = glm::translate(glm::dmat4(1.0), dir * drive) * city.moving_start[m];
            // Only what moved is updated, as a host would: an update changes the geometry
            // generation, which is what a cached result of every light it reaches depends on.
            if (f > 0 && moved == scene.instances[city.moving[m]].model) continue;
            scene.instances[city.moving[m]].model = moved;
            antumbra_instance_desc d{};
            d.struct_size = sizeof d;
            d.mesh = registered.meshes().at(scene.instances[city.moving[m]].mesh);
            const glm::dmat4& model = scene.instances[city.moving[m]].model;
            for (int i = 0; i < 16; ++i) d.model[i] = model[i / 4][i % 4];
            check_call(antumbra_instance_update(registered.get(), registered.instances().at(city.moving[m]), &d),
                       lib.get(), "antumbra_instance_update");
        }
        const Camera camera = path_camera(f, o.path_frames, o.width, o.height);
        const antumbra_frame_desc frame = gbuffer.frame(camera);

        // The unshadowed frame: the G-buffer alone (median of a few).
        std::vector<double> none_times;
        for (int r = 0; r < std::max(1, o.frames); ++r) {
            gl.Finish();
            const double t0 = clock_ms(o);
            renderer.draw_gbuffer(gbuffer, camera);
            gl.Finish();
            none_times.push_back(clock_ms(o) - t0);
        }
        std::sort(none_times.begin(), none_times.end());
        const double none_ms = none_times[none_times.size() / 2];

        if (!measured) {
            for (PlanRun* run : {&naive, &planned}) {
                renderer.draw_gbuffer(gbuffer, camera);
                check_call(antumbra_plan(run->planner, registered.get(), nullptr, 0, &frame, &run->policy), lib.get(),
                           "antumbra_plan");
                check_call(antumbra_plan_execute(run->planner, registered.get(), &frame, run->outputs.data(), 0),
                           lib.get(), "antumbra_plan_execute");
            }
            continue;
        }
        // The reference of this frame's scene (the moved instances included).
        Accuracy accuracy(scene, o.area_samples, o.ao_samples, 0.1 * scene.bounds().radius());
        renderer.draw_gbuffer(gbuffer, camera);
        const antumbra::reference::RasterSurfaces raster = raster_surfaces(gl, gbuffer);

        for (PlanRun* run : {&naive, &planned}) {
          // A still frame is the same frame again, so it is timed like none: the median of
          // o.frames repetitions (a moving frame happens once).
          const bool still = f >= still_from;
          std::vector<double> wall_repeats, cpu_repeats;
          double plan_ms = 0.0, plan_and_execute_ms = 0.0;
          for (int rep = 0; rep < (still ? std::max(1, o.frames) : 1); ++rep) {
            gl.Finish();
            const double t0 = now_ms(), c0 = process_cpu_ms();
            gpu_clock.start();
            renderer.draw_gbuffer(gbuffer, camera);
            const double plan_t0 = now_ms();
            check_call(antumbra_plan(run->planner, registered.get(), nullptr, 0, &frame, &run->policy), lib.get(),
                       "antumbra_plan");
            plan_ms = now_ms() - plan_t0;
            // ANTUMBRA_MANY_LIGHTS_DEBUG: each light's GPU time too (timer queries add waits, so
            // the frame times of such a run are not to be quoted).
            check_call(antumbra_plan_execute(run->planner, registered.get(), &frame, run->outputs.data(),
                                             debug ? ANTUMBRA_STATS_GPU_TIME : 0),
                       lib.get(), "antumbra_plan_execute");
            plan_and_execute_ms = now_ms() - plan_t0;  // CPU side of the calls (GL work queued, not waited for)
            gpu_clock.stop();
            gl.Finish();
            wall_repeats.push_back(now_ms() - t0);
            cpu_repeats.push_back(process_cpu_ms() - c0);
          }
          const auto median_of = [](std::vector<double> v) {
              std::sort(v.begin(), v.end());
              return v[v.size() / 2];
          };
          const double wall_ms = median_of(wall_repeats), cpu_ms = median_of(cpu_repeats);
          const double frame_ms = o.cpu_timing ? cpu_ms : wall_ms;

            Record r;
            r.scene = scene.name;
            r.view = camera.name;
            r.light = "all";
            r.technique = run->name;
            r.label = run->name;
            r.frame_median = r.frame_min = r.frame_max = frame_ms;
            r.wall_median = wall_ms;
            r.cpu_median = cpu_ms;
            r.gpu_median = gpu_clock.elapsed_ms();  // GPU timestamps of the same frame, as every record has
            r.ratio_to_none = frame_ms / none_ms;
            r.renderer = egl.renderer();
            r.triangles = scene.triangle_count();
            r.width = o.width;
            r.height = o.height;
            double skipped = 0, cached = 0, passes = 0, hard_sum = 0, hard_n = 0, soft_sum = 0, soft_n = 0;
            const uint32_t entries = antumbra_plan_entry_count(run->planner);
            for (uint32_t i = 0; i < entries; ++i) {
                antumbra_plan_entry e{};
                e.struct_size = sizeof e;
                check_call(antumbra_plan_get_entry(run->planner, i, &e), lib.get(), "antumbra_plan_get_entry");
                skipped += e.action == ANTUMBRA_PLAN_SKIP;
                cached += e.cached;
                passes += e.pass_count;
                const antumbra_light_desc& light = scene.lights[i];
                const std::vector<float> mask = read_red_float(gl, run->outputs[i], o.width, o.height);
                const ErrorFigures err = accuracy.evaluate(camera.name + "/" + std::to_string(i), camera, &light, mask,
                                                           raster, std::string());
                if (debug) {
                    antumbra_technique_info info{};
                    info.struct_size = sizeof info;
                    if (e.plugin) antumbra_plugin_get_info(e.plugin, &info);
                    std::fprintf(stderr,
                                 "  %s light %u type %u %-10s action %u skip %u hard %u pen %.3f passes %u gpu %.2f ms "
                                 "mis %.5f mae %.4f\n",
                                 run->name, i, light.type, info.name ? info.name : "?", e.action, e.skip_reason,
                                 e.hard_by_penumbra, e.penumbra_pixels, e.pass_count, e.gpu_ms,
                                 err.misclassified ? *err.misclassified : -1.0, err.mae ? *err.mae : -1.0);
                }
                if (light.type <= ANTUMBRA_LIGHT_POINT && err.misclassified) {
                    hard_sum += *err.misclassified;
                    ++hard_n;
                } else if (err.mae) {
                    soft_sum += *err.mae;
                    ++soft_n;
                }
            }
            r.error.misclassified = hard_n > 0 ? hard_sum / hard_n : 0.0;
            r.error.mae = soft_n > 0 ? soft_sum / soft_n : 0.0;
            r.passes = uint32_t(passes);
            r.extra_text.push_back({"plan", run->name});
            r.extra_numbers.push_back({"frame", f});
            r.extra_numbers.push_back({"lights", double(light_count)});
            r.extra_numbers.push_back({"lights_skipped", skipped});
            r.extra_numbers.push_back({"cached", cached});
            r.extra_numbers.push_back({"none_ms", none_ms});
            r.extra_numbers.push_back({"plan_ms", plan_ms});
            r.extra_numbers.push_back({"plan_and_execute_ms", plan_and_execute_ms});
            r.extra_numbers.push_back({"moving", f < still_from ? 1.0 : 0.0});
            std::printf("frame %d %-7s %8.2f ms  %5.2fx none  lights %zu skipped %2.0f cached %2.0f passes %3.0f  "
                        "plan+execute %.2f ms  misclassified %.4f %%  area MAE %.4f\n",
                        f, run->name, frame_ms, r.ratio_to_none, light_count, skipped, cached, passes,
                        plan_and_execute_ms, 100.0 * *r.error.misclassified, *r.error.mae);
            if (run == &planned) {
                const std::string report_path = report_dir + "/plan_report_frame" + std::to_string(f) + ".json";
                if (FILE* out = std::fopen(report_path.c_str(), "w")) {
                    std::fputs(antumbra_plan_report(run->planner), out);
                    std::fclose(out);
                }
            }
            records.push_back(std::move(r));
        }
    }
    // The still check at the path's last frame, when it holds still.
    if (o.still_pairs > 0 && o.path_frames >= 2) {
        const Camera camera = path_camera(o.path_frames - 1, o.path_frames, o.width, o.height);
        const antumbra_frame_desc frame = gbuffer.frame(camera);
        ErrorFigures last{};
        for (const Record& r : records)
            if (r.label == planned.name) last = r.error;
        records.push_back(still_check(o, lib, egl, gl, gpu_clock, renderer, gbuffer, registered, planned, camera, frame,
                                      scene, last));
    }
    for (PlanRun* run : {&naive, &planned}) {
        antumbra_planner_destroy(run->planner);
        gl.DeleteTextures(GLsizei(run->outputs.size()), run->outputs.data());
    }
    write_json(o.json, records,
               {egl.renderer(), egl.device(), o.cpu_timing ? "cpu" : "wall", o.quick ? "quick" : "default", 0, o.frames});
    write_csv(o.csv, records);  // the common columns, as every bench run writes them
    std::printf("\nresults: %s (the planner's report per frame: %s/plan_report_frame*.json)\n", o.json.c_str(),
                report_dir.c_str());
    return 0;
}

}  // namespace bench
