#include "plugin/negotiation.hpp"

namespace antumbra::plugin {

antumbra_status negotiate(const antumbra_loader_info* loader, antumbra_plugin_api* api,
                          const antumbra_plugin_api& table) {
    if (!loader || !api || loader->struct_size < sizeof(antumbra_loader_info) ||
        api->struct_size < sizeof(antumbra_plugin_api))
        return ANTUMBRA_ERROR_INVALID_ARGUMENT;
    const uint32_t lo = loader->min_interface_version > ANTUMBRA_PLUGIN_INTERFACE_MIN
                            ? loader->min_interface_version
                            : ANTUMBRA_PLUGIN_INTERFACE_MIN;
    const uint32_t hi = loader->max_interface_version < ANTUMBRA_PLUGIN_INTERFACE_CURRENT
                            ? loader->max_interface_version
                            : ANTUMBRA_PLUGIN_INTERFACE_CURRENT;
    if (lo > hi) {
        api->interface_version = ANTUMBRA_PLUGIN_INTERFACE_CURRENT;
        return ANTUMBRA_ERROR_INCOMPATIBLE;
    }
    const uint32_t size = api->struct_size;
    *api = table;
    api->struct_size = size;
    api->interface_version = hi;
    return ANTUMBRA_OK;
}

}  // namespace antumbra::plugin
