// The frozen plugin-side views (plugin.h) filled from the host's growable structs
// (antumbra.h), and the version-1 call layout older plugins were compiled against. This
// file is the one place that knows both sides: a host struct that grows changes the
// copies here, never what a compiled plugin reads.
#pragma once

#include <antumbra/antumbra.h>
#include <antumbra/plugin.h>

namespace antumbra::core {

// The view of a validated (normalized) light description.
antumbra_plugin_light plugin_light(const antumbra_light_desc& desc, uint32_t id, uint64_t generation);

// The view of a validated frame.
antumbra_plugin_frame plugin_frame(const antumbra_frame_desc& frame);

// A zeroed stats view that asks for what the host's stats ask for.
antumbra_plugin_stats plugin_stats(const antumbra_stats& host);

// Copies what the plugin reported into the host's stats (zeroing what it did not report).
void copy_stats(const antumbra_plugin_stats& from, antumbra_stats& to);

// Interface version 1 (library 0.1): antumbra_call carried the host structs themselves,
// whose layouts then were exactly those of the version-2 views. A version-1 plugin gets
// this call, pointing at the same views.
namespace v1 {
struct Call {
    const antumbra_scene_data* scene;
    const antumbra_plugin_light* light;   // was antumbra_light_data {antumbra_light_desc desc; ...}
    const antumbra_plugin_frame* frame;   // was antumbra_frame_desc
    antumbra_plugin_stats* stats;         // was antumbra_stats
    const double* params;
};
// The plugin table of version 1 ended at render: no get_extension.
constexpr size_t kApiSize = offsetof(antumbra_plugin_api, get_extension);
}  // namespace v1

}  // namespace antumbra::core
