// Candidates and policy choices (plan_decide.hpp).
#include "core/plan_decide.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace antumbra::core::plan {

bool hard_metric(uint32_t light_type) {
    return light_type == ANTUMBRA_LIGHT_DIRECTIONAL || light_type == ANTUMBRA_LIGHT_SPOT ||
           light_type == ANTUMBRA_LIGHT_POINT;
}

double soft_error_at(const std::vector<std::pair<double, double>>& points, double p) {
    // (coverage, error) per measured light, the error the worst view's density at the
    // light's coverage; at equal coverages the worse; then made non-decreasing in coverage.
    std::vector<std::pair<double, double>> at;
    for (const auto& [coverage, per_coverage] : points) at.push_back({coverage, coverage * per_coverage});
    std::sort(at.begin(), at.end());
    std::vector<std::pair<double, double>> envelope;
    for (const auto& [coverage, error] : at) {
        const double e = envelope.empty() ? error : std::max(error, envelope.back().second);
        if (!envelope.empty() && envelope.back().first == coverage)
            envelope.back().second = e;
        else
            envelope.push_back({coverage, e});
    }
    if (envelope.empty()) return 1.0;
    if (p <= envelope.front().first) return envelope.front().second;
    if (p >= envelope.back().first) return envelope.back().second * p / envelope.back().first;
    size_t k = 0;
    while (envelope[k + 1].first < p) ++k;
    const auto [p0, e0] = envelope[k];
    const auto [p1, e1] = envelope[k + 1];
    if (!(e0 > 0.0)) return e0 + (e1 - e0) * (p - p0) / (p1 - p0);
    return e0 * std::pow(e1 / e0, std::log(p / p0) / std::log(p1 / p0));
}

namespace {

bool same_params(const ModelEntry& a, const ModelEntry& b) {
    if (a.params.size() != b.params.size()) return false;
    for (const ParamSetting& pa : a.params) {
        bool found = false;
        for (const ParamSetting& pb : b.params) found = found || (pa.name == pb.name && pa.value == pb.value);
        if (!found) return false;
    }
    return true;
}

}  // namespace

std::vector<Candidate> candidates_for(const antumbra_context& ctx, const Model& model, uint32_t light_type,
                                      double penumbra_screen) {
    std::vector<Candidate> out;
    const antumbra_output_kind wanted =
        light_type == ANTUMBRA_LIGHT_NONE ? ANTUMBRA_OUTPUT_AMBIENT_OCCLUSION : ANTUMBRA_OUTPUT_VISIBILITY;
    const bool hard = hard_metric(light_type);
    for (const auto& p : ctx.plugins) {
        const antumbra_plugin_api& api = p->api;
        if (!(api.light_types & ANTUMBRA_LIGHT_BIT(light_type)) || api.output != wanted) continue;
        // One configuration per group of entries with the same parameters.
        std::vector<std::vector<ModelEntry>> groups;
        for (const ModelEntry& e : model.entries) {
            if (e.technique != api.name || e.light_type != light_type) continue;
            auto g = std::find_if(groups.begin(), groups.end(), [&](const auto& other) { return same_params(other.front(), e); });
            if (g == groups.end())
                groups.push_back({e});
            else
                g->push_back(e);
        }
        if (groups.empty())
            for (ModelEntry& e : default_entries(api, light_type)) groups.push_back({std::move(e)});
        for (std::vector<ModelEntry>& group : groups) {
            Candidate c;
            c.plugin = p.get();
            c.exact = (api.flags & ANTUMBRA_TECHNIQUE_EXACT) != 0;
            c.control = !c.exact && api.param_count == 0;
            c.extrapolated = group.front().extrapolated;
            double cost = 0.0, cached = 0.0, error = 0.0;
            int errors_known = 0;
            std::vector<std::pair<double, double>> by_width;
            for (const ModelEntry& e : group) {
                cost += e.cost_ratio;
                cached += e.cached_ratio >= 0.0 ? e.cached_ratio : 1.0 + 0.25 * (e.cost_ratio - 1.0);
                const double err = hard ? e.misclassified : e.mae;
                if (err < 0.0) continue;
                error += err;
                ++errors_known;
                if (!hard && e.penumbra_screen > 0.0)
                    by_width.push_back({e.penumbra_screen, e.mae_per_coverage >= 0.0 ? e.mae_per_coverage
                                                                                     : err / e.penumbra_screen});
            }
            const double n = double(group.size());
            c.cost_ms = std::max(0.0, cost / n - 1.0) * model.unshadowed_ms;
            c.cached_ms = std::max(0.0, cached / n - 1.0) * model.unshadowed_ms;
            if (!by_width.empty() && penumbra_screen >= 0.0)
                c.error = soft_error_at(by_width, penumbra_screen);
            else
                c.error = errors_known ? error / errors_known : 1.0;
            c.entry = std::move(group.front());
            out.push_back(std::move(c));
        }
    }
    return out;
}

