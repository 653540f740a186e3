// Per registered mesh, the triangles that cast: every one the library's edge adjacency
// lists, which is every non-degenerate triangle (degenerate ones were left out of it, with
// the exact test the library uses). Built once per mesh from the CPU copy and kept on the
// GPU as a list of triangle ids, so both volume constructions skip exactly the same ones.
#pragma once

#include "gl/objects.hpp"

#include <antumbra/plugin.h>

#include <cstdint>
#include <map>
#include <utility>

namespace antumbra::volumes {

class CastTriangles {
public:
    struct List {
        gl::Buffer triangles;  // uint32 triangle ids
        uint32_t count = 0;
        uint64_t bytes = 0;
    };

    // The list of `mesh` of scene `scene_uid`; builds it on first use. `built` (optional)
    // is set when this call did the work.
    const List& get(const GladGLContext& context, uint64_t scene_uid, const antumbra_mesh_data& mesh,
                    bool* built = nullptr);
    // Drops the lists of `scene_uid`'s meshes that are gone.
    void forget_missing(uint64_t scene_uid, const antumbra_scene_data& scene);
    uint64_t gpu_bytes() const;

private:
    std::map<std::pair<uint64_t, uint32_t>, List> lists_;
};

}  // namespace antumbra::volumes
