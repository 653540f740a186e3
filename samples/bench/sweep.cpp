#include "sweep.hpp"

#include <algorithm>
#include <cstdio>

namespace bench {

namespace {

std::string value_text(const antumbra_param_info& p, double v) {
    if (p.type == ANTUMBRA_PARAM_ENUM && v >= 0 && v < p.enum_count) return p.enum_labels[size_t(v)];
    if (p.type == ANTUMBRA_PARAM_BOOL) return v != 0 ? "on" : "off";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

std::vector<antumbra_param_info> describe(antumbra_plugin* plugin) {
    antumbra_technique_info info{};
    info.struct_size = sizeof info;
    antumbra_plugin_get_info(plugin, &info);
    std::vector<antumbra_param_info> out;
    for (uint32_t i = 0; i < info.param_count; ++i) {
        antumbra_param_info p{};
        p.struct_size = sizeof p;
        if (antumbra_plugin_get_param_info(plugin, i, &p) == ANTUMBRA_OK) out.push_back(p);
    }
    return out;
}

Configuration make(antumbra_plugin* plugin, const std::vector<antumbra_param_info>& params,
                   const std::vector<double>& values) {
    antumbra_technique_info info{};
    info.struct_size = sizeof info;
    antumbra_plugin_get_info(plugin, &info);
    Configuration c;
    c.plugin = plugin;
    c.technique = info.name;
    for (size_t i = 0; i < params.size(); ++i) {
        const bool is_default = values[i] == params[i].default_value;
        c.params.push_back({params[i].id, params[i].name, values[i], value_text(params[i], values[i]), is_default});
        c.is_default = c.is_default && is_default;
    }
    return c;
}

}  // namespace

std::string Configuration::label() const {
    std::string s;
    for (const ParamValue& p : params)
        if (!p.is_default) s += (s.empty() ? "" : " ") + p.name + "=" + p.text;
    return s.empty() ? "defaults" : s;
}

std::vector<Configuration> configurations(antumbra_plugin* plugin, SweepMode mode,
                                          const std::vector<std::string>& only) {
    const std::vector<antumbra_param_info> params = describe(plugin);
    std::vector<double> defaults;
    for (const auto& p : params) defaults.push_back(p.default_value);
    std::vector<Configuration> out{make(plugin, params, defaults)};

    // An entry of `only` names a parameter of any technique ("counting") or of one
    // ("hybrid.classify").
    const std::string technique = out.front().technique;
    auto named = [&](const char* param) {
        return std::find(only.begin(), only.end(), param) != only.end() ||
               std::find(only.begin(), only.end(), technique + "." + param) != only.end();
    };
    // A bool the plugin does not declare swept (a switch whose mask should not change:
    // reach_bound, caster_culling, face_culling) is still tried both ways, so its accuracy
    // against the reference is measured too: toggled alone from the defaults, and combined
    // with the others only when --sweep names it.
    static const double kBoth[2] = {0.0, 1.0};
    std::vector<std::pair<const double*, uint32_t>> values(params.size(), {nullptr, 0});
    std::vector<size_t> swept, toggled;
    for (size_t i = 0; i < params.size(); ++i) {
        const antumbra_param_info& p = params[i];
        if (!only.empty() && !named(p.name)) continue;
        if ((p.flags & ANTUMBRA_PARAM_SWEEP) && p.sweep_count > 0) {
            values[i] = {p.sweep_values, p.sweep_count};
            swept.push_back(i);
        } else if (p.type == ANTUMBRA_PARAM_BOOL && (mode != SweepMode::Quick || !only.empty())) {
            values[i] = {kBoth, 2};
            (only.empty() ? toggled : swept).push_back(i);
        }
    }
    auto add_toggled = [&] {
        for (size_t i : toggled) {
            std::vector<double> v = defaults;
            v[i] = defaults[i] != 0.0 ? 0.0 : 1.0;
            out.push_back(make(plugin, params, v));
        }
    };

    if (mode == SweepMode::Full) {
        // Every combination of the swept parameters' values.
        std::vector<size_t> digit(swept.size(), 0);
        while (!swept.empty()) {
            std::vector<double> v = defaults;
            bool all_default = true;
            for (size_t k = 0; k < swept.size(); ++k) {
                v[swept[k]] = values[swept[k]].first[digit[k]];
                all_default = all_default && v[swept[k]] == defaults[swept[k]];
            }
            if (!all_default) out.push_back(make(plugin, params, v));
            size_t k = 0;
            while (k < swept.size() && ++digit[k] == values[swept[k]].second) digit[k++] = 0;
            if (k == swept.size()) break;
        }
        add_toggled();
        return out;
    }
    for (size_t i : swept) {
        for (uint32_t s = 0; s < values[i].second; ++s) {
            if (values[i].first[s] == params[i].default_value) continue;
            std::vector<double> v = defaults;
            v[i] = values[i].first[s];
            out.push_back(make(plugin, params, v));
            if (mode == SweepMode::Quick) break;  // one non-default value per parameter
        }
    }
    add_toggled();
    return out;
}

}  // namespace bench
