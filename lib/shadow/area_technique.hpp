// What every area-light technique (arealight, pcss) declares about itself, written once:
// rect, disc and sphere lights, a fractional visibility mask that reads the host's normals,
// and the leading map parameters (storage and bias; each filters in its own way).
#pragma once

#include "shadow/params.hpp"

#include "plugin/technique_base.hpp"

#include <vector>

namespace antumbra::shadow {

// The first kMapParamCount parameters of common_params(defaults); the technique appends its own.
std::vector<antumbra_param_info> area_map_params(const ParamDefaults& defaults);

// The plugin description of an area-light technique. The strings and `params` must live as
// long as the plugin (string literals and a function-local static do).
plugin::Description area_light_description(const char* name, const char* description, const char* version,
                                           plugin::ParamList params);

}  // namespace antumbra::shadow
