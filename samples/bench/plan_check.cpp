#include "plan_check.hpp"

#include "accuracy.hpp"
#include "results.hpp"

#include "host/camera.hpp"
#include "host/gbuffer.hpp"
#include "host/image_io.hpp"
#include "host/reference_bridge.hpp"

#include <antumbra/planner.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <stdexcept>
#include <string>

using namespace antumbra::host;

namespace bench {

namespace {

void check_call(antumbra_status st, antumbra_context* ctx, const char* what) {
    if (st != ANTUMBRA_OK) throw std::runtime_error(std::string(what) + ": " + antumbra_get_error_message(ctx));
}

bool hard_light(uint32_t type) {
    return type == ANTUMBRA_LIGHT_DIRECTIONAL || type == ANTUMBRA_LIGHT_SPOT || type == ANTUMBRA_LIGHT_POINT;
}

std::string plugin_name(const antumbra_plugin* plugin) {
    antumbra_technique_info info{};
    info.struct_size = sizeof info;
    if (!plugin || antumbra_plugin_get_info(plugin, &info) != ANTUMBRA_OK || !info.name) return "?";
    return info.name;
}

// Each area light's penumbra coverage as the plan report gives it (the predictor the soft
// errors are carried over by), by entry index; -1 where the report has none.
std::vector<double> penumbra_screens(antumbra_planner* planner, size_t entries) {
    std::vector<double> out(entries, -1.0);
    const nlohmann::json report = nlohmann::json::parse(antumbra_plan_report(planner), nullptr, false);
    if (!report.is_object() || !report.contains("lights") || !report["lights"].is_array()) return out;
    const nlohmann::json& lights = report["lights"];
    for (size_t i = 0; i < entries && i < lights.size(); ++i)
        if (lights[i].contains("penumbra_screen") && lights[i]["penumbra_screen"].is_number())
            out[i] = lights[i]["penumbra_screen"].get<double>();
    return out;
}

}  // namespace

int run_plan_check(const Options& o, Library& lib, const EglContext& egl, const std::vector<Scene>& scenes) {
    const GladGLContext& gl = egl.gl();
    antumbra_plan_policy policy{};
    policy.struct_size = sizeof policy;
    policy.kind = ANTUMBRA_POLICY_MAX_ERROR;
    policy.max_misclassified = o.plan_max_misclassified;
    policy.max_mae = o.plan_max_mae;
    // The policy's own defaults where the command line gives none (planner.h).
    const double hard_target = policy.max_misclassified > 0 ? policy.max_misclassified : 0.001;
    const double soft_target = policy.max_mae > 0 ? policy.max_mae : 0.01;
    antumbra_planner_desc desc{};
    desc.struct_size = sizeof desc;
    desc.calibration_path = o.calibration.empty() ? nullptr : o.calibration.c_str();
    antumbra_planner* planner = nullptr;
    check_call(antumbra_planner_create(lib.get(), &desc, &planner), lib.get(), "antumbra_planner_create");
    std::printf("plan check: MAX_ERROR, misclassified <= %.4f %% per hard light, MAE <= %.4f per area light, %s\n",
                100.0 * hard_target, soft_target, o.calibration.empty() ? "default model" : o.calibration.c_str());

    std::vector<Record> records;
    size_t misses = 0, unmet = 0, checked = 0;
    try {
        for (const Scene& scene : scenes) {
            RegisteredScene registered(lib.get(), scene);
            SceneRenderer renderer(gl, scene);
            GBuffer gbuffer(gl, o.width, o.height);
            Accuracy accuracy(scene, o.area_samples, o.ao_samples, 0.1 * scene.bounds().radius());
            std::vector<GLuint> outputs(scene.lights.size());
            gl.CreateTextures(GL_TEXTURE_2D, GLsizei(outputs.size()), outputs.data());
            for (GLuint t : outputs) gl.TextureStorage2D(t, 1, GL_R32F, o.width, o.height);
            std::vector<Camera> views = standard_views(scene.bounds(), o.width, o.height);
            views.resize(std::min<size_t>(views.size(), size_t(o.views)));
            for (const Camera& view : views) {
                renderer.draw_gbuffer(gbuffer, view);
                const antumbra::reference::RasterSurfaces raster = raster_surfaces(gl, gbuffer);
                const antumbra_frame_desc frame = gbuffer.frame(view);
                check_call(antumbra_plan(planner, registered.get(), nullptr, 0, &frame, &policy), lib.get(),
                           "antumbra_plan");
                check_call(antumbra_plan_execute(planner, registered.get(), &frame, outputs.data(), 0), lib.get(),
                           "antumbra_plan_execute");
                const std::vector<double> coverage = penumbra_screens(planner, antumbra_plan_entry_count(planner));
                for (uint32_t i = 0; i < antumbra_plan_entry_count(planner) && i < outputs.size(); ++i) {
                    antumbra_plan_entry e{};
                    e.struct_size = sizeof e;
                    check_call(antumbra_plan_get_entry(planner, i, &e), lib.get(), "antumbra_plan_get_entry");
                    const antumbra_light_desc& light = scene.lights[i];
                    const std::vector<float> mask = read_red_float(gl, outputs[i], o.width, o.height);
                    const ErrorFigures err = accuracy.evaluate(view.name + "/" + std::to_string(i), view, &light, mask,
                                                               raster, std::string());
                    const bool hard = hard_light(light.type);
                    const std::optional<double> measured = hard ? err.misclassified : err.mae;
                    const double target = hard ? hard_target : soft_target;
                    const bool met = measured && *measured <= target;
                    // The policy's contract (planner.h): the cheapest configuration within the
                    // target, or the most accurate when the model knows none that is. A light
                    // the planner declared unmeetable is reported, not counted as its error.
                    const bool declared_unmet = e.predicted_error < 0.0 || e.predicted_error > target;
                    ++checked;
                    misses += !met && !declared_unmet;
                    unmet += !met && declared_unmet;
                    const std::string technique = plugin_name(e.plugin);
                    char covered[48] = "";
                    if (coverage[i] >= 0.0) std::snprintf(covered, sizeof covered, " coverage %.4f", coverage[i]);
                    std::printf("%-5s %s %s light %u (%s): %-10s %s %.5f (predicted %.5f) target %.5f%s\n",
                                met ? "ok" : declared_unmet ? "UNMET" : "MISS", scene.name.c_str(), view.name.c_str(), i,
                                light_type_name(antumbra_light_type(light.type)), technique.c_str(),
                                hard ? "misclassified" : "MAE", measured ? *measured : -1.0, e.predicted_error,
                                target, covered);
                    Record r;
                    r.scene = scene.name;
                    r.view = view.name;
                    r.light = light_type_name(antumbra_light_type(light.type));
                    r.technique = technique;
                    r.label = "plan_check";
                    r.error = err;
                    r.renderer = egl.renderer();
                    r.width = o.width;
                    r.height = o.height;
                    r.passes = e.pass_count;
                    r.extra_text.push_back({"plan", "check"});
                    r.extra_text.push_back({"action", e.action == ANTUMBRA_PLAN_SKIP  ? "skip"
                                                      : e.action == ANTUMBRA_PLAN_RUN ? "run"
                                                                                      : "reuse"});
                    r.extra_numbers.push_back({"light_index", double(i)});
                    r.extra_numbers.push_back({"target", target});
                    r.extra_numbers.push_back({"predicted_error", e.predicted_error});
                    r.extra_numbers.push_back({"target_met", met ? 1.0 : 0.0});
                    r.extra_numbers.push_back({"declared_unmet", declared_unmet ? 1.0 : 0.0});
                    if (coverage[i] >= 0.0) r.extra_numbers.push_back({"penumbra_screen", coverage[i]});
                    records.push_back(std::move(r));
                }
            }
            gl.DeleteTextures(GLsizei(outputs.size()), outputs.data());
        }
    } catch (...) {
        antumbra_planner_destroy(planner);
        throw;
    }
    antumbra_planner_destroy(planner);
    write_json(o.json, records, {egl.renderer(), egl.device(), "wall", o.quick ? "quick" : "default", 0, 0});
    std::printf("\nplan check: %zu of %zu lights within the target; %zu over it where the planner predicted "
                "they would be within (MISS); %zu over it where it predicted no configuration is (UNMET) "
                "(results: %s)\n",
                checked - misses - unmet, checked, misses, unmet, o.json.c_str());
    return misses ? 1 : 0;
}

}  // namespace bench
