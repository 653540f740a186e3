// How far a technique's visibility image is from the reference. Definitions, and why
// silhouette and back-facing pixels are counted apart, are in docs/accuracy.md.
#ifndef ANTUMBRA_REFERENCE_METRICS_HPP
#define ANTUMBRA_REFERENCE_METRICS_HPP

#include <cstdint>
#include <vector>

#include "reference/images.hpp"

namespace antumbra::reference {

// What rasterization saw in each pixel, when the host can tell (an id pass writing the
// instance index and gl_PrimitiveID): kNoInstance / kNoTriangle where nothing was drawn.
// Same size and row order as the reference image.
struct RasterSurfaces {
    std::vector<int32_t> instance;
    std::vector<uint32_t> triangle;
};

// A technique pixel is "shadowed" when its value is < 0.5, "lit" when >= 0.5; a NaN or
// infinite value is always wrong.
struct HardMetrics {
    uint64_t pixels = 0;                     // width * height
    uint64_t covered = 0;                    // the reference sees a surface
    uint64_t silhouette = 0;                 // raster and ray tracing see different surfaces
    uint64_t silhouette_misclassified = 0;
    uint64_t back_facing = 0;                // covered, not silhouette, light behind the surface
    uint64_t back_facing_misclassified = 0;
    uint64_t compared = 0;                   // covered, not silhouette, not back-facing
    uint64_t misclassified = 0;              // of compared: missed + false + not finite
    uint64_t missed_shadow = 0;              // of compared: reference shadowed, technique lit
    uint64_t false_shadow = 0;               // of compared: reference lit, technique shadowed
    uint64_t reference_shadowed = 0;         // of compared
    uint64_t not_finite = 0;                 // technique NaN/Inf anywhere in the image
    double misclassified_fraction = 0.0;     // misclassified / compared (0 if none compared)
    double reference_shadowed_fraction = 0.0;// reference_shadowed / compared
};

struct SoftMetrics {
    uint64_t pixels = 0;
    uint64_t covered = 0;
    uint64_t silhouette = 0;
    uint64_t back_facing = 0;
    uint64_t compared = 0;                   // covered, not silhouette, not back-facing
    uint64_t not_finite = 0;                 // technique NaN/Inf anywhere; error 1 where compared
    double mean_absolute_error = 0.0;        // over compared pixels
    double rms_error = 0.0;
    double max_error = 0.0;
    double mean_reference = 0.0;
    double mean_technique = 0.0;
};

// technique: width * height values read back from the technique's output texture (red
// channel, row 0 at the bottom). raster may be null: then no pixel counts as silhouette.
// Throws std::invalid_argument when sizes differ.
HardMetrics compare_hard(const VisibilityImage& reference, const std::vector<float>& technique,
                         const RasterSurfaces* raster = nullptr);
SoftMetrics compare_soft(const VisibilityImage& reference, const std::vector<float>& technique,
                         const RasterSurfaces* raster = nullptr);

// Whether the ray-traced and the rasterized image see different surfaces at a pixel:
// different instance, or the same instance and a different triangle, or one of them sees
// the background and the other does not.
bool sees_different_surface(const VisibilityImage& reference, const RasterSurfaces& raster, size_t pixel);

// How the metrics file a pixel; also what the error images colour by.
enum class ComparedAs : uint8_t { background, silhouette, back_facing, compared };
ComparedAs compared_as(const VisibilityImage& reference, const RasterSurfaces* raster, size_t pixel);

}  // namespace antumbra::reference

#endif
