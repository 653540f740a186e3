#include "reference/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace antumbra::reference {
namespace {

void check_sizes(const VisibilityImage& reference, const std::vector<float>& technique, const RasterSurfaces* raster) {
    const size_t n = size_t(reference.width) * size_t(reference.height);
    if (reference.value.size() != n || reference.pixel_class.size() != n || reference.instance.size() != n ||
        reference.triangle.size() != n)
        throw std::invalid_argument("reference metrics: the reference image's arrays do not match its size");
    if (technique.size() != n)
        throw std::invalid_argument("reference metrics: the technique image has " + std::to_string(technique.size()) +
                                    " values, the reference " + std::to_string(n));
    if (raster && (raster->instance.size() != n || raster->triangle.size() != n))
        throw std::invalid_argument("reference metrics: the raster surface ids do not match the image size");
}

bool shadowed(float v) { return v < 0.5f; }

}  // namespace

bool sees_different_surface(const VisibilityImage& reference, const RasterSurfaces& raster, size_t pixel) {
    const bool ray_covered = reference.instance[pixel] != kNoInstance;
    const bool raster_covered = raster.instance[pixel] != kNoInstance;
    if (ray_covered != raster_covered) return true;
    if (!ray_covered) return false;
    return reference.instance[pixel] != raster.instance[pixel] || reference.triangle[pixel] != raster.triangle[pixel];
}

ComparedAs compared_as(const VisibilityImage& reference, const RasterSurfaces* raster, size_t pixel) {
    if (raster && sees_different_surface(reference, *raster, pixel)) return ComparedAs::silhouette;
    if (!reference.covered(pixel)) return ComparedAs::background;
    if (reference.pixel_class[pixel] == PixelClass::back_facing) return ComparedAs::back_facing;
    return ComparedAs::compared;
}

HardMetrics compare_hard(const VisibilityImage& reference, const std::vector<float>& technique,
                         const RasterSurfaces* raster) {
    check_sizes(reference, technique, raster);
    HardMetrics m;
    m.pixels = technique.size();
    for (size_t pixel = 0; pixel < technique.size(); ++pixel) {
        const float t = technique[pixel];
        const bool finite = std::isfinite(t);
        if (!finite) ++m.not_finite;
        if (reference.covered(pixel)) ++m.covered;
        const bool ref_shadowed = shadowed(reference.value[pixel]);
        const bool wrong = !finite || shadowed(t) != ref_shadowed;
        switch (compared_as(reference, raster, pixel)) {
        case ComparedAs::background:
            break;
        case ComparedAs::silhouette:
            ++m.silhouette;
            if (wrong) ++m.silhouette_misclassified;
            break;
        case ComparedAs::back_facing:
            ++m.back_facing;
            if (wrong) ++m.back_facing_misclassified;
            break;
        case ComparedAs::compared:
            ++m.compared;
            if (ref_shadowed) ++m.reference_shadowed;
            if (!wrong) break;
            ++m.misclassified;
            if (finite && ref_shadowed) ++m.missed_shadow;
            if (finite && !ref_shadowed) ++m.false_shadow;
            break;
        }
    }
    if (m.compared > 0) {
        m.misclassified_fraction = double(m.misclassified) / double(m.compared);
        m.reference_shadowed_fraction = double(m.reference_shadowed) / double(m.compared);
    }
    return m;
}

SoftMetrics compare_soft(const VisibilityImage& reference, const std::vector<float>& technique,
                         const RasterSurfaces* raster) {
    check_sizes(reference, technique, raster);
    SoftMetrics m;
    m.pixels = technique.size();
    double sum_abs = 0.0, sum_sq = 0.0, sum_ref = 0.0, sum_tech = 0.0;
    for (size_t pixel = 0; pixel < technique.size(); ++pixel) {
        const float t = technique[pixel];
        const bool finite = std::isfinite(t);
        if (!finite) ++m.not_finite;
        if (reference.covered(pixel)) ++m.covered;
        switch (compared_as(reference, raster, pixel)) {
        case ComparedAs::background:
            break;
        case ComparedAs::silhouette:
            ++m.silhouette;
            break;
        case ComparedAs::back_facing:
            ++m.back_facing;
            break;
        case ComparedAs::compared: {
            ++m.compared;
            const double r = reference.value[pixel];
            const double e = finite ? std::fabs(double(t) - r) : 1.0;
            sum_abs += e;
            sum_sq += e * e;
            m.max_error = std::max(m.max_error, e);
            sum_ref += r;
            sum_tech += finite ? double(t) : 0.0;
            break;
        }
        }
    }
    if (m.compared > 0) {
        const double n = double(m.compared);
        m.mean_absolute_error = sum_abs / n;
        m.rms_error = std::sqrt(sum_sq / n);
        m.mean_reference = sum_ref / n;
        m.mean_technique = sum_tech / n;
    }
    return m;
}

}  // namespace antumbra::reference
