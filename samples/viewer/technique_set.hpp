// Every technique the loaded plugins offer, as the interface shows it: what each declares
// (light types, output, exactness, needs) and its parameters, read from the plugin's
// descriptions only, so the viewer holds no technique-specific code.
#pragma once

#include <antumbra/antumbra.h>

#include <string>
#include <vector>

namespace viewer {

struct TechniqueEntry {
    antumbra_plugin* plugin = nullptr;
    antumbra_technique* handle = nullptr;
    antumbra_technique_info info{};          // strings live as long as the context
    std::vector<antumbra_param_info> params;  // in the plugin's order
    std::string last_error;                   // the latest failed call, shown in the interface

    std::string name() const { return info.name; }
    bool ambient_occlusion() const { return info.output == ANTUMBRA_OUTPUT_AMBIENT_OCCLUSION; }
    bool handles(antumbra_light_type type) const { return (info.light_types & ANTUMBRA_LIGHT_BIT(type)) != 0; }
    // Why this technique cannot shadow a light of `type` ("" when it can).
    std::string unsupported_reason(antumbra_light_type type) const;
    // Declared capabilities, one line ("exact, needs stencil; lights: directional spot point").
    std::string capabilities() const;
    double param_value(uint32_t id) const;
    // Every parameter as name=value (enum labels by name), ';'-separated: what --record writes.
    std::string settings() const;
};

// Loads every plugin of the default folder (or ANTUMBRA_PLUGIN_PATH) and creates one
// technique of each. [gl] Destroys them with it.
class TechniqueSet {
public:
    explicit TechniqueSet(antumbra_context* context);
    ~TechniqueSet();
    TechniqueSet(const TechniqueSet&) = delete;
    TechniqueSet& operator=(const TechniqueSet&) = delete;

    std::vector<TechniqueEntry>& all() { return entries_; }
    const std::vector<TechniqueEntry>& all() const { return entries_; }
    // Index of the technique called `name`, or -1.
    int find(const std::string& name) const;

private:
    std::vector<TechniqueEntry> entries_;
};

const char* light_type_label(antumbra_light_type type);

}  // namespace viewer
