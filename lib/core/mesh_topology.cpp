// Edge adjacency with multiplicities, derived once per mesh at registration.
//
// Vertices are welded by exact position first: files split vertices along normal or UV
// seams, and a closed surface must not look open to a silhouette technique because of it.
#include "core/internal.hpp"

#include <algorithm>
#include <unordered_map>

namespace antumbra::core {

namespace {

struct PositionKey {
    uint32_t x, y, z;
    bool operator==(const PositionKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct PositionHash {
    size_t operator()(const PositionKey& k) const {
        uint64_t h = 1469598103934665603ull;
        for (uint32_t v : {k.x, k.y, k.z}) h = (h ^ v) * 1099511628211ull;
        return static_cast<size_t>(h);
    }
};

uint32_t float_bits(float f) {
    if (f == 0.0f) f = 0.0f;  // -0 and +0 are the same point
    uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

}  // namespace

void build_topology(Mesh& mesh) {
    const size_t vertex_count = mesh.positions.size() / 3;
    std::vector<uint32_t> weld(vertex_count);
    {
        std::unordered_map<PositionKey, uint32_t, PositionHash> first;
        first.reserve(vertex_count);
        for (size_t v = 0; v < vertex_count; ++v) {
            const PositionKey key{float_bits(mesh.positions[3 * v]),
                                  float_bits(mesh.positions[3 * v + 1]),
                                  float_bits(mesh.positions[3 * v + 2])};
            weld[v] = first.emplace(key, static_cast<uint32_t>(v)).first->second;
        }
    }

    struct EdgeRef {
        uint64_t key;    // (a << 32) | b with a < b, welded vertex indices
        uint32_t face;   // (triangle << 1) | reversed
    };
    const size_t triangle_count = mesh.indices.size() / 3;
    std::vector<EdgeRef> refs;
    refs.reserve(triangle_count * 3);
    uint32_t degenerate = 0;
    for (size_t t = 0; t < triangle_count; ++t) {
        const uint32_t v[3] = {weld[mesh.indices[3 * t]], weld[mesh.indices[3 * t + 1]],
                               weld[mesh.indices[3 * t + 2]]};
        // Zero area: a repeated (welded) vertex or three collinear points, tested exactly.
        bool is_degenerate = v[0] == v[1] || v[1] == v[2] || v[2] == v[0];
        if (!is_degenerate) {
            const float* p0 = &mesh.positions[3 * v[0]];
            const float* p1 = &mesh.positions[3 * v[1]];
            const float* p2 = &mesh.positions[3 * v[2]];
            const double e1[3] = {double(p1[0]) - p0[0], double(p1[1]) - p0[1], double(p1[2]) - p0[2]};
            const double e2[3] = {double(p2[0]) - p0[0], double(p2[1]) - p0[1], double(p2[2]) - p0[2]};
            const double c[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                                 e1[0] * e2[1] - e1[1] * e2[0]};
            is_degenerate = c[0] == 0.0 && c[1] == 0.0 && c[2] == 0.0;
        }
        if (is_degenerate) {
            ++degenerate;
            continue;
        }
        for (int e = 0; e < 3; ++e) {
            const uint32_t a = v[e], b = v[(e + 1) % 3];
            const bool reversed = a > b;
            const uint64_t lo = reversed ? b : a, hi = reversed ? a : b;
            refs.push_back({(lo << 32) | hi, static_cast<uint32_t>((t << 1) | (reversed ? 1u : 0u))});
        }
    }
    std::sort(refs.begin(), refs.end(), [](const EdgeRef& x, const EdgeRef& y) {
        return x.key != y.key ? x.key < y.key : x.face < y.face;
    });

    mesh.edges.clear();
    mesh.edge_faces.clear();
    mesh.edge_faces.reserve(refs.size());
    uint32_t boundary = 0, nonmanifold = 0;
    bool inconsistent = false;
    for (size_t i = 0; i < refs.size();) {
        size_t j = i;
        while (j < refs.size() && refs[j].key == refs[i].key) ++j;
        const uint32_t count = static_cast<uint32_t>(j - i);
        const uint32_t first = static_cast<uint32_t>(mesh.edge_faces.size());
        int winding_sum = 0;
        for (size_t k = i; k < j; ++k) {
            mesh.edge_faces.push_back(refs[k].face);
            winding_sum += (refs[k].face & 1u) ? -1 : 1;
        }
        mesh.edges.push_back(static_cast<uint32_t>(refs[i].key >> 32));
        mesh.edges.push_back(static_cast<uint32_t>(refs[i].key & 0xFFFFFFFFu));
        mesh.edges.push_back(first);
        mesh.edges.push_back(count);
        if (count == 1) ++boundary;
        else if (count > 2) ++nonmanifold;
        else if (winding_sum != 0) inconsistent = true;
        i = j;
    }

    antumbra_mesh_data& d = mesh.data;
    d.edge_count = static_cast<uint32_t>(mesh.edges.size() / 4);
    d.edge_face_count = static_cast<uint32_t>(mesh.edge_faces.size());
    d.boundary_edge_count = boundary;
    d.nonmanifold_edge_count = nonmanifold;
    d.degenerate_triangle_count = degenerate;
    d.flags = 0;
    if (boundary) d.flags |= ANTUMBRA_MESH_HAS_BOUNDARY;
    if (nonmanifold) d.flags |= ANTUMBRA_MESH_NON_MANIFOLD;
    if (inconsistent) d.flags |= ANTUMBRA_MESH_INCONSISTENT_WINDING;
    if (degenerate) d.flags |= ANTUMBRA_MESH_HAS_DEGENERATE;
    if (!boundary && !nonmanifold && !inconsistent && d.edge_count > 0) d.flags |= ANTUMBRA_MESH_CLOSED;
}

}  // namespace antumbra::core
