// The plugin side of interface-version negotiation, shared by every plugin's entry point.
#pragma once

#include <antumbra/plugin.h>

namespace antumbra::plugin {

// The oldest interface version a plugin built on lib/plugin speaks: its calls carry
// parameter ids and the frozen views of version 2 (the loader still drives version-1
// plugins built against the old header; see tests/abi/v1).
constexpr uint32_t kPluginInterfaceMin = 2;

// Picks the newest interface version both sides speak (this plugin speaks
// [kPluginInterfaceMin, ANTUMBRA_PLUGIN_INTERFACE_CURRENT]) and copies `table` into `api`. Returns ANTUMBRA_ERROR_INCOMPATIBLE, with api->interface_version set to the
// newest version the plugin speaks, when the ranges do not meet.
antumbra_status negotiate(const antumbra_loader_info* loader, antumbra_plugin_api* api,
                          const antumbra_plugin_api& table);

}  // namespace antumbra::plugin
