// antumbra-bench: what accuracy costs in time. Loads every plugin found, sweeps each one's
// parameters from the plugin's own descriptions, and measures per configuration, in one
// run: frame time, its ratio to the `none` frame, per-pass GPU time, fragments, passes,
// draw calls, GPU memory, and the error against the ray-traced reference. Writes a table,
// results.json, results.csv and a report (plot, contact sheet, report.md).
#include "accuracy.hpp"
#include "light_penumbra.hpp"
#include "many_lights.hpp"
#include "plan_check.hpp"
#include "measure.hpp"
#include "options.hpp"
#include "progress.hpp"
#include "results.hpp"
#include "batch.hpp"
#include "scaling.hpp"
#include "sweep.hpp"

#include "host/antumbra_bridge.hpp"
#include "host/default_scene.hpp"
#include "host/egl_context.hpp"
#include "host/gltf_loader.hpp"
#include "host/image_io.hpp"
#include "host/reference_bridge.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>

#include <nlohmann/json.hpp>

using namespace antumbra::host;

namespace bench {
namespace {

struct Technique {
    antumbra_plugin* plugin;
    antumbra_technique_info info;
    std::vector<Configuration> configurations;
};

std::vector<Technique> find_techniques(const Library& lib, const Options& o) {
    std::vector<Technique> out;
    for (antumbra_plugin* p : lib.plugins()) {
        Technique t{p, {}, {}};
        t.info.struct_size = sizeof t.info;
        check(antumbra_plugin_get_info(p, &t.info), lib.get(), "antumbra_plugin_get_info");
        const std::string name = t.info.name;
        const bool wanted = o.techniques.empty() || name == "none" ||
                            std::find(o.techniques.begin(), o.techniques.end(), name) != o.techniques.end();
        if (!wanted) continue;
        t.configurations = configurations(
            p, o.quick ? SweepMode::Quick : o.full_sweep ? SweepMode::Full : SweepMode::OneAtATime, o.sweep_only);
        out.push_back(std::move(t));
    }
    // `none` first: every ratio of a view and light is taken against its frame time.
    std::stable_sort(out.begin(), out.end(), [](const Technique& a, const Technique& b) {
        return std::string(a.info.name) == "none" && std::string(b.info.name) != "none";
    });
    if (out.empty() || std::string(out.front().info.name) != "none")
        throw std::runtime_error("the `none` plugin was not found: it is the control of every cost ratio");
    lib.require_plugins(o.techniques);
    return out;
}

antumbra_light_desc light_of_type(antumbra_light_type t, const Bounds& b) {
    return t == ANTUMBRA_LIGHT_DIRECTIONAL ? directional_light_for(b)
           : t == ANTUMBRA_LIGHT_POINT     ? point_light_for(b)
           : t == ANTUMBRA_LIGHT_SPOT      ? spot_light_for(b)
                                           : area_light_for(b, t);
}

std::vector<antumbra_light_desc> lights_for(const Scene& scene, const Options& o,
                                            const std::vector<Technique>& techniques) {
    const Bounds b = scene.bounds();
    std::vector<antumbra_light_desc> out;
    for (const std::string& name : o.lights) {
        const antumbra_light_type t = light_type_from_name(name);
        if (t == ANTUMBRA_LIGHT_NONE) throw std::runtime_error("unknown light type '" + name + "'");
        antumbra_light_desc d = light_of_type(t, b);
        if (t >= ANTUMBRA_LIGHT_AREA_RECT) {
            d.size[0] *= o.area_size;
            d.size[1] *= o.area_size;
        }
        if (o.light_position_given && t != ANTUMBRA_LIGHT_DIRECTIONAL) {
            const glm::dvec3 p(o.light_position[0], o.light_position[1], o.light_position[2]);
            const glm::dvec3 to_centre = b.center() - p;
            const bool aim = t != ANTUMBRA_LIGHT_POINT && glm::length(to_centre) > 0.0;
            for (int k = 0; k < 3; ++k) {
                d.position[k] = p[k];
                if (aim) d.direction[k] = glm::normalize(to_centre)[k];
            }
        }
        out.push_back(d);
    }
    if (!out.empty()) return out;
    out = scene.lights;
    if (out.empty()) out = {directional_light_for(b), point_light_for(b)};
    // Without --light, a technique that handles none of the scene's lights (a point-light
    // technique on a sunlit scene) gets one light of the first type it handles, so every
    // technique found is measured.
    for (const Technique& t : techniques) {
        if (t.info.output == ANTUMBRA_OUTPUT_AMBIENT_OCCLUSION) continue;
        bool handled = false;
        for (const antumbra_light_desc& l : out) handled = handled || (t.info.light_types & ANTUMBRA_LIGHT_BIT(l.type));
        for (uint32_t type = ANTUMBRA_LIGHT_DIRECTIONAL; !handled && type < ANTUMBRA_LIGHT_TYPE_COUNT; ++type) {
            if (!(t.info.light_types & ANTUMBRA_LIGHT_BIT(type))) continue;
            out.push_back(light_of_type(type, b));
            handled = true;
        }
    }
    return out;
}

// An AO technique's `radius` parameter (world units) is the reference's ao_radius: the
// benchmark sets it, so technique and reference count the same occluders.
Configuration with_ao_radius(Configuration c, double radius) {
    for (ParamValue& p : c.params)
        if (p.name == "radius") {
            p.value = radius;
            char text[32];
            std::snprintf(text, sizeof text, "%g", radius);
            p.text = text;
        }
    return c;
}

void apply(antumbra_technique* t, const Configuration& c, antumbra_context* ctx) {
    for (const ParamValue& p : c.params)
        check(antumbra_technique_set_param(t, p.id, p.value), ctx, "set " + c.technique + "." + p.name);
}

const char* const kPartialImages = "images.partial";

std::string stem_of(const std::string& image) { return image.substr(image.find('/') + 1); }

// The partial images folder of a run that failed is removed, so a report folder never holds
// images without the results.json that describes them.
struct PartialImages {
    explicit PartialImages(const std::string& report) : path(report + "/" + kPartialImages) {}
    ~PartialImages() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
    void commit(const std::string& report) const {
        const std::string final_dir = report + "/images";
        std::filesystem::remove_all(final_dir);
        if (std::filesystem::exists(path)) std::filesystem::rename(path, final_dir);
    }
    std::string path;
};

std::string safe(std::string s) {
    for (char& c : s)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return s;
}

void run_scene(const Scene& scene, const Options& o, Library& lib, std::vector<Technique>& techniques,
               const EglContext& egl, std::vector<Record>& records) {
    const GladGLContext& gl = egl.gl();
    const std::vector<antumbra_light_desc> lights = lights_for(scene, o, techniques);
    Scene with_lights = scene;
    with_lights.lights = lights;
    RegisteredScene registered(lib.get(), with_lights);
    SceneRenderer renderer(gl, with_lights);
    GBuffer gbuffer(gl, o.width, o.height);
    Shader shader(gl);
    // Ambient occlusion counts occluders within a tenth of the scene's radius.
    Accuracy accuracy(with_lights, o.area_samples, o.ao_samples, 0.1 * with_lights.bounds().radius());
    std::vector<Camera> views = standard_views(with_lights.bounds(), o.width, o.height);
    views.resize(std::min<size_t>(views.size(), size_t(o.views)));
    const FrameSetup setup{lib.get(), registered, renderer, gbuffer, shader, gl,
                           o.gpu_timing ? TimingBasis::Gpu : o.cpu_timing ? TimingBasis::Cpu : TimingBasis::Wall,
                           o.static_light};
    // Images go to a partial folder that becomes images/ only when the whole run succeeded.
    const std::string images_dir = o.report + "/" + kPartialImages;
    std::filesystem::create_directories(images_dir);

    size_t steps = 0;
    for (const Technique& t : techniques) {
        const bool ao = t.info.output == ANTUMBRA_OUTPUT_AMBIENT_OCCLUSION;
        size_t lights_handled = 0;
        for (const auto& l : lights) lights_handled += (t.info.light_types & ANTUMBRA_LIGHT_BIT(l.type)) ? 1 : 0;
        steps += views.size() * (ao ? 1 : lights_handled) * t.configurations.size();
    }
    Progress progress(steps);

    // The control every ratio is taken against, timed beside each configuration's frames
    // (measure.hpp, Control) rather than once per view, so a ratio compares frames taken
    // under the same load.
    antumbra_technique* none_control = nullptr;
    check(antumbra_technique_create(lib.get(), techniques.front().plugin, &none_control), lib.get(),
          "antumbra_technique_create(none)");
    const std::unique_ptr<antumbra_technique, void (*)(antumbra_technique*)> none_owner(none_control,
                                                                                          antumbra_technique_destroy);

    for (const Camera& view : views) {
        renderer.draw_gbuffer(gbuffer, view);
        const antumbra::reference::RasterSurfaces raster = raster_surfaces(gl, gbuffer);
        double first_none_ms = 0.0;
        // Each light in turn, then "no light" (index -1) for ambient-occlusion techniques,
        // whose ratio is taken against the view's `none` frame with its first light.
        std::vector<int> light_order;
        for (int li = 0; li < int(lights.size()); ++li) light_order.push_back(li);
        light_order.push_back(-1);
        for (int li : light_order) {
            const antumbra_light_desc* light = li >= 0 ? &lights[size_t(li)] : nullptr;
            const std::string light_name = light ? light_type_name(light->type) : "none";
            double none_ms = li >= 0 ? 0.0 : first_none_ms;
            // Area lights: the planner's penumbra predictor, for the calibration.
            const double penumbra = light ? penumbra_screen(lib.get(), registered.get(), registered.lights()[size_t(li)],
                                                            gbuffer.frame(view))
                                          : -1.0;
            for (Technique& t : techniques) {
                const bool ao = t.info.output == ANTUMBRA_OUTPUT_AMBIENT_OCCLUSION;
                if (light ? ao || !(t.info.light_types & ANTUMBRA_LIGHT_BIT(light->type)) : !ao) continue;
                for (const Configuration& configured : t.configurations) {
                    const Configuration c = ao ? with_ao_radius(configured, accuracy.ao_radius()) : configured;
                    progress.step(scene.name + " " + view.name + " " + light_name + " " + t.info.name + " " + c.label());
                    antumbra_technique* tech = nullptr;
                    check(antumbra_technique_create(lib.get(), t.plugin, &tech), lib.get(), "antumbra_technique_create");
                    apply(tech, c, lib.get());
                    // AO techniques take no light; their control is `none` with the view's first light.
                    const int control_light = li >= 0 ? li : lights.empty() ? -1 : 0;
                    const Control control{none_control, control_light,
                                          control_light >= 0 ? &lights[size_t(control_light)] : nullptr};
                    const bool is_control = std::string(t.info.name) == "none";
                    const Measurement m = measure(setup, tech, view, li, light, ao, o.warmup, o.frames,
                                                  is_control || control_light < 0 ? nullptr : &control);
                    antumbra_technique_destroy(tech);
                    if (m.status != ANTUMBRA_OK) {
                        std::fprintf(stderr, "\nskipped %s (%s) on %s/%s/%s: %s\n", t.info.name, c.label().c_str(),
                                     scene.name.c_str(), view.name.c_str(), light_name.c_str(), m.error.c_str());
                        continue;
                    }
                    if (std::string(t.info.name) == "none" && c.is_default) {
                        none_ms = m.frame.median_ms;
                        if (first_none_ms == 0.0) first_none_ms = none_ms;
                    }
                    Record r;
                    r.scene = scene.name;
                    r.view = view.name;
                    r.light = light_name;
                    r.technique = t.info.name;
                    r.label = c.label();
                    r.params = c.params;
                    r.is_default = c.is_default;
                    r.ambient_occlusion = ao;
                    r.frame_median = m.frame.median_ms;
                    r.frame_min = m.frame.min_ms;
                    r.frame_max = m.frame.max_ms;
                    r.wall_median = m.wall.median_ms;
                    r.gpu_median = m.gpu.median_ms;
                    r.cpu_median = m.cpu.median_ms;
                    r.ratio_to_none = is_control                  ? 1.0
                                      : m.ratio_to_control > 0.0 ? m.ratio_to_control
                                      : none_ms > 0.0            ? m.frame.median_ms / none_ms
                                                                 : 0.0;
                    if (m.control.median_ms > 0.0) r.extra_numbers.push_back({"none_ms_beside", m.control.median_ms});
                    if (penumbra >= 0.0) r.extra_numbers.push_back({"penumbra_screen", penumbra});
                    if (o.static_light) r.extra_numbers.push_back({"static_light", 1.0});
                    r.samples_passed = m.stats.samples_passed;
                    r.passes = m.stats.pass_count;
                    r.draw_calls = m.stats.draw_calls;
                    r.gpu_memory_bytes = m.stats.gpu_memory_bytes;
                    for (uint32_t p = 0; p < std::min<uint32_t>(m.stats.pass_count, ANTUMBRA_MAX_PASSES); ++p) {
                        r.gpu_ms.emplace_back(m.stats.passes[p].name, m.stats.passes[p].gpu_ms);
                        r.samples_by_pass.emplace_back(m.stats.passes[p].name, m.stats.passes[p].samples_passed);
                    }
                    r.renderer = egl.renderer();
                    r.triangles = scene.triangle_count();
                    r.width = o.width;
                    r.height = o.height;
                    // Images of the default configurations only: the contact sheet shows one per technique.
                    if (c.is_default) {
                        const std::string stem = safe(scene.name + "_" + view.name + "_" + light_name + "_" + t.info.name);
                        r.image = "images/" + stem + ".png";
                        r.error_image = "images/" + stem + "_error.png";
                        write_png(images_dir + "/" + stem + ".png", o.width, o.height, 4,
                                  read_rgba8(gl, gbuffer.color(), o.width, o.height).data());
                    }
                    r.error = accuracy.evaluate(view.name + "/" + light_name, view, light, m.visibility, raster,
                                                c.is_default ? images_dir + "/" + stem_of(r.error_image) : std::string());
                    records.push_back(std::move(r));
                }
            }
        }
    }
    const auto& traced = accuracy.traced();
    if (traced.rays() > 0)
        std::fprintf(stderr,
                     "reference: %.1f M rays in %.1f s (%.2f M rays/s), %zu image(s) traced, %zu from the cache\n",
                     double(traced.rays()) * 1e-6, traced.seconds, traced.rays_per_second() * 1e-6,
                     accuracy.traced_images(), accuracy.from_cache());
}

// One JSON line per technique: what scripts (scripts/gpu-benchmark) choose phases from
// without knowing the plugins by name.
void list_techniques(const std::vector<Technique>& techniques) {
    for (const Technique& t : techniques) {
        nlohmann::json lights = nlohmann::json::array();
        for (uint32_t type = ANTUMBRA_LIGHT_DIRECTIONAL; type < ANTUMBRA_LIGHT_TYPE_COUNT; ++type)
            if (t.info.light_types & ANTUMBRA_LIGHT_BIT(type)) lights.push_back(light_type_name(antumbra_light_type(type)));
        const nlohmann::json j = {{"name", t.info.name},
                                  {"lights", lights},
                                  {"ambient_occlusion", t.info.output == ANTUMBRA_OUTPUT_AMBIENT_OCCLUSION},
                                  {"exact", (t.info.flags & ANTUMBRA_TECHNIQUE_EXACT) != 0},
                                  {"fractional", (t.info.flags & ANTUMBRA_TECHNIQUE_FRACTIONAL) != 0},
                                  {"configurations", t.configurations.size()},
                                  {"path", t.info.path ? t.info.path : ""}};
        std::printf("%s\n", j.dump().c_str());
    }
}

int run(const Options& o) {
    EglContext egl(false, o.require_gpu ? DevicePolicy::RequireHardware : DevicePolicy::PreferHardware);
    if (o.gpu_timing && !GpuClock(egl.gl()).available())
        throw std::runtime_error("--timing gpu: GL_TIMESTAMP has no counter bits on " + egl.renderer());
    Library lib;
    lib.scan_plugins(o.plugin_folder.empty() ? nullptr : o.plugin_folder.c_str());
    std::vector<Technique> techniques = find_techniques(lib, o);
    if (o.list) {
        list_techniques(techniques);
        return 0;
    }
    std::printf("antumbra-bench on %s (%s), %s timing\n", egl.renderer().c_str(), egl.device().c_str(),
                o.gpu_timing ? "GPU-timestamp" : o.cpu_timing ? "process-CPU-time" : "wall-clock");
    for (const Technique& t : techniques)
        std::printf("  %-12s %zu configuration(s)\n", t.info.name, t.configurations.size());

    if (o.scaling) return run_scaling(o, lib, egl);
    if (o.batch) return run_batch(o, lib, egl);
    if (o.scenario == "many_lights") return run_many_lights(o, lib, egl);

    std::vector<Scene> scenes;
    if (o.scenes.empty()) {
        scenes.push_back(default_scene());
    } else {
        for (const std::string& f : o.scenes) {
            Scene s;
            load_gltf(f, s);
            if (s.triangle_count() == 0)
                throw std::runtime_error("scene '" + f + "' has no triangles to measure (no mesh node with "
                                         "triangle primitives)");
            if (o.ground) stand_on_ground(s);
            scenes.push_back(std::move(s));
        }
    }
    if (o.plan_check) {
        scenes.push_back(many_lights_city());
        for (Scene& s : scenes) s.lights = lights_for(s, o, {});
        return run_plan_check(o, lib, egl, scenes);
    }
    std::vector<Record> records;
    const PartialImages images(o.report);
    for (const Scene& s : scenes) run_scene(s, o, lib, techniques, egl, records);

    print_table(records);
    write_json(o.json, records, {egl.renderer(), egl.device(), o.gpu_timing ? "gpu" : o.cpu_timing ? "cpu" : "wall",
                                 o.quick ? "quick" : o.full_sweep ? "full" : "default", o.warmup, o.frames});
    write_csv(o.csv, records);
    images.commit(o.report);
    std::printf("\nresults: %s, %s\n", o.json.c_str(), o.csv.c_str());
    if (!o.no_report) {
        const std::string cmd = std::string(ANTUMBRA_PYTHON) + " " + ANTUMBRA_REPORT_SCRIPT + " --json '" + o.json +
                                "' --out '" + o.report + "'";
        if (std::system(cmd.c_str()) != 0) {
            std::fprintf(stderr, "the report step failed: %s\n", cmd.c_str());
            return 1;
        }
        std::printf("report: %s/report.md\n", o.report.c_str());
    }
    return 0;
}

}  // namespace
}  // namespace bench

int main(int argc, char** argv) {
    try {
        return bench::run(bench::parse_options(argc, argv));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "antumbra-bench: %s\n", e.what());
        return 1;
    }
}
