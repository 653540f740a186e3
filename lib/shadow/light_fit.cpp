#include "shadow/light_fit.hpp"

#include "plugin/frame_math.hpp"

namespace antumbra::shadow {

LightSpace fit_map_light(const antumbra_call& call, const ShadowScene& scene, const MapLayout& layout,
                         double min_near_ratio, const LightSpace* previous) {
    const antumbra_plugin_light_desc& d = call.light->desc;
    const glm::dvec3 direction(d.direction[0], d.direction[1], d.direction[2]);
    if (d.type == ANTUMBRA_LIGHT_DIRECTIONAL) {
        CameraFrustum camera;
        camera.view = plugin::to_dmat4(call.frame->view);
        camera.projection = plugin::to_dmat4(call.frame->projection);
        camera.zero_to_one = call.frame->depth_range == ANTUMBRA_DEPTH_ZERO_TO_ONE;
        return fit_directional(scene, direction, camera, layout, previous);
    }
    const glm::dvec3 position(d.position[0], d.position[1], d.position[2]);
    return fit_spot(scene, position, direction, d.spot_angle, d.range, layout, min_near_ratio);
}

}  // namespace antumbra::shadow
