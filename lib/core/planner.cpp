// The planner's C ABI (planner.h): create, plan, inspect, execute.
#include "core/light_culling.hpp"
#include "core/plan_decide.hpp"
#include "core/plan_penumbra.hpp"
#include "core/planner_state.hpp"
#include "core/plugin_views.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace {

using antumbra::core::plan::Candidate;
using antumbra::core::plan::Choice;
using antumbra::core::plan::ParamSetting;
using antumbra::core::plan::PlannedEntry;

uint64_t mix(uint64_t h, uint64_t v) {
    h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    return h * 0xff51afd7ed558ccdull;
}

uint64_t bits(double d) {
    uint64_t b;
    std::memcpy(&b, &d, sizeof b);
    return b;
}

antumbra_status check_policy(antumbra_context& ctx, const antumbra_plan_policy* p) {
    const char* fn = "antumbra_plan";
    if (!p) return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, std::string(fn) + ": policy is NULL");
    if (antumbra_status st =
            antumbra::core::check_struct_size(ctx, std::string(fn) + ": policy", p->struct_size, sizeof(antumbra_plan_policy)))
        return st;
    if (p->kind > ANTUMBRA_POLICY_BUDGET_MS)
        return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT,
                        std::string(fn) + ": policy->kind " + std::to_string(p->kind) + " is not an ANTUMBRA_POLICY_* value");
    const uint32_t known =
        ANTUMBRA_PLAN_AMBIENT_OCCLUSION | ANTUMBRA_PLAN_NO_CULLING | ANTUMBRA_PLAN_NO_REUSE | ANTUMBRA_PLAN_KEEP_OUTPUTS |
        ANTUMBRA_PLAN_RELATIVE_TARGETS | ANTUMBRA_PLAN_DEPTH_BOUNDS;
    if (p->flags & ~known) return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, std::string(fn) + ": unknown bits in policy->flags");
    if (p->reserved != 0) return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, std::string(fn) + ": policy->reserved must be 0");
    for (double v : {p->max_misclassified, p->max_mae, p->budget_ms})
        if (!std::isfinite(v) || v < 0.0)
            return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT,
                            std::string(fn) + ": policy targets must be finite and >= 0 (max_misclassified " +
                                std::to_string(p->max_misclassified) + ", max_mae " + std::to_string(p->max_mae) +
                                ", budget_ms " + std::to_string(p->budget_ms) + ")");
    if (p->kind == ANTUMBRA_POLICY_BUDGET_MS && !(p->budget_ms > 0.0))
        return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, std::string(fn) + ": the budget_ms policy needs budget_ms > 0");
    return ANTUMBRA_OK;
}

// Parameter values by name resolved to the plugin's ids, clamped to its declared ranges;
// names it does not declare are left out, and so are values equal to the default (execute
// sets the defaults anyway). A calibration entry names every parameter (arealight has 13):
// keeping all of them in the public entry's 8 slots once dropped `samples` and
// `sample_technique`, so every arealight configuration ran at its defaults.
void resolve_params(PlannedEntry& pe, const Candidate& c) {
    const antumbra_plugin_api& api = c.plugin->api;
    pe.entry.param_count = 0;
    pe.params.clear();
    pe.settings.clear();
    for (const ParamSetting& wanted : c.entry.params) {
        for (uint32_t i = 0; i < api.param_count; ++i) {
            const antumbra_param_info& info = api.params[i];
            if (wanted.name != info.name) continue;
            double v = std::clamp(wanted.value, info.min_value, info.max_value);
            if (info.type != ANTUMBRA_PARAM_FLOAT) v = std::round(v);
            if (v == info.default_value) continue;
            pe.settings.push_back({info.id, v});
            pe.params.push_back({wanted.name, v});
            if (pe.entry.param_count < ANTUMBRA_PLAN_MAX_PARAMS) {
                pe.entry.param_ids[pe.entry.param_count] = info.id;
                pe.entry.param_values[pe.entry.param_count] = v;
                ++pe.entry.param_count;
            }
        }
    }
}

