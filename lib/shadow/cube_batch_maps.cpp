#include "shadow/cube_batch_maps.hpp"

#include <algorithm>
#include <memory>

namespace antumbra::shadow {

bool cube_maps_need_gathering(const std::vector<const CubeShadowMap*>& maps) {
    if (maps.size() < 2) return false;
    const CubeMapArray* array = maps.front()->array();
    std::vector<int> layers;
    for (const CubeShadowMap* m : maps) {
        if (!array || m->array() != array) return true;
        if (std::find(layers.begin(), layers.end(), m->layer()) != layers.end()) return true;
        layers.push_back(m->layer());
    }
    return false;
}

bool gather_cube_maps(const GladGLContext& gl, const std::vector<CubeShadowMap*>& maps,
                      const std::vector<bool>& queued, gl::PassProfiler& profiler, bool& gathered, std::string& why,
                      std::string& error) {
    gathered = false;
    if (maps.empty()) return true;
    const CubeShadowMap& first = *maps.front();
    auto array = std::make_shared<CubeMapArray>();
    if (!array->allocate(gl, first.resolution(), int(maps.size()), first.format(), why)) return true;
    gathered = true;
    profiler.begin_pass("cube_map_array");
    bool ok = true;
    for (size_t k = 0; k < maps.size() && ok; ++k) {
        const bool copy = !queued[k];
        ok = maps[k]->use_layer(gl, array, int(k), copy, error);
        if (copy) profiler.count_draw(0);
    }
    profiler.end_pass();
    return ok;
}

}  // namespace antumbra::shadow
