#include "technique_set.hpp"

#include "host/antumbra_bridge.hpp"

#include <cmath>
#include <cstdio>

namespace viewer {

const char* light_type_label(antumbra_light_type type) {
    switch (type) {
    case ANTUMBRA_LIGHT_DIRECTIONAL: return "directional";
    case ANTUMBRA_LIGHT_SPOT: return "spot";
    case ANTUMBRA_LIGHT_POINT: return "point";
    case ANTUMBRA_LIGHT_AREA_RECT: return "area rect";
    case ANTUMBRA_LIGHT_AREA_DISC: return "area disc";
    case ANTUMBRA_LIGHT_AREA_SPHERE: return "area sphere";
    default: return "none";
    }
}

std::string TechniqueEntry::unsupported_reason(antumbra_light_type type) const {
    if (ambient_occlusion()) return name() + " computes ambient occlusion, not the shadow of a light";
    if (handles(type)) return "";
    std::string declared;
    for (uint32_t t = ANTUMBRA_LIGHT_DIRECTIONAL; t < ANTUMBRA_LIGHT_TYPE_COUNT; ++t)
        if (handles(t)) declared += std::string(declared.empty() ? "" : ", ") + light_type_label(t);
    return name() + " does not handle " + light_type_label(type) + " lights (it declares " +
           (declared.empty() ? "none" : declared) + "); the light is shown unshadowed";
}

std::string TechniqueEntry::capabilities() const {
    std::string s = ambient_occlusion() ? "ambient occlusion" : "visibility";
    s += (info.flags & ANTUMBRA_TECHNIQUE_EXACT) ? ", exact" : ", approximate";
    if (info.flags & ANTUMBRA_TECHNIQUE_FRACTIONAL) s += ", fractional";
    if (info.flags & ANTUMBRA_TECHNIQUE_NEEDS_STENCIL) s += ", needs stencil";
    if (info.flags & ANTUMBRA_TECHNIQUE_NEEDS_NORMALS) s += ", needs normals";
    else if (info.flags & ANTUMBRA_TECHNIQUE_USES_NORMALS) s += ", uses normals";
    return s;
}

double TechniqueEntry::param_value(uint32_t id) const {
    double v = 0.0;
    if (antumbra_technique_get_param(handle, id, &v) != ANTUMBRA_OK) return std::nan("");
    return v;
}

std::string TechniqueEntry::settings() const {
    std::string s;
    for (const antumbra_param_info& p : params) {
        const double v = param_value(p.id);
        char text[64];
        if (p.type == ANTUMBRA_PARAM_ENUM && v >= 0 && v < p.enum_count)
            std::snprintf(text, sizeof text, "%s", p.enum_labels[size_t(v)]);
        else
            std::snprintf(text, sizeof text, "%.6g", v);
        s += std::string(s.empty() ? "" : ";") + p.name + "=" + text;
    }
    return s;
}

TechniqueSet::TechniqueSet(antumbra_context* context) {
    using antumbra::host::check;
    check(antumbra_plugin_scan(context, nullptr, nullptr), context, "antumbra_plugin_scan");
    for (uint32_t i = 0; i < antumbra_plugin_count(context); ++i) {
        // A plugin that cannot describe itself or make a technique is left out, with its
        // reason, rather than taking the viewer down with it.
        TechniqueEntry e;
        try {
            e.plugin = antumbra_plugin_get(context, i);
            e.info.struct_size = sizeof e.info;
            check(antumbra_plugin_get_info(e.plugin, &e.info), context, "antumbra_plugin_get_info");
            for (uint32_t p = 0; p < e.info.param_count; ++p) {
                antumbra_param_info pi{};
                pi.struct_size = sizeof pi;
                check(antumbra_plugin_get_param_info(e.plugin, p, &pi), context, "antumbra_plugin_get_param_info");
                e.params.push_back(pi);
            }
            check(antumbra_technique_create(context, e.plugin, &e.handle), context, "antumbra_technique_create");
        } catch (const antumbra::host::AntumbraError& error) {
            std::fprintf(stderr, "antumbra-viewer: plugin %u left out: %s\n", i, error.what());
            continue;
        }
        entries_.push_back(std::move(e));
    }
}

TechniqueSet::~TechniqueSet() {
    for (TechniqueEntry& e : entries_) antumbra_technique_destroy(e.handle);
}

int TechniqueSet::find(const std::string& name) const {
    for (size_t i = 0; i < entries_.size(); ++i)
        if (entries_[i].name() == name) return int(i);
    return -1;
}

}  // namespace viewer
