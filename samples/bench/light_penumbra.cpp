#include "light_penumbra.hpp"

#include <antumbra/planner.h>

#include <nlohmann/json.hpp>

namespace bench {

double penumbra_screen(antumbra_context* ctx, antumbra_scene* scene, antumbra_light light,
                       const antumbra_frame_desc& frame) {
    antumbra_planner_desc desc{};
    desc.struct_size = sizeof desc;
    antumbra_planner* planner = nullptr;
    if (antumbra_planner_create(ctx, &desc, &planner) != ANTUMBRA_OK) return -1.0;
    antumbra_plan_policy policy{};
    policy.struct_size = sizeof policy;
    double out = -1.0;
    if (antumbra_plan(planner, scene, &light, 1, &frame, &policy) == ANTUMBRA_OK) {
        const nlohmann::json report = nlohmann::json::parse(antumbra_plan_report(planner), nullptr, false);
        if (report.is_object() && report.contains("lights") && !report["lights"].empty()) {
            const nlohmann::json& l = report["lights"][0];
            if (l.contains("penumbra_screen") && l["penumbra_screen"].is_number()) out = l["penumbra_screen"].get<double>();
        }
    }
    antumbra_planner_destroy(planner);
    return out;
}

}  // namespace bench
