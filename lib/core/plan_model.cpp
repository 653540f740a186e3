// Calibration files and the default model (plan_model.hpp).
#include "core/plan_model.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace antumbra::core::plan {

namespace {

// Read with exceptions off: a malformed file is a message, never a throw across the ABI.
bool number_at(const nlohmann::json& j, const char* key, double& out) {
    auto it = j.find(key);
    if (it == j.end() || !it->is_number()) return false;
    out = it->get<double>();
    return std::isfinite(out);
}

// What is wrong with an entry's optional measured values, or NULL: each, when present, a
// number in its range.
const char* optional_out_of_range(const nlohmann::json& e) {
    double v = 0.0;
    if (e.contains("cached_ratio") && !(number_at(e, "cached_ratio", v) && v > 0.0))
        return ".cached_ratio is not a positive number";
    if (e.contains("misclassified") && !(number_at(e, "misclassified", v) && v >= 0.0 && v <= 1.0))
        return ".misclassified is not a fraction in [0, 1]";
    if (e.contains("mae") && !(number_at(e, "mae", v) && v >= 0.0 && v <= 1.0))
        return ".mae is not a mean absolute error in [0, 1]";
    return nullptr;
}

}  // namespace

bool light_type_from_name(const std::string& name, uint32_t& type) {
    static const struct {
        const char* name;
        uint32_t type;
    } table[] = {{"directional", ANTUMBRA_LIGHT_DIRECTIONAL}, {"spot", ANTUMBRA_LIGHT_SPOT},
                 {"point", ANTUMBRA_LIGHT_POINT},             {"rect", ANTUMBRA_LIGHT_AREA_RECT},
                 {"area", ANTUMBRA_LIGHT_AREA_RECT},          {"disc", ANTUMBRA_LIGHT_AREA_DISC},
                 {"sphere", ANTUMBRA_LIGHT_AREA_SPHERE},      {"ao", ANTUMBRA_LIGHT_NONE}};
    for (const auto& e : table)
        if (name == e.name) {
            type = e.type;
            return true;
        }
    return false;
}

const char* light_type_key(uint32_t type) {
    switch (type) {
    case ANTUMBRA_LIGHT_DIRECTIONAL: return "directional";
    case ANTUMBRA_LIGHT_SPOT: return "spot";
    case ANTUMBRA_LIGHT_POINT: return "point";
    case ANTUMBRA_LIGHT_AREA_RECT: return "rect";
    case ANTUMBRA_LIGHT_AREA_DISC: return "disc";
    case ANTUMBRA_LIGHT_AREA_SPHERE: return "sphere";
    case ANTUMBRA_LIGHT_NONE: return "ao";
    default: return "unknown";
    }
}

std::string load_calibration(const std::string& path, Model& out, bool& not_found) {
    not_found = false;
    std::ifstream file(path);
    if (!file) {
        not_found = true;
        return "cannot open '" + path + "'";
    }
    std::stringstream text;
    text << file.rdbuf();
    const nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
    if (j.is_discarded() || !j.is_object()) return "'" + path + "' is not JSON (an object)";
    auto format = j.find("format");
    if (format == j.end() || !format->is_string() || format->get<std::string>() != "antumbra-calibration/1")
        return "'" + path + "': format is not \"antumbra-calibration/1\"";
    Model m;
    m.source = path;
    if (!number_at(j, "unshadowed_ms", m.unshadowed_ms) || !(m.unshadowed_ms > 0.0))
        return "'" + path + "': unshadowed_ms is missing or not a positive number";
    auto list = j.find("techniques");
    if (list == j.end() || !list->is_array()) return "'" + path + "': techniques is not an array";
    for (size_t i = 0; i < list->size(); ++i) {
        const nlohmann::json& e = (*list)[i];
        const std::string at = "'" + path + "': techniques[" + std::to_string(i) + "]";
        if (!e.is_object()) return at + " is not an object";
        ModelEntry entry;
        entry.calibrated = true;
        auto name = e.find("technique");
        if (name == e.end() || !name->is_string()) return at + ".technique is missing";
        entry.technique = name->get<std::string>();
        auto light = e.find("light");
        if (light == e.end() || !light->is_string() || !light_type_from_name(light->get<std::string>(), entry.light_type))
            return at + ".light is not one of directional, spot, point, rect, disc, sphere, ao";
        if (!number_at(e, "cost_ratio", entry.cost_ratio) || !(entry.cost_ratio > 0.0))
            return at + ".cost_ratio is missing or not positive";
        // Optional, but when present each must be a number in its range: a negative error
        // would rank a technique above an exact one, and a value of the wrong type (a
        // string, null) must not silently read as "unknown".
        if (const char* wrong = optional_out_of_range(e)) return at + wrong;
        double v;
        if (number_at(e, "cached_ratio", v)) entry.cached_ratio = v;
        if (number_at(e, "misclassified", v)) entry.misclassified = v;
        if (number_at(e, "mae", v)) entry.mae = v;
        if (number_at(e, "penumbra_screen", v)) {
            if (!(v >= 0.0)) return at + ".penumbra_screen is negative";
            entry.penumbra_screen = v;
        }
        if (number_at(e, "mae_per_coverage", v)) {
            if (!(v >= 0.0)) return at + ".mae_per_coverage is negative";
            entry.mae_per_coverage = v;
        }
        auto params = e.find("params");
        if (params != e.end()) {
            if (!params->is_object()) return at + ".params is not an object";
            for (auto it = params->begin(); it != params->end(); ++it) {
                if (!it->is_number()) return at + ".params." + it.key() + " is not a number";
                entry.params.push_back({it.key(), it->get<double>()});
            }
        }
        m.entries.push_back(std::move(entry));
    }
    out = std::move(m);
    return "";
}

