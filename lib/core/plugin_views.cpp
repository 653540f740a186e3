#include "core/plugin_views.hpp"

#include <cstring>

namespace antumbra::core {

// The version-1 layouts, frozen here in numbers: the views must keep them (a version-1
// plugin reads them through these offsets). x86-64 / AArch64 LP64 sizes.
static_assert(sizeof(antumbra_plugin_light_desc) == 120 && offsetof(antumbra_plugin_light_desc, size) == 104);
static_assert(sizeof(antumbra_plugin_light) == 136 && offsetof(antumbra_plugin_light, generation) == 128);
static_assert(sizeof(antumbra_plugin_frame) == 312 && offsetof(antumbra_plugin_frame, output_texture) == 304);
static_assert(sizeof(antumbra_plugin_stats) == 944 && offsetof(antumbra_plugin_stats, passes) == 48);
static_assert(sizeof(antumbra_plugin_pass_stats) == 56);
static_assert(sizeof(v1::Call) == 40);

antumbra_plugin_light plugin_light(const antumbra_light_desc& d, uint32_t id, uint64_t generation) {
    antumbra_plugin_light v{};
    v.desc.struct_size = sizeof v.desc;
    v.desc.type = d.type;
    v.desc.flags = d.flags;
    v.desc.reserved = 0;
    std::memcpy(v.desc.position, d.position, sizeof v.desc.position);
    std::memcpy(v.desc.direction, d.direction, sizeof v.desc.direction);
    std::memcpy(v.desc.up, d.up, sizeof v.desc.up);
    v.desc.range = d.range;
    v.desc.spot_angle = d.spot_angle;
    std::memcpy(v.desc.size, d.size, sizeof v.desc.size);
    v.id = id;
    v.generation = generation;
    return v;
}

antumbra_plugin_frame plugin_frame(const antumbra_frame_desc& f) {
    antumbra_plugin_frame v{};
    v.struct_size = sizeof v;
    v.depth_range = f.depth_range;
    std::memcpy(v.view, f.view, sizeof v.view);
    std::memcpy(v.projection, f.projection, sizeof v.projection);
    std::memcpy(v.viewport, f.viewport, sizeof v.viewport);
    v.depth_texture = f.depth_texture;
    v.normal_texture = f.normal_texture;
    v.normal_encoding = f.normal_encoding;
    v.stencil_mask = f.stencil_mask;
    v.depth_stencil = f.depth_stencil;
    v.output_texture = f.output_texture;
    return v;
}

antumbra_plugin_stats plugin_stats(const antumbra_stats& host) {
    antumbra_plugin_stats v{};
    v.struct_size = sizeof v;
    v.flags = host.flags;
    return v;
}

void copy_stats(const antumbra_plugin_stats& from, antumbra_stats& to) {
    const uint32_t size = to.struct_size, flags = to.flags;
    std::memset(&to, 0, sizeof to);
    to.struct_size = size;
    to.flags = flags;
    to.pass_count = from.pass_count;
    to.draw_calls = from.draw_calls;
    to.samples_passed = from.samples_passed;
    to.gpu_memory_bytes = from.gpu_memory_bytes;
    to.gpu_ms = from.gpu_ms;
    to.cached = from.cached;
    static_assert(ANTUMBRA_MAX_PASSES >= ANTUMBRA_PLUGIN_MAX_PASSES);
    for (uint32_t i = 0; i < ANTUMBRA_PLUGIN_MAX_PASSES; ++i) {
        const antumbra_plugin_pass_stats& p = from.passes[i];
        antumbra_pass_stats& q = to.passes[i];
        static_assert(sizeof q.name == sizeof p.name);
        std::memcpy(q.name, p.name, sizeof q.name);
        q.name[sizeof q.name - 1] = '\0';
        q.gpu_ms = p.gpu_ms;
        q.samples_passed = p.samples_passed;
        q.draw_calls = p.draw_calls;
        q.primitives = p.primitives;
    }
}

}  // namespace antumbra::core
