// The halo metric of screen-space ambient occlusion (docs/accuracy.md, "Halo metric"):
// the error where a nearer surface overhangs a farther one, which is where screen-space
// samples mistake the near surface for an occluder of the far one (a dark halo) or, when
// they drop it, lose the far surface's own occlusion (a white halo).
#ifndef ANTUMBRA_REFERENCE_HALO_METRIC_HPP
#define ANTUMBRA_REFERENCE_HALO_METRIC_HPP

#include <cstdint>
#include <vector>

#include "reference/camera.hpp"
#include "reference/images.hpp"
#include "reference/metrics.hpp"

namespace antumbra::reference {

struct HaloSettings {
    // A pixel is a halo pixel when an overhang's outline pixel at most `band` pixels away
    // (in x and in y) is nearer the camera by more than `separation` view-space units and
    // lies more than that in front of the pixel's surface (docs/accuracy.md, "Halo
    // metric"). The benchmark and the tests pass the AO radius: a surface more than one
    // radius in front is out of the far surface's reach, so any occlusion it causes there
    // is a halo.
    double separation = 1.0;
    int band = 4;
};

struct HaloMetrics {
    uint64_t halo_pixels = 0;          // halo pixels that are also compared (docs/accuracy.md)
    double mean_absolute_error = 0.0;  // over those; 0 when there are none
    double mean_signed_error = 0.0;    // technique - reference: < 0 dark halo, > 0 white halo
};

// 1 for halo pixels, 0 elsewhere (background pixels are never halo pixels).
std::vector<uint8_t> halo_pixels(const SurfaceImage& surfaces, const Camera& camera, const HaloSettings& settings);

// The error of `technique` against the reference AO image over the halo pixels that
// compare_soft() compares (covered, not silhouette, not back-facing); NaN counts as 1.
// Throws std::invalid_argument when sizes differ.
HaloMetrics compare_halo(const VisibilityImage& reference, const SurfaceImage& surfaces, const Camera& camera,
                         const std::vector<float>& technique, const RasterSurfaces* raster,
                         const HaloSettings& settings);

}  // namespace antumbra::reference

#endif
