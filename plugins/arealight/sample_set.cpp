#include "sample_set.hpp"

namespace antumbra::arealight {

std::vector<shadow::MapLayerInfo> sample_layers(const antumbra_plugin_light_desc& desc, const shadow::ShadowScene& scene,
                                                const SampleSettings& samples, const shadow::MapSettings& map) {
    const shadow::AreaLight light = shadow::AreaLight::from(desc);
    const shadow::MapLayout layout = shadow::map_layout(map);
    const double min_near_ratio = shadow::depth_format_info(map.format).min_near_ratio;
    std::vector<shadow::MapLayerInfo> layers;
    std::vector<glm::dvec2> points = shadow::unit_square_points(samples.pattern, samples.count, samples.seed);
    if (samples.coarse_first) shadow::order_coarse_first(points);
    for (const glm::dvec2& u : points) {
        const shadow::LightPoint p = shadow::light_point(light, u);
        shadow::MapLayerInfo layer;
        layer.origin = p.position;
        layer.facing = p.normal;
        layer.light = shadow::fit_hemisphere(scene, p.position, p.normal, light.range, layout, min_near_ratio);
        layers.push_back(layer);
    }
    return layers;
}

}  // namespace antumbra::arealight
