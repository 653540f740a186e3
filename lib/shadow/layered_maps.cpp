#include "shadow/layered_maps.hpp"

#include <memory>

namespace antumbra::shadow {

namespace {

// The array that already holds every map of `group` as distinct layers, else nullptr.
std::shared_ptr<ShadowMapArray> shared_array(const std::vector<const LayeredMapDraw*>& group) {
    ShadowMapArray* array = group.front()->map->array();
    if (!array) return nullptr;
    std::vector<bool> seen(size_t(array->layers()), false);
    for (const LayeredMapDraw* d : group) {
        const ShadowMap2D& m = *d->map;
        if (m.array() != array || m.resolution() != array->resolution() || m.format() != array->format())
            return nullptr;
        if (seen[size_t(m.layer())]) return nullptr;
        seen[size_t(m.layer())] = true;
    }
    // Recover the owning pointer from a map of the group (all share it).
    return group.front()->map->shared_array();
}

}  // namespace

int render_layered(const GladGLContext& gl, const antumbra_scene_data& scene,
                   const std::vector<LayeredMapDraw>& draws, const BiasSettings& bias, gl::PassProfiler& profiler,
                   std::string& error) {
    int passes = 0;
    for (const bool ortho : {false, true}) {
        std::vector<const LayeredMapDraw*> group;
        for (const LayeredMapDraw& d : draws)
            if ((d.light->projection == LightProjection::orthographic) == ortho) group.push_back(&d);
        if (group.empty()) continue;
        if (group.size() == 1) {
            const LayeredMapDraw& d = *group.front();
            d.map->render(gl, scene, *d.light, bias, profiler, d.may_cast);
            ++passes;
            continue;
        }
        std::shared_ptr<ShadowMapArray> array = shared_array(group);
        if (!array) {
            const ShadowMap2D& first = *group.front()->map;
            array = std::make_shared<ShadowMapArray>();
            if (!array->ensure(gl, first.resolution(), int(group.size()), first.format(), error)) return -1;
            for (size_t i = 0; i < group.size(); ++i)
                if (!group[i]->map->use_layer(gl, array, int(i), error)) return -1;
        }
        std::vector<ShadowMapArray::LayerDraw> layers;
        layers.reserve(group.size());
        for (const LayeredMapDraw* d : group) layers.push_back({d->map->layer(), d->light, d->may_cast});
        // As ShadowMap2D::render: an orthographic map keeps casters nearer than its near
        // plane by clamping their depth ("pancaking").
        if (ortho) gl.Enable(GL_DEPTH_CLAMP);
        else gl.Disable(GL_DEPTH_CLAMP);
        array->render_layers(gl, scene, layers, bias, profiler, false);
        ++passes;
    }
    return passes;
}

}  // namespace antumbra::shadow
