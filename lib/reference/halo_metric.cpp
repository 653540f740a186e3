#include "reference/halo_metric.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/glm.hpp>

namespace antumbra::reference {

std::vector<uint8_t> halo_pixels(const SurfaceImage& surfaces, const Camera& camera, const HaloSettings& settings) {
    const int w = surfaces.width, h = surfaces.height;
    std::vector<double> view_depth(size_t(w) * size_t(h), 0.0);
    for (size_t i = 0; i < view_depth.size(); ++i)
        if (surfaces.covered(i)) view_depth[i] = -(camera.view * glm::dvec4(surfaces.position[i], 1.0)).z;
    // The nearest covered depth within the band, separably: rows, then columns.
    const double none = INFINITY;
    std::vector<double> row_min(view_depth.size(), none), band_min(view_depth.size(), none);
    const int b = std::max(0, settings.band);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double m = none;
            for (int k = std::max(0, x - b); k <= std::min(w - 1, x + b); ++k) {
                const size_t j = size_t(y) * size_t(w) + size_t(k);
                if (surfaces.covered(j)) m = std::min(m, view_depth[j]);
            }
            row_min[size_t(y) * size_t(w) + size_t(x)] = m;
        }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double m = none;
            for (int k = std::max(0, y - b); k <= std::min(h - 1, y + b); ++k)
                m = std::min(m, row_min[size_t(k) * size_t(w) + size_t(x)]);
            band_min[size_t(y) * size_t(w) + size_t(x)] = m;
        }
    std::vector<uint8_t> out(view_depth.size(), 0);
    for (size_t i = 0; i < out.size(); ++i)
        out[i] = surfaces.covered(i) && band_min[i] < view_depth[i] - settings.separation ? 1 : 0;
    return out;
}

HaloMetrics compare_halo(const VisibilityImage& reference, const SurfaceImage& surfaces, const Camera& camera,
                         const std::vector<float>& technique, const RasterSurfaces* raster,
                         const HaloSettings& settings) {
    const size_t n = size_t(reference.width) * size_t(reference.height);
    if (technique.size() != n || surfaces.instance.size() != n || reference.value.size() != n)
        throw std::invalid_argument("compare_halo: the technique, surface and reference images differ in size");
    const std::vector<uint8_t> halo = halo_pixels(surfaces, camera, settings);
    HaloMetrics m;
    double abs_sum = 0.0, signed_sum = 0.0;
    for (size_t i = 0; i < n; ++i) {
        if (!halo[i] || compared_as(reference, raster, i) != ComparedAs::compared) continue;
        const float t = technique[i];
        const double e = std::isfinite(t) ? double(t) - double(reference.value[i]) : 1.0;
        abs_sum += std::fabs(e);
        signed_sum += e;
        ++m.halo_pixels;
    }
    if (m.halo_pixels > 0) {
        m.mean_absolute_error = abs_sum / double(m.halo_pixels);
        m.mean_signed_error = signed_sum / double(m.halo_pixels);
    }
    return m;
}

}  // namespace antumbra::reference
