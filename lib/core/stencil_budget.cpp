// Whether the stencil bits a host grants a counting technique are enough for its scene.
//
// A technique flagged NEEDS_STENCIL counts crossings in k granted bits, modulo 2^k
// (docs/volumes.md, point 8): a pixel whose count reaches a non-zero multiple of 2^k reads
// as lit. The count at a pixel is at most the number of caster surfaces the segment from it
// to the light crosses, which the library estimates per mesh once (the layers a ray crosses,
// halved for a closed mesh the light is outside of) and sums over the casting instances; the render goes on, and the host is told through the
// log once per change of (estimate, bits). See antumbra.h, antumbra_frame_desc.stencil_mask.
#include "core/internal.hpp"

#include <algorithm>
#include <cstdio>

namespace antumbra::core {

namespace {

constexpr int kGrid = 32;  // rays per side of a mesh's bounds, per axis

// Counts, for rays parallel to `axis` on a kGrid x kGrid lattice over the mesh's bounds,
// how many triangles each ray crosses (the ray through a cell centre inside the triangle's
// projection), and returns the largest count.
uint32_t layers_along(const Mesh& mesh, int axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const float* lo = mesh.data.bounds_min;
    const float* hi = mesh.data.bounds_max;
    const double su = hi[u] > lo[u] ? kGrid / double(hi[u] - lo[u]) : 0.0;
    const double sv = hi[v] > lo[v] ? kGrid / double(hi[v] - lo[v]) : 0.0;
    std::vector<uint32_t> count(kGrid * kGrid, 0);
    const std::vector<float>& p = mesh.positions;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        double x[3], y[3];
        for (int c = 0; c < 3; ++c) {
            const size_t i = 3 * size_t(mesh.indices[t + c]);
            x[c] = (p[i + u] - lo[u]) * su;  // grid units; cell (i, j) has its centre at i + 0.5
            y[c] = (p[i + v] - lo[v]) * sv;
        }
        const double area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
        if (area == 0.0) continue;  // seen edge-on along this axis: a ray does not cross it
        const int i0 = std::max(0, int(std::floor(std::min({x[0], x[1], x[2]}) - 0.5)));
        const int i1 = std::min(kGrid - 1, int(std::ceil(std::max({x[0], x[1], x[2]}) - 0.5)));
        const int j0 = std::max(0, int(std::floor(std::min({y[0], y[1], y[2]}) - 0.5)));
        const int j1 = std::min(kGrid - 1, int(std::ceil(std::max({y[0], y[1], y[2]}) - 0.5)));
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) {
                // Off the cell centre by an odd fraction: meshes put vertices and edges on
                // round coordinates, and a ray through a shared edge or vertex would count
                // every triangle on it. Strictly inside, either winding.
                const double cx = i + 0.5 + 1.234567e-3, cy = j + 0.5 + 2.345671e-3;
                bool neg = false, pos = false;
                for (int e = 0; e < 3; ++e) {
                    const int f = (e + 1) % 3;
                    const double s = (x[f] - x[e]) * (cy - y[e]) - (y[f] - y[e]) * (cx - x[e]);
                    neg = neg || s <= 0.0;
                    pos = pos || s >= 0.0;
                }
                if (neg != pos) ++count[j * kGrid + i];
            }
    }
    return count.empty() ? 0u : *std::max_element(count.begin(), count.end());
}

}  // namespace

uint32_t estimate_caster_layers(const Mesh& mesh) {
    uint32_t layers = 0;
    for (int axis = 0; axis < 3; ++axis) layers = std::max(layers, layers_along(mesh, axis));
    return layers;
}

uint32_t counting_bits(uint32_t stencil_mask) {
    uint32_t bits = 0;
    while (bits < 32 && (stencil_mask >> bits) & 1u) ++bits;
    return bits;
}

void check_stencil_budget(antumbra_technique& technique, const antumbra_scene& scene,
                          const Light* light, const antumbra_frame_desc& frame,
                          const char* function) {
    const antumbra_plugin_api& api = technique.plugin->api;
    if (!(api.flags & ANTUMBRA_TECHNIQUE_NEEDS_STENCIL)) return;
    if (light && (light->desc.flags & ANTUMBRA_LIGHT_NO_SHADOWS)) return;
    const uint32_t bits = counting_bits(frame.stencil_mask);
    if (bits == 0 || bits >= 32) return;  // none granted is refused by validation
    uint64_t need = 0;
    for (const auto& entry : scene.instances) {
        // A named reference, not a structured binding: C++17 lambdas (clang) cannot capture those.
        const auto& inst = entry.second;
        if (inst.hidden || (inst.data.flags & ANTUMBRA_INSTANCE_NO_CAST)) continue;
        auto mesh = scene.meshes.find(inst.mesh_id);
        if (mesh == scene.meshes.end()) continue;
        Mesh& m = *mesh->second;
        if (!m.caster_layers_known) {
            m.caster_layers = estimate_caster_layers(m);
            m.caster_layers_known = true;
        }
        // A closed mesh with the light outside its box counts only its light-facing
        // crossings, half of a segment's (docs/volumes.md, point 1); with the light inside
        // (a room) every triangle casts.
        const bool light_outside = !light || light->desc.type == ANTUMBRA_LIGHT_DIRECTIONAL ||
                                   [&] {
                                       for (int k = 0; k < 3; ++k)
                                           if (light->desc.position[k] < inst.data.world_min[k] ||
                                               light->desc.position[k] > inst.data.world_max[k])
                                               return true;
                                       return false;
                                   }();
        const bool halves = (m.data.flags & ANTUMBRA_MESH_CLOSED) && light_outside;
        need += halves ? (m.caster_layers + 1) / 2 : m.caster_layers;
    }
    const uint64_t capacity = uint64_t(1) << bits;  // counts 1 .. capacity - 1 read right
    const uint64_t key = need < capacity ? 0 : (need << 6) | bits;
    if (key == technique.stencil_warning_key) return;
    technique.stencil_warning_key = key;
    if (key == 0) return;
    uint32_t enough = bits;
    while (enough < 32 && (uint64_t(1) << enough) <= need) ++enough;
    char mask[16];
    std::snprintf(mask, sizeof mask, "0x%X", frame.stencil_mask);
    technique.context->log(
        ANTUMBRA_LOG_WARNING,
        std::string(function) + ": technique '" + api.name + "' counts in " + std::to_string(bits) +
            " stencil bit" + (bits == 1 ? "" : "s") + " (frame->stencil_mask " + mask +
            "), too few for this scene: its casters may stack " + std::to_string(need) +
            " deep along a light ray, and a count that reaches " + std::to_string(capacity) +
            " reads as lit; grant at least " + std::to_string(enough) + " bits (0x" +
            [&] {
                char b[16];
                std::snprintf(b, sizeof b, "%X", enough >= 32 ? 0xFFFFFFFFu : (1u << enough) - 1u);
                return std::string(b);
            }() + ")");
}

}  // namespace antumbra::core
