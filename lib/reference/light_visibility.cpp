#include "reference/light_visibility.hpp"

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "reference/sampling.hpp"

namespace antumbra::reference {

PointVisibility hard_light_visibility(const RayQueries& rays, const SurfaceHit& hit, const LightModel& light,
                                      RayCounts& counts) {
    const bool directional = light.type == ANTUMBRA_LIGHT_DIRECTIONAL;
    const glm::dvec3 to_light = directional ? -light.direction : light.position - hit.position;
    const double distance = directional ? std::numeric_limits<double>::infinity() : glm::length(to_light);

    PointVisibility result{0.0f, PixelClass::front_facing};
    if (!(glm::dot(hit.normal, to_light) > 0.0)) {
        result.pixel_class = PixelClass::back_facing;
        return result;
    }
    if (!directional && light.range > 0.0 && distance > light.range) return result;
    if (light.type == ANTUMBRA_LIGHT_SPOT && glm::dot(-to_light / distance, light.direction) < light.cos_spot_angle)
        return result;
    if (light.casts_shadows) {
        ++counts.shadow;
        const bool blocked = directional
                                 ? rays.blocked_along(hit.ray_start, to_light, distance, EmbreeScene::kMaskCasts)
                                 : rays.blocked_towards(hit.ray_start, light.position, EmbreeScene::kMaskCasts);
        if (blocked) return result;
    }
    result.value = 1.0f;
    return result;
}

PointVisibility area_light_visibility(const RayQueries& rays, const SurfaceHit& hit, const LightModel& light,
                                      int sample_count, uint64_t stream, RayCounts& counts) {
    const int k = strata_per_side(sample_count);
    const bool sphere = light.type == ANTUMBRA_LIGHT_AREA_SPHERE;
    Random random(stream);
    int counted = 0;
    int emitting_towards_point = 0;
    bool any_above_horizon = false;
    for (int j = 0; j < k; ++j) {
        for (int i = 0; i < k; ++i) {
            // Every stratum draws its jitter whether or not it is used, so one pixel's
            // samples do not depend on the geometry around it.
            const glm::dvec3 sample = light.surface_point(jittered_point(i, j, k, random));
            const glm::dvec3 to_sample = sample - hit.position;
            const bool above_horizon = glm::dot(hit.normal, to_sample) > 0.0;
            any_above_horizon = any_above_horizon || above_horizon;
            const bool emits_towards_point = sphere ? glm::dot(sample - light.position, -to_sample) > 0.0
                                                    : glm::dot(light.direction, -to_sample) > 0.0;
            if (!emits_towards_point) continue;
            ++emitting_towards_point;
            if (!above_horizon) continue;
            if (light.range > 0.0 && glm::length(to_sample) > light.range) continue;
            if (light.casts_shadows) {
                ++counts.shadow;
                if (rays.blocked_towards(hit.ray_start, sample, EmbreeScene::kMaskCasts)) continue;
            }
            ++counted;
        }
    }
    // A rect or disc is one-sided: samples are a fraction of its whole area. Of a sphere a
    // point sees only the cap facing it, so the fraction is of the samples on that cap.
    const int denominator = sphere ? emitting_towards_point : k * k;
    PointVisibility result;
    result.value = denominator > 0 ? float(double(counted) / denominator) : 0.0f;
    result.pixel_class = any_above_horizon ? PixelClass::front_facing : PixelClass::back_facing;
    return result;
}

}  // namespace antumbra::reference
