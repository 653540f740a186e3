// The plugin side of interface-version negotiation, shared by every plugin's entry point.
#pragma once

#include <antumbra/plugin.h>

namespace antumbra::plugin {

// Picks the newest interface version both sides speak (this plugin speaks
// [ANTUMBRA_PLUGIN_INTERFACE_MIN, ANTUMBRA_PLUGIN_INTERFACE_CURRENT]) and copies `table`
// into `api`. Returns ANTUMBRA_ERROR_INCOMPATIBLE, with api->interface_version set to the
// newest version the plugin speaks, when the ranges do not meet.
antumbra_status negotiate(const antumbra_loader_info* loader, antumbra_plugin_api* api,
                          const antumbra_plugin_api& table);

}  // namespace antumbra::plugin
