// Visibility of one light at one surface point, as docs/accuracy.md defines it.
#ifndef ANTUMBRA_REFERENCE_LIGHT_VISIBILITY_HPP
#define ANTUMBRA_REFERENCE_LIGHT_VISIBILITY_HPP

#include <cstdint>

#include "reference/images.hpp"
#include "reference/light_model.hpp"
#include "reference/ray_queries.hpp"
#include "reference/row_scheduler.hpp"

namespace antumbra::reference {

struct PointVisibility {
    float value = 1.0f;
    PixelClass pixel_class = PixelClass::background;
};

// Directional, spot and point lights: 1 when the light is on the camera side of the
// surface, within range, inside the cone and unblocked by casting instances, else 0.
PointVisibility hard_light_visibility(const RayQueries& rays, const SurfaceHit& hit, const LightModel& light,
                                      RayCounts& counts);

// Rect, disc and sphere lights: the fraction of the emitter's area that is visible, from
// a k x k stratified sample (k = strata_per_side(sample_count)) drawn from `stream`.
PointVisibility area_light_visibility(const RayQueries& rays, const SurfaceHit& hit, const LightModel& light,
                                      int sample_count, uint64_t stream, RayCounts& counts);

}  // namespace antumbra::reference

#endif