ModelEntry default_entry(const antumbra_plugin_api& api, uint32_t light_type) {
    ModelEntry e;
    e.technique = api.name;
    e.light_type = light_type;
    if (api.flags & ANTUMBRA_TECHNIQUE_EXACT) {
        e.cost_ratio = 6.0;  // volumes-class fill rate (docs/benchmarks.md: 3-15x)
        e.misclassified = 0.0;
        e.mae = 0.0;
    } else if (api.param_count == 0) {
        // Nothing to tune and no claim of exactness: no accuracy credit without measurement
        // (this is what keeps a lit-everything control technique from being "cheapest").
        e.cost_ratio = 1.0;
    } else if (api.flags & ANTUMBRA_TECHNIQUE_FRACTIONAL) {
        e.cost_ratio = 3.0;
        e.misclassified = 0.005;
        e.mae = 0.02;
        if (light_type >= ANTUMBRA_LIGHT_AREA_RECT && light_type <= ANTUMBRA_LIGHT_AREA_SPHERE) {
            e.penumbra_screen = kDefaultPenumbraScreen;
            e.mae_per_coverage = kDefaultMaePerCoverage;
            e.mae = kDefaultPenumbraScreen * kDefaultMaePerCoverage;
        }
    } else {
        e.cost_ratio = 1.7;  // the thesis's 1024 shadow map
        e.misclassified = 0.001;
        e.mae = 0.001;
    }
    e.cached_ratio = 1.0 + 0.25 * (e.cost_ratio - 1.0);
    return e;
}

namespace {

// The values a sample-count parameter declares besides its default: its sweep values, its
// minimum and maximum, inside its range, whole numbers for an integer.
std::vector<double> declared_values(const antumbra_param_info& p) {
    std::vector<double> v(p.sweep_values, p.sweep_values + (p.sweep_values ? p.sweep_count : 0));
    v.push_back(p.min_value);
    v.push_back(p.max_value);
    std::vector<double> out;
    for (double x : v) {
        if (p.type == ANTUMBRA_PARAM_INT) x = std::round(x);
        if (!(x >= p.min_value && x <= p.max_value) || x == p.default_value) continue;
        if (std::find(out.begin(), out.end(), x) == out.end()) out.push_back(x);
    }
    std::sort(out.begin(), out.end());
    return out;
}

ModelEntry scaled_along(const ModelEntry& base, const antumbra_param_info& p, double value) {
    ModelEntry e = base;
    e.extrapolated = true;
    e.params = {{p.name, value}};
    const double ratio = value / p.default_value;
    const double error_scale = ratio >= 1.0
                                   ? std::max(kMoreSamplesErrorFloor, std::pow(ratio, -kMoreSamplesErrorExponent))
                                   : std::pow(1.0 / ratio, kFewerSamplesErrorExponent);
    if (e.misclassified >= 0.0) e.misclassified = std::min(1.0, e.misclassified * error_scale);
    if (e.mae >= 0.0) e.mae = std::min(1.0, e.mae * error_scale);
    if (e.mae_per_coverage >= 0.0) e.mae_per_coverage *= error_scale;
    e.cost_ratio = 1.0 + (base.cost_ratio - 1.0) *
                             std::pow(ratio, ratio >= 1.0 ? kSampleCountCostExponent : kFewerSamplesCostExponent);
    e.cached_ratio = 1.0 + 0.25 * (e.cost_ratio - 1.0);
    return e;
}

}  // namespace

std::vector<ModelEntry> default_entries(const antumbra_plugin_api& api, uint32_t light_type) {
    std::vector<ModelEntry> out{default_entry(api, light_type)};
    // Only a technique whose default has a known error can be moved along a sample count
    // (a control's unknown error stays unknown; an exact technique has nothing to gain).
    const ModelEntry base = out.front();  // a copy: out grows below
    const bool known = base.misclassified >= 0.0 && base.mae >= 0.0;
    if (!known || (api.flags & ANTUMBRA_TECHNIQUE_EXACT)) return out;
    for (uint32_t i = 0; i < api.param_count; ++i) {
        const antumbra_param_info& p = api.params[i];
        if (!(p.flags & ANTUMBRA_PARAM_SAMPLE_COUNT) || !(p.default_value > 0.0) ||
            (p.type != ANTUMBRA_PARAM_INT && p.type != ANTUMBRA_PARAM_FLOAT))
            continue;
        for (double v : declared_values(p))
            if (v > 0.0) out.push_back(scaled_along(base, p, v));
    }
    return out;
}

}  // namespace antumbra::core::plan
