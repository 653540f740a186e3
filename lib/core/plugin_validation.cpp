// Checking the table a plugin returns, so that a malformed plugin is refused with a
// message at load time instead of failing later inside a host's frame.
#include "core/internal.hpp"

#include <set>

namespace antumbra::core {

namespace {

bool is_identifier(const char* s) {
    if (!s || !*s) return false;
    for (const char* c = s; *c; ++c)
        if (!((*c >= 'a' && *c <= 'z') || (*c >= '0' && *c <= '9') || *c == '_')) return false;
    return true;
}

bool is_integer(double v) { return std::isfinite(v) && std::floor(v) == v; }

std::string check_param(const antumbra_param_info& p) {
    const std::string who = std::string("parameter '") + (p.name ? p.name : "(null)") + "': ";
    if (p.struct_size != sizeof(antumbra_param_info))
        return who + "struct_size is " + std::to_string(p.struct_size) + ", expected " +
               std::to_string(sizeof(antumbra_param_info));
    if (!is_identifier(p.name)) return who + "name must be a non-empty [a-z0-9_] identifier";
    if (!std::isfinite(p.min_value) || !std::isfinite(p.max_value) || !std::isfinite(p.default_value))
        return who + "min, max and default must be finite";
    if (p.min_value > p.max_value) return who + "min is greater than max";
    if (p.default_value < p.min_value || p.default_value > p.max_value)
        return who + "default " + std::to_string(p.default_value) + " is outside [" +
               std::to_string(p.min_value) + ", " + std::to_string(p.max_value) + "]";
    switch (p.type) {
    case ANTUMBRA_PARAM_BOOL:
        if (p.min_value != 0.0 || p.max_value != 1.0) return who + "a bool's range must be [0, 1]";
        [[fallthrough]];
    case ANTUMBRA_PARAM_INT:
        if (!is_integer(p.min_value) || !is_integer(p.max_value) || !is_integer(p.default_value))
            return who + "integer parameter with non-integer bounds or default";
        break;
    case ANTUMBRA_PARAM_FLOAT: break;
    case ANTUMBRA_PARAM_ENUM:
        if (p.enum_count == 0 || !p.enum_labels) return who + "an enum needs enum_count labels";
        for (uint32_t i = 0; i < p.enum_count; ++i)
            if (!p.enum_labels[i] || !*p.enum_labels[i]) return who + "empty enum label";
        if (p.min_value != 0.0 || p.max_value != double(p.enum_count - 1) ||
            !is_integer(p.default_value))
            return who + "an enum's range must be [0, enum_count - 1]";
        break;
    default: return who + "unknown type " + std::to_string(p.type);
    }
    if (p.sweep_count > 0 && !p.sweep_values) return who + "sweep_count without sweep_values";
    for (uint32_t i = 0; i < p.sweep_count; ++i)
        if (!(p.sweep_values[i] >= p.min_value && p.sweep_values[i] <= p.max_value))
            return who + "sweep value " + std::to_string(p.sweep_values[i]) + " is out of range";
    return {};
}

}  // namespace

std::string validate_plugin_api(const antumbra_plugin_api& api, uint32_t, uint32_t) {
    if (!is_identifier(api.name)) return "name must be a non-empty [a-z0-9_] identifier";
    if (!api.create || !api.destroy || !api.set_param || !api.prepare || !api.render)
        return "a function of the table is NULL (create, destroy, set_param, prepare and render "
               "are all required)";
    if (api.output != ANTUMBRA_OUTPUT_VISIBILITY && api.output != ANTUMBRA_OUTPUT_AMBIENT_OCCLUSION)
        return "unknown output kind " + std::to_string(api.output);
    const uint32_t known_lights = (1u << ANTUMBRA_LIGHT_TYPE_COUNT) - 1u;
    if (api.light_types == 0 || (api.light_types & ~known_lights))
        return "light_types must name at least one known light type and no unknown bits";
    const bool ao = api.output == ANTUMBRA_OUTPUT_AMBIENT_OCCLUSION;
    if (ao != (api.light_types == ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_NONE)))
        return "ambient-occlusion techniques declare exactly ANTUMBRA_LIGHT_NONE, others do not";
    const uint32_t known_flags = ANTUMBRA_TECHNIQUE_EXACT | ANTUMBRA_TECHNIQUE_NEEDS_STENCIL |
                                 ANTUMBRA_TECHNIQUE_NEEDS_NORMALS | ANTUMBRA_TECHNIQUE_USES_NORMALS |
                                 ANTUMBRA_TECHNIQUE_FRACTIONAL;
    if (api.flags & ~known_flags) return "unknown technique flags";
    if (api.param_count > 0 && !api.params) return "param_count > 0 but params is NULL";
    std::set<uint32_t> ids;
    std::set<std::string> names;
    for (uint32_t i = 0; i < api.param_count; ++i) {
        const std::string problem = check_param(api.params[i]);
        if (!problem.empty()) return problem;
        if (!ids.insert(api.params[i].id).second)
            return "parameter id " + std::to_string(api.params[i].id) + " is used twice";
        if (!names.insert(api.params[i].name).second)
            return std::string("parameter name '") + api.params[i].name + "' is used twice";
    }
    return {};
}

}  // namespace antumbra::core
