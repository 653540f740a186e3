// Ambient accessibility at one surface point, as docs/accuracy.md defines it.
#ifndef ANTUMBRA_REFERENCE_AMBIENT_ACCESSIBILITY_HPP
#define ANTUMBRA_REFERENCE_AMBIENT_ACCESSIBILITY_HPP

#include <cstdint>

#include "reference/ray_queries.hpp"
#include "reference/row_scheduler.hpp"

namespace antumbra::reference {

// A(p) = (1/pi) * integral over the hemisphere of n of V_r(p, w) cos(theta) dw, estimated
// from k x k stratified cosine-weighted directions (k = strata_per_side(sample_count))
// drawn from `stream`, V_r = 1 when no instance that is not HIDDEN lies within `radius`.
float ambient_accessibility(const RayQueries& rays, const SurfaceHit& hit, int sample_count, double radius,
                            uint64_t stream, RayCounts& counts);

}  // namespace antumbra::reference

#endif
