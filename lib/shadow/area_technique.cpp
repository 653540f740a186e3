#include "shadow/area_technique.hpp"

#include "shadow/area_light.hpp"

namespace antumbra::shadow {

std::vector<antumbra_param_info> area_map_params(const ParamDefaults& defaults) {
    std::vector<antumbra_param_info> params = common_params(defaults);
    params.resize(kMapParamCount);
    return params;
}

plugin::Description area_light_description(const char* name, const char* description, const char* version,
                                           plugin::ParamList params) {
    return {name,
            description,
            version,
            kAreaLightTypes,
            ANTUMBRA_OUTPUT_VISIBILITY,
            ANTUMBRA_TECHNIQUE_USES_NORMALS | ANTUMBRA_TECHNIQUE_FRACTIONAL,
            params};
}

}  // namespace antumbra::shadow
