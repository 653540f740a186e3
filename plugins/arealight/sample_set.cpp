#include "sample_set.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace antumbra::arealight {

namespace {

// Whether some receiver may be faced by none of a sphere's points. A point c + r n faces p
// when dot(n, p - c) > r, so a receiver at distance D along u is faced by some point when
// max_j dot(n_j, u) > r / D. That maximum is probed over a Fibonacci set of directions
// (spacing ~0.16 rad; the maximum is 1-Lipschitz in the angle, so the margin covers the
// directions between probes) for the nearest receiver's distance.
bool some_receiver_faced_by_none(const shadow::AreaLight& light, const std::vector<glm::dvec3>& normals,
                                 const shadow::ShadowScene& scene) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const shadow::InstanceBounds& ib : scene.instances)
        if (ib.receives && !ib.box.empty()) nearest = std::min(nearest, ib.box.distance(light.centre));
    if (!std::isfinite(nearest)) return false;
    if (nearest <= light.radius) return true;
    const double needed = light.radius / nearest;
    constexpr int kProbes = 512;
    constexpr double kMargin = 0.16;
    const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
    for (int k = 0; k < kProbes; ++k) {
        const double z = 1.0 - (2.0 * k + 1.0) / kProbes, ring = std::sqrt(1.0 - z * z);
        const glm::dvec3 u(ring * std::cos(golden * k), ring * std::sin(golden * k), z);
        double best = -1.0;
        for (const glm::dvec3& n : normals) best = std::max(best, glm::dot(n, u));
        if (best - kMargin <= needed) return true;
    }
    return false;
}

}  // namespace

std::vector<shadow::MapLayerInfo> sample_layers(const antumbra_plugin_light_desc& desc, const shadow::ShadowScene& scene,
                                                const SampleSettings& samples, const shadow::MapSettings& map,
                                                bool* all_around_out) {
    const shadow::AreaLight light = shadow::AreaLight::from(desc);
    const shadow::MapLayout layout = shadow::map_layout(map);
    const double min_near_ratio = shadow::depth_format_info(map.format).min_near_ratio;
    std::vector<shadow::MapLayerInfo> layers;
    std::vector<glm::dvec2> points = shadow::unit_square_points(samples.pattern, samples.count, samples.seed);
    if (samples.coarse_first) shadow::order_coarse_first(light, points);
    std::vector<shadow::LightPoint> light_points;
    std::vector<glm::dvec3> normals;
    for (const glm::dvec2& u : points) {
        light_points.push_back(shadow::light_point(light, u));
        normals.push_back(light_points.back().normal);
    }
    // A sphere's point stands in for receivers no point faces (resolve.cpp): when there may
    // be such receivers, every map looks at the receivers all around, not only the faced.
    const bool all_around = desc.type == ANTUMBRA_LIGHT_AREA_SPHERE && some_receiver_faced_by_none(light, normals, scene);
    if (all_around_out) *all_around_out = all_around;
    for (const shadow::LightPoint& p : light_points) {
        shadow::MapLayerInfo layer;
        layer.origin = p.position;
        layer.facing = p.normal;
        layer.light = shadow::fit_hemisphere(scene, p.position, all_around ? glm::dvec3(0.0) : p.normal, light.range,
                                             layout, min_near_ratio);
        layers.push_back(layer);
    }
    return layers;
}

void refit_layers(std::vector<shadow::MapLayerInfo>& layers, size_t first, const shadow::ShadowScene& scene,
                  const std::vector<bool>& may_cast, const shadow::Box& receivers, double range,
                  const shadow::MapSettings& map, bool all_around) {
    shadow::ShadowScene refit;
    for (size_t i = 0; i < scene.instances.size(); ++i) {
        const shadow::InstanceBounds& ib = scene.instances[i];
        if (ib.casts && !ib.box.empty() && (i >= may_cast.size() || may_cast[i])) refit.add(ib.box, true, false);
    }
    refit.add(receivers, false, true);
    const shadow::MapLayout layout = shadow::map_layout(map);
    const double min_near_ratio = shadow::depth_format_info(map.format).min_near_ratio;
    for (size_t i = first; i < layers.size(); ++i) {
        shadow::MapLayerInfo& l = layers[i];
        l.light = shadow::fit_hemisphere(refit, l.origin, all_around ? glm::dvec3(0.0) : l.facing, range, layout,
                                         min_near_ratio);
    }
}

bool casts_hard_shadows(const shadow::AreaLight& light, const std::vector<shadow::MapLayerInfo>& layers,
                        const shadow::ShadowScene& scene, const std::vector<bool>& may_cast, int resolution) {
    double tan_half = std::numeric_limits<double>::infinity();
    for (const shadow::MapLayerInfo& l : layers)
        if (!l.light.empty) tan_half = std::min(tan_half, l.light.tan_half);
    double nearest = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < scene.instances.size() && i < may_cast.size(); ++i)
        if (may_cast[i] && !scene.instances[i].box.empty())
            nearest = std::min(nearest, scene.instances[i].box.distance(light.centre) - light.extent());
    if (!std::isfinite(tan_half) || !std::isfinite(nearest) || nearest <= 0.0 || resolution <= 0) return false;
    const double texel_at_nearest_caster = 2.0 * nearest * tan_half / double(resolution);
    return 2.0 * light.extent() < texel_at_nearest_caster;
}

}  // namespace antumbra::arealight