size_t cheapest(const std::vector<Candidate>& c) {
    // A lit-everything control is cheapest and wrong (with a calibration its error is even
    // known): it is taken only when nothing else handles the light. Then configurations
    // with a known error come before those without. Never a default moved along a sample
    // count: the hard shadow it stands for is promised only by what was measured or what
    // the plugin declares as its default (one sample of arealight once gave MAE 0.83 on a
    // lamp where its default gave 0).
    size_t best = c.size();
    for (int pass = 0; pass < 3 && best == c.size(); ++pass)
        for (size_t i = 0; i < c.size(); ++i) {
            if (c[i].extrapolated) continue;
            if (pass < 2 && c[i].control) continue;
            if (pass == 0 && !(c[i].error < 1.0)) continue;
            if (best == c.size() || c[i].cost_ms < c[best].cost_ms ||
                (c[i].cost_ms == c[best].cost_ms && c[i].error < c[best].error))
                best = i;
        }
    return best == c.size() ? 0 : best;
}

namespace {

size_t most_accurate(const std::vector<Candidate>& c, bool exact_only) {
    size_t best = c.size();
    for (size_t i = 0; i < c.size(); ++i) {
        if (exact_only && !c[i].exact) continue;
        if (best == c.size() || c[i].error < c[best].error ||
            (c[i].error == c[best].error && c[i].cost_ms < c[best].cost_ms))
            best = i;
    }
    return best;
}

}  // namespace

Choice choose(const std::vector<Candidate>& c, const antumbra_plan_policy& policy, uint32_t light_type,
              bool hard_by_penumbra) {
    Choice out;
    if (hard_by_penumbra) {
        out.candidate = cheapest(c);
        out.why = "penumbra below a pixel: hard shadow, cheapest configuration";
        return out;
    }
    if (policy.kind == ANTUMBRA_POLICY_EXACT) {
        if (hard_metric(light_type)) {
            // Among exact techniques the cheapest (they agree up to ties).
            size_t best = c.size();
            for (size_t i = 0; i < c.size(); ++i)
                if (c[i].exact && (best == c.size() || c[i].cost_ms < c[best].cost_ms)) best = i;
            if (best < c.size()) {
                out.candidate = best;
                out.why = "exact policy: cheapest exact technique";
                return out;
            }
        }
        out.candidate = most_accurate(c, false);
        out.why = "exact policy: no exact technique for this light type, the most accurate";
        return out;
    }
    const bool hard = hard_metric(light_type);
    double target = hard ? (policy.max_misclassified > 0 ? policy.max_misclassified : 0.001)
                         : (policy.max_mae > 0 ? policy.max_mae : 0.01);
    if (policy.flags & ANTUMBRA_PLAN_RELATIVE_TARGETS) {
        const size_t best = most_accurate(c, false);
        if (best < c.size() && c[best].error < 1.0) target += c[best].error;
    }
    size_t best = c.size();
    for (size_t i = 0; i < c.size(); ++i)
        if (c[i].error <= target && (best == c.size() || c[i].cost_ms < c[best].cost_ms ||
                                     (c[i].cost_ms == c[best].cost_ms && c[i].error < c[best].error)))
            best = i;
    if (best < c.size()) {
        out.candidate = best;
        out.why = std::string("max_error policy: cheapest within ") + (hard ? "misclassified " : "MAE ") +
                  std::to_string(target);
        return out;
    }
    out.candidate = most_accurate(c, false);
    out.target_met = false;
    out.why = "max_error policy: no configuration within the target, the most accurate";
    return out;
}

std::vector<Choice> choose_within_budget(const std::vector<std::vector<Candidate>>& per_light,
                                         const std::vector<bool>& reuse, double budget_ms) {
    std::vector<Choice> out(per_light.size());
    auto cost = [&](size_t light, size_t cand) {
        const Candidate& c = per_light[light][cand];
        return reuse[light] ? c.cached_ms : c.cost_ms;
    };
    double total = 0.0;
    for (size_t l = 0; l < per_light.size(); ++l) {
        if (per_light[l].empty()) continue;
        out[l].candidate = cheapest(per_light[l]);
        out[l].why = "budget policy: cheapest";
        total += cost(l, out[l].candidate);
    }
    for (;;) {
        double best_gain = 0.0;
        size_t best_light = 0, best_cand = 0;
        for (size_t l = 0; l < per_light.size(); ++l)
            for (size_t k = 0; k < per_light[l].size(); ++k) {
                const double d_err = per_light[l][out[l].candidate].error - per_light[l][k].error;
                const double d_ms = cost(l, k) - cost(l, out[l].candidate);
                if (d_err <= 0.0 || total + d_ms > budget_ms) continue;
                const double gain = d_ms <= 0.0 ? std::numeric_limits<double>::infinity() : d_err / d_ms;
                if (gain > best_gain) {
                    best_gain = gain;
                    best_light = l;
                    best_cand = k;
                }
            }
        if (best_gain <= 0.0) break;
        total += cost(best_light, best_cand) - cost(best_light, out[best_light].candidate);
        out[best_light].candidate = best_cand;
        out[best_light].why = "budget policy: upgraded by error gained per ms";
    }
    if (total > budget_ms)
        for (Choice& c : out) c.target_met = false;
    return out;
}

}  // namespace antumbra::core::plan
