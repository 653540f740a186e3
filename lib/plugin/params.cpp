#include "plugin/params.hpp"

#include <stdexcept>

namespace antumbra::plugin {

double param_value(const antumbra_call& call, uint32_t id) {
    for (uint32_t i = 0; i < call.param_count; ++i)
        if (call.param_ids[i] == id) return call.params[i];
    throw std::out_of_range("the plugin read parameter id " + std::to_string(id) + ", which its table does not declare");
}

namespace {
// The fields every kind of parameter fills; an enum adds its labels.
antumbra_param_info describe(uint32_t id, const char* name, const char* description, antumbra_param_type type,
                             uint32_t flags, double min_value, double max_value, double default_value,
                             Sweep sweep = {}) {
    antumbra_param_info p{};
    p.struct_size = sizeof p;
    p.id = id;
    p.name = name;
    p.description = description;
    p.type = type;
    p.flags = flags;
    p.min_value = min_value;
    p.max_value = max_value;
    p.default_value = default_value;
    p.sweep_values = sweep.values;
    p.sweep_count = sweep.count;
    return p;
}
}  // namespace

antumbra_param_info param_bool(uint32_t id, const char* name, const char* description, bool default_value,
                               uint32_t flags) {
    return describe(id, name, description, ANTUMBRA_PARAM_BOOL, flags, 0, 1, default_value ? 1 : 0);
}

antumbra_param_info param_int(uint32_t id, const char* name, const char* description, int min_value,
                              int max_value, int default_value, uint32_t flags, Sweep sweep) {
    return describe(id, name, description, ANTUMBRA_PARAM_INT, flags, min_value, max_value, default_value, sweep);
}

antumbra_param_info param_float(uint32_t id, const char* name, const char* description, double min_value,
                                double max_value, double default_value, uint32_t flags, Sweep sweep) {
    return describe(id, name, description, ANTUMBRA_PARAM_FLOAT, flags, min_value, max_value, default_value, sweep);
}

antumbra_param_info param_enum(uint32_t id, const char* name, const char* description, Labels labels,
                               uint32_t default_value, uint32_t flags, Sweep sweep) {
    antumbra_param_info p = describe(id, name, description, ANTUMBRA_PARAM_ENUM, flags, 0,
                                     labels.count ? double(labels.count - 1) : 0.0, default_value, sweep);
    p.enum_labels = labels.labels;
    p.enum_count = labels.count;
    return p;
}

}  // namespace antumbra::plugin