void set_choice(PlannedEntry& pe, const Candidate& c, const Choice& choice, bool reuse) {
    pe.entry.plugin = c.plugin;
    pe.entry.action = reuse ? ANTUMBRA_PLAN_REUSE : ANTUMBRA_PLAN_RUN;
    pe.entry.predicted_ms = reuse ? c.cached_ms : c.cost_ms;
    pe.entry.predicted_error = c.error;
    pe.why = choice.why + (reuse ? "; light and casters in reach unchanged: cached result" : "");
    pe.target_met = choice.target_met;
    resolve_params(pe, c);
}

uint64_t reuse_key(const PlannedEntry& pe, const antumbra::core::Light& light, uint64_t view_generation,
                   const antumbra_frame_desc& frame) {
    uint64_t h = mix(light.generation, view_generation);
    h = mix(h, reinterpret_cast<uintptr_t>(pe.entry.plugin));
    for (const auto& [id, value] : pe.settings) h = mix(mix(h, id), bits(value));
    // A directional light's map is fitted to the view: only the same camera may reuse it.
    if (light.desc.type == ANTUMBRA_LIGHT_DIRECTIONAL)
        for (int i = 0; i < 16; ++i) h = mix(mix(h, bits(frame.view[i])), bits(frame.projection[i]));
    return h;
}

antumbra::core::plan::PlanInputs plan_inputs(const antumbra_context& ctx, const antumbra_scene& scene,
                                             const std::vector<const antumbra::core::Light*>& lights,
                                             const antumbra_frame_desc& frame, const antumbra_plan_policy& policy,
                                             uint64_t executed_epoch) {
    antumbra::core::plan::PlanInputs in;
    in.scene = &scene;
    in.scene_uid = scene.uid;
    in.geometry_generation = scene.geometry_generation;
    for (const antumbra::core::Light* l : lights) in.lights.push_back({l->id, l->generation});
    std::copy(frame.view, frame.view + 16, in.view);
    std::copy(frame.projection, frame.projection + 16, in.projection);
    std::copy(frame.viewport, frame.viewport + 4, in.viewport);
    in.depth_range = frame.depth_range;
    in.policy = policy;
    for (const auto& p : ctx.plugins) in.plugins.push_back(p.get());
    in.executed_epoch = executed_epoch;
    return in;
}

}  // namespace

bool antumbra::core::plan::PlanInputs::operator==(const PlanInputs& o) const {
    // Matrices compare bit for bit (a -0.0 for 0.0 re-plans, never the reverse).
    return scene == o.scene && scene_uid == o.scene_uid && geometry_generation == o.geometry_generation && lights == o.lights &&
           std::memcmp(view, o.view, sizeof view) == 0 && std::memcmp(projection, o.projection, sizeof projection) == 0 &&
           std::memcmp(viewport, o.viewport, sizeof viewport) == 0 && depth_range == o.depth_range &&
           policy.kind == o.policy.kind && policy.flags == o.policy.flags &&
           bits(policy.max_misclassified) == bits(o.policy.max_misclassified) &&
           bits(policy.max_mae) == bits(o.policy.max_mae) && bits(policy.budget_ms) == bits(o.policy.budget_ms) &&
           plugins == o.plugins && executed_epoch == o.executed_epoch;
}

