#include "plugin/negotiation.hpp"

#include <cstring>

namespace antumbra::plugin {

antumbra_status negotiate(const antumbra_loader_info* loader, antumbra_plugin_api* api,
                          const antumbra_plugin_api& table) {
    if (!loader || !api || loader->struct_size < sizeof(antumbra_loader_info)) return ANTUMBRA_ERROR_INVALID_ARGUMENT;
    const uint32_t lo = loader->min_interface_version > kPluginInterfaceMin ? loader->min_interface_version
                                                                             : kPluginInterfaceMin;
    const uint32_t hi = loader->max_interface_version < ANTUMBRA_PLUGIN_INTERFACE_CURRENT
                            ? loader->max_interface_version
                            : ANTUMBRA_PLUGIN_INTERFACE_CURRENT;
    if (lo > hi) {
        // Only interface_version, present in every version of the table, is written.
        api->interface_version = ANTUMBRA_PLUGIN_INTERFACE_CURRENT;
        return ANTUMBRA_ERROR_INCOMPATIBLE;
    }
    // A loader that speaks version 2 knows the whole version-2 table.
    if (api->struct_size < sizeof(antumbra_plugin_api)) return ANTUMBRA_ERROR_INVALID_ARGUMENT;
    const uint32_t size = api->struct_size;
    std::memcpy(api, &table, sizeof table);  // never beyond what the loader said it has
    api->struct_size = size;
    api->interface_version = hi;
    return ANTUMBRA_OK;
}

}  // namespace antumbra::plugin