extern "C" {

ANTUMBRA_API antumbra_status antumbra_planner_create(antumbra_context* context, const antumbra_planner_desc* desc,
                                                     antumbra_planner** out_planner) {
    const char* fn = "antumbra_planner_create";
    if (!context) return antumbra::core::null_object(fn, "context");
    antumbra_context& ctx = *context;
    return antumbra::core::guarded(ctx, fn, [&]() -> antumbra_status {
        if (!desc || !out_planner) return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, std::string(fn) + ": desc and out_planner must not be NULL");
        if (antumbra_status st = antumbra::core::check_struct_size(ctx, std::string(fn) + ": desc", desc->struct_size,
                                                                   sizeof(antumbra_planner_desc)))
            return st;
        if (desc->reserved != 0) return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, std::string(fn) + ": desc->reserved must be 0");
        auto planner = std::make_unique<antumbra_planner>();
        planner->context = context;
        std::string path = desc->calibration_path ? desc->calibration_path : "";
        if (path.empty())
            if (const char* env = std::getenv("ANTUMBRA_CALIBRATION")) path = env;
        if (!path.empty()) {
            bool not_found = false;
            const std::string error = antumbra::core::plan::load_calibration(path, planner->model, not_found);
            if (!error.empty())
                return ctx.fail(not_found ? ANTUMBRA_ERROR_NOT_FOUND : ANTUMBRA_ERROR_OUT_OF_RANGE,
                                std::string(fn) + ": calibration " + error);
        }
        context->planners.push_back(planner.get());
        *out_planner = planner.release();
        return ANTUMBRA_OK;
    });
}

ANTUMBRA_API void antumbra_planner_destroy(antumbra_planner* planner) {
    if (!planner) return;
    for (auto& [key, technique] : planner->techniques) antumbra_technique_destroy(technique);
    auto& list = planner->context->planners;
    list.erase(std::remove(list.begin(), list.end(), planner), list.end());
    delete planner;
}

ANTUMBRA_API antumbra_status antumbra_plan(antumbra_planner* planner, antumbra_scene* scene, const antumbra_light* lights,
                                           uint32_t count, const antumbra_frame_desc* frame,
                                           const antumbra_plan_policy* policy) {
    const char* fn = "antumbra_plan";
    if (!planner) return antumbra::core::null_object(fn, "planner");
    antumbra_context& ctx = *planner->context;
    return antumbra::core::guarded(ctx, fn, [&]() -> antumbra_status {
        if (!scene || !frame) return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, std::string(fn) + ": scene and frame must not be NULL");
        if (scene->context != &ctx)
            return ctx.fail(ANTUMBRA_ERROR_INVALID_STATE, std::string(fn) + ": the scene belongs to another antumbra context");
        if (count > 0 && !lights) return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, std::string(fn) + ": lights is NULL with count > 0");
        if (antumbra_status st = antumbra::core::check_struct_size(ctx, std::string(fn) + ": frame", frame->struct_size,
                                                                   sizeof(antumbra_frame_desc)))
            return st;
        if (!antumbra::core::all_finite(frame->view, 16) || !antumbra::core::all_finite(frame->projection, 16))
            return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, std::string(fn) + ": frame->view or projection holds NaN or Inf");
        if (antumbra_status st = check_policy(ctx, policy)) return st;

        std::vector<const antumbra::core::Light*> chosen;
        if (count == 0) {
            for (const auto& [id, l] : scene->lights) chosen.push_back(&l);
        } else {
            for (uint32_t i = 0; i < count; ++i) {
                auto it = scene->lights.find(lights[i].id);
                if (it == scene->lights.end())
                    return ctx.fail(ANTUMBRA_ERROR_INVALID_HANDLE, std::string(fn) + ": lights[" + std::to_string(i) +
                                                                       "] (light " + std::to_string(lights[i].id) +
                                                                       ") is not in this scene");
                chosen.push_back(&it->second);
            }
        }
        antumbra::core::plan::PlanInputs inputs = plan_inputs(ctx, *scene, chosen, *frame, *policy, planner->executed_epoch);
        if (planner->planned && inputs == planner->planned_inputs) {
            // Nothing the plan reads has changed: the same decisions, as a fresh plan not yet
            // executed.
            for (PlannedEntry& pe : planner->plan) {
                pe.entry.executed = 0;
                pe.entry.cached = 0;
                pe.entry.pass_count = 0;
                pe.entry.gpu_ms = 0.0;
            }
            planner->memoised = true;
            planner->report.clear();
            return ANTUMBRA_OK;
        }
        const antumbra_scene_data& view = scene->plugin_view();
        const bool culling = !(policy->flags & ANTUMBRA_PLAN_NO_CULLING);
        const bool reuse_allowed = !(policy->flags & ANTUMBRA_PLAN_NO_REUSE);

        const bool depth_bounds = culling && (policy->flags & ANTUMBRA_PLAN_DEPTH_BOUNDS);
        if (depth_bounds)
            if (antumbra_status st = antumbra::core::require_own_gl(ctx, fn)) return st;
        // The host's depth per screen tile, reduced once per plan when a light needs it.
        planner->visible_depth = antumbra::core::VisibleDepth();
        bool depth_reduced = false;

        std::vector<PlannedEntry> plan;
        std::vector<std::vector<Candidate>> candidates;
        std::vector<bool> hard_by_penumbra, may_reuse;
        std::vector<uint64_t> view_generations;
        for (const antumbra::core::Light* light : chosen) {
            PlannedEntry pe;
            pe.entry.struct_size = sizeof pe.entry;
            pe.entry.light = antumbra_light{light->id};
            pe.entry.penumbra_pixels = -1.0;
            pe.light_type = light->desc.type;
            const antumbra_plugin_light pl = antumbra::core::plugin_light(light->desc, light->id, light->generation);
            antumbra::core::LightCull cull =
                antumbra::core::cull_light(view, pl.desc, frame->view, frame->projection, frame->depth_range);
            // Visible receivers by the depth buffer's bounds: only the parts of receiver boxes
            // the camera may see, so a light whose reach or shafts meet only receivers hidden
            // behind a wall is skipped; and a ranged light whose reach sphere meets no
            // surface the camera sees.
            const antumbra::core::cull::Reach reach = antumbra::core::cull::Reach::of(pl.desc, {});
            if (depth_bounds && cull.reason == ANTUMBRA_SKIP_NONE) {
                if (!depth_reduced) {
                    planner->visible_depth = antumbra::core::VisibleDepth(planner->depth_bounds.reduce(ctx, *frame), *frame);
                    depth_reduced = true;
                }
                const antumbra::core::VisibleDepth& seen = planner->visible_depth;
                if (seen.bounded()) {
                    cull = antumbra::core::cull_light(view, pl.desc, frame->view, frame->projection, frame->depth_range,
                                                      &seen);
                    pe.hidden_by_depth = cull.reason != ANTUMBRA_SKIP_NONE;
                }
                const double radius = 0.5 * (reach.bounds.hi[0] - reach.bounds.lo[0]);
                if (cull.reason == ANTUMBRA_SKIP_NONE && reach.bounded && !seen.meets_sphere(pl.desc.position, radius)) {
                    cull.reason = ANTUMBRA_SKIP_OUT_OF_VIEW;
                    pe.hidden_by_depth = true;
                }
            }
            pe.penumbra_screen =
                antumbra::core::plan::penumbra_screen_fraction(view, pl.desc, cull, frame->view, frame->projection);
            std::vector<Candidate> c =
                antumbra::core::plan::candidates_for(ctx, planner->model, light->desc.type, pe.penumbra_screen);
            if (c.empty())
                return ctx.fail(ANTUMBRA_ERROR_UNSUPPORTED, std::string(fn) + ": no loaded technique handles light " +
                                                                std::to_string(light->id) + " of type '" +
                                                                antumbra::core::light_type_name(light->desc.type) + "'");
            uint64_t view_generation = view.geometry_generation;
            if (!cull.all_in_reach || planner->visible_depth.bounded()) {  // as the render path builds it
                antumbra::core::LightSceneView lv;
                antumbra::core::build_light_view(view, scene->mesh_generation, cull, lv);
                view_generation = lv.data.geometry_generation;
            }
            pe.entry.penumbra_pixels = antumbra::core::plan::penumbra_pixels_bound(view, pl.desc, cull, frame->view,
                                                                                    frame->projection, frame->viewport[3]);
            const bool hard = pe.entry.penumbra_pixels >= 0.0 && pe.entry.penumbra_pixels < 1.0 && culling;
            pe.entry.hard_by_penumbra = hard ? 1u : 0u;
            if (culling && cull.reason != ANTUMBRA_SKIP_NONE) {
                const size_t k = antumbra::core::plan::cheapest(c);
                pe.entry.action = ANTUMBRA_PLAN_SKIP;
                pe.entry.skip_reason = cull.reason;
                pe.entry.plugin = c[k].plugin;
                pe.entry.predicted_ms = c[k].cached_ms;  // its reach-only screen pass, at most
                pe.entry.predicted_error = 0.0;
                pe.entry.hard_by_penumbra = 0;
                pe.why = std::string("skipped: ") + antumbra_skip_reason_name(cull.reason) +
                         (pe.hidden_by_depth ? " (by the depth-buffer bounds: its reach or shafts meet no surface the camera sees)" : "");
                pe.reuse_key = reuse_key(pe, *light, view_generation, *frame);
                c.clear();  // nothing to choose
            }
            plan.push_back(std::move(pe));
            candidates.push_back(std::move(c));
            hard_by_penumbra.push_back(hard);
            view_generations.push_back(view_generation);
        }
        // Reuse is known once the choice is: a first pass without it decides the budget.
        auto finish = [&](size_t i, const Choice& choice) {
            PlannedEntry& pe = plan[i];
            const Candidate& c = candidates[i][choice.candidate];
            set_choice(pe, c, choice, false);
            pe.reuse_key = reuse_key(pe, *chosen[i], view_generations[i], *frame);
            auto last = planner->executed_keys.find(chosen[i]->id);
            if (reuse_allowed && last != planner->executed_keys.end() && last->second == pe.reuse_key) {
                set_choice(pe, c, choice, true);
            }
        };
        if (policy->kind == ANTUMBRA_POLICY_BUDGET_MS) {
            std::vector<bool> reuse(plan.size(), false);
            for (size_t i = 0; i < plan.size(); ++i) {
                const auto last = planner->executed_keys.find(chosen[i]->id);
                reuse[i] = reuse_allowed && last != planner->executed_keys.end();  // a hint; confirmed by finish
            }
            std::vector<std::vector<Candidate>> open;
            for (size_t i = 0; i < plan.size(); ++i) {
                if (!hard_by_penumbra[i] || candidates[i].empty())
                    open.push_back(candidates[i]);
                else
                    open.push_back({candidates[i][antumbra::core::plan::cheapest(candidates[i])]});
            }
            const std::vector<Choice> choices = antumbra::core::plan::choose_within_budget(open, reuse, policy->budget_ms);
            for (size_t i = 0; i < plan.size(); ++i) {
                if (candidates[i].empty()) continue;
                Choice ch = choices[i];
                if (hard_by_penumbra[i]) {
                    ch.candidate = antumbra::core::plan::cheapest(candidates[i]);
                    ch.why = "penumbra below a pixel: hard shadow, cheapest configuration";
                }
                finish(i, ch);
            }
        } else {
            for (size_t i = 0; i < plan.size(); ++i)
                if (!candidates[i].empty())
                    finish(i, antumbra::core::plan::choose(candidates[i], *policy, chosen[i]->desc.type, hard_by_penumbra[i]));
        }
        if (policy->flags & ANTUMBRA_PLAN_AMBIENT_OCCLUSION) {
            std::vector<Candidate> c = antumbra::core::plan::candidates_for(ctx, planner->model, ANTUMBRA_LIGHT_NONE, -1.0);
            if (c.empty())
                return ctx.fail(ANTUMBRA_ERROR_UNSUPPORTED, std::string(fn) + ": ambient occlusion was asked for and no loaded technique computes it");
            PlannedEntry pe;
            pe.entry.struct_size = sizeof pe.entry;
            pe.entry.penumbra_pixels = -1.0;
            pe.light_type = ANTUMBRA_LIGHT_NONE;
            const Choice choice = antumbra::core::plan::choose(c, *policy, ANTUMBRA_LIGHT_NONE, false);
            set_choice(pe, c[choice.candidate], choice, false);
            pe.why = "ambient occlusion asked for; " + pe.why;
            plan.push_back(std::move(pe));
        }
        planner->plan = std::move(plan);
        planner->planned_inputs = std::move(inputs);
        planner->memoised = false;
        ++planner->plans_made;
        planner->policy = *policy;
        planner->scene = scene;
        planner->planned = true;
        planner->report.clear();
        return ANTUMBRA_OK;
    });
}

ANTUMBRA_API uint32_t antumbra_plan_entry_count(const antumbra_planner* planner) {
    return planner ? static_cast<uint32_t>(planner->plan.size()) : 0u;
}

ANTUMBRA_API antumbra_status antumbra_plan_get_entry(const antumbra_planner* planner, uint32_t index,
                                                     antumbra_plan_entry* out_entry) {
    const char* fn = "antumbra_plan_get_entry";
    if (!planner) return antumbra::core::null_object(fn, "planner");
    antumbra_context& ctx = *planner->context;
    if (!out_entry) return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, std::string(fn) + ": out_entry is NULL");
    if (antumbra_status st = antumbra::core::check_struct_size(ctx, std::string(fn) + ": out_entry", out_entry->struct_size,
                                                               sizeof(antumbra_plan_entry)))
        return st;
    if (index >= planner->plan.size())
        return ctx.fail(ANTUMBRA_ERROR_OUT_OF_RANGE, std::string(fn) + ": index " + std::to_string(index) +
                                                         " is beyond the plan's " + std::to_string(planner->plan.size()) +
                                                         " entries");
    *out_entry = planner->plan[index].entry;
    return ANTUMBRA_OK;
}

ANTUMBRA_API antumbra_status antumbra_plan_execute(antumbra_planner* planner, antumbra_scene* scene,
                                                   const antumbra_frame_desc* frame, const uint32_t* output_textures,
                                                   uint32_t stats_flags) {
    const char* fn = "antumbra_plan_execute";
    if (!planner) return antumbra::core::null_object(fn, "planner");
    antumbra_context& ctx = *planner->context;
    return antumbra::core::guarded(ctx, fn, [&]() -> antumbra_status {
        if (!scene || !frame || (!output_textures && !planner->plan.empty()))
            return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, std::string(fn) + ": scene, frame and output_textures must not be NULL");
        if (!planner->planned) return ctx.fail(ANTUMBRA_ERROR_INVALID_STATE, std::string(fn) + ": nothing planned yet (call antumbra_plan first)");
        if (scene != planner->scene)
            return ctx.fail(ANTUMBRA_ERROR_INVALID_STATE, std::string(fn) + ": the scene is not the one the plan was made for");
        if (stats_flags & ~uint32_t(ANTUMBRA_STATS_GPU_TIME | ANTUMBRA_STATS_SAMPLES))
            return ctx.fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, std::string(fn) + ": unknown bits in stats_flags");
        const bool culling = !(planner->policy.flags & ANTUMBRA_PLAN_NO_CULLING);
        for (size_t i = 0; i < planner->plan.size(); ++i) {
            PlannedEntry& pe = planner->plan[i];
            antumbra_plan_entry& e = pe.entry;
            if (scene->lights.find(e.light.id) == scene->lights.end() && e.light.id != 0)
                return ctx.fail(ANTUMBRA_ERROR_INVALID_HANDLE, std::string(fn) + ": light " + std::to_string(e.light.id) +
                                                                   " was removed after the plan");
            antumbra_technique*& t = planner->techniques[{e.light.id, e.plugin}];
            if (!t)
                if (antumbra_status st = antumbra_technique_create(&ctx, e.plugin, &t)) {
                    planner->techniques.erase({e.light.id, e.plugin});
                    return st;
                }
            // Planned values, and the defaults for every parameter the plan leaves out.
            const antumbra_plugin_api& api = e.plugin->api;
            for (uint32_t k = 0; k < api.param_count; ++k) {
                double want = api.params[k].default_value;
                for (const auto& [id, value] : pe.settings)
                    if (id == api.params[k].id) want = value;
                double have = 0.0;
                antumbra_technique_get_param(t, api.params[k].id, &have);
                if (have != want)
                    if (antumbra_status st = antumbra_technique_set_param(t, api.params[k].id, want)) return st;
            }
            antumbra_technique_set_culling(t, culling ? ANTUMBRA_CULLING_REACH : ANTUMBRA_CULLING_OFF);
            antumbra_frame_desc f = *frame;
            f.output_texture = output_textures[i];
            // What the output already holds, when the host keeps outputs: the same key, camera,
            // viewport and texture mean the same mask.
            uint64_t output_key = mix(pe.reuse_key, f.output_texture);
            for (int k = 0; k < 16; ++k) output_key = mix(mix(output_key, bits(f.view[k])), bits(f.projection[k]));
            for (int k = 0; k < 4; ++k) output_key = mix(output_key, uint64_t(uint32_t(f.viewport[k])));
            output_key = mix(output_key, f.depth_range);
            // Any instance that moves changes the host's depth image where it was and is, and
            // so the mask there, even one outside the light's reach (which keeps its map).
            output_key = mix(output_key, scene->geometry_generation);
            if (planner->policy.flags & ANTUMBRA_PLAN_KEEP_OUTPUTS) {
                auto kept = planner->output_keys.find({e.light.id, f.output_texture});
                if (kept != planner->output_keys.end() && kept->second == output_key &&
                    !(planner->scene->geometry_generation != planner->kept_generation && e.light.id == 0)) {
                    e.executed = 1;
                    e.cached = 1;
                    e.pass_count = 0;
                    e.gpu_ms = 0.0;
                    continue;
                }
            }
            antumbra_stats stats{};
            stats.struct_size = sizeof stats;
            stats.flags = stats_flags;
            t->forced_skip = ANTUMBRA_SKIP_NONE;
            if (pe.hidden_by_depth) t->forced_skip = e.skip_reason;
            t->visible_depth = planner->visible_depth.bounded() ? &planner->visible_depth : nullptr;
            const antumbra_status rendered = antumbra_technique_render(t, scene, e.light, &f, &stats);
            t->forced_skip = ANTUMBRA_SKIP_NONE;
            t->visible_depth = nullptr;
            if (rendered != ANTUMBRA_OK) return rendered;
            e.executed = 1;
            e.cached = stats.cached;
            e.pass_count = stats.pass_count;
            e.gpu_ms = stats.gpu_ms;
            if (e.action != ANTUMBRA_PLAN_SKIP && e.light.id != 0) {
                uint64_t& executed = planner->executed_keys[e.light.id];
                if (executed != pe.reuse_key) ++planner->executed_epoch;  // the next plan may reuse
                executed = pe.reuse_key;
            }
            planner->output_keys[{e.light.id, f.output_texture}] = output_key;
        }
        planner->kept_generation = scene->geometry_generation;
        planner->report.clear();
        return ANTUMBRA_OK;
    });
}

ANTUMBRA_API const char* antumbra_plan_report(antumbra_planner* planner) {
    if (!planner) return "";
    if (!planner->planned) return "";
    planner->report = antumbra::core::plan::report_json(*planner);
    return planner->report.c_str();
}

}  // extern "C"
