#include "reference/halo_metric.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/glm.hpp>

namespace antumbra::reference {

namespace {

// How far `point` lies in front of the surface at pixel `i` (along its camera-facing
// normal): above `separation`, it is out of that surface's AO reach and cannot be a
// continuation of it (a plane receding at a grazing angle lies in its own tangent plane).
double height_above(const SurfaceImage& s, size_t i, const glm::dvec3& point) {
    return glm::dot(s.normal[i], point - s.position[i]);
}

}  // namespace

std::vector<uint8_t> halo_pixels(const SurfaceImage& surfaces, const Camera& camera, const HaloSettings& settings) {
    const int w = surfaces.width, h = surfaces.height;
    const size_t n = size_t(w) * size_t(h);
    const double sep = settings.separation;
    std::vector<double> view_depth(n, 0.0);
    for (size_t i = 0; i < n; ++i)
        if (surfaces.covered(i)) view_depth[i] = -(camera.view * glm::dvec4(surfaces.position[i], 1.0)).z;
    auto index = [w](int x, int y) { return size_t(y) * size_t(w) + size_t(x); };
    // An overhang's outline: a pixel whose surface is nearer than a 4-neighbour's by more
    // than `separation` and lies more than `separation` in front of that neighbour's
    // surface. The second condition leaves out planes seen at grazing angles, whose
    // neighbouring pixels can be far apart in depth while lying on one surface.
    std::vector<uint8_t> outline(n, 0);
    const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const size_t q = index(x, y);
            if (!surfaces.covered(q)) continue;
            for (int k = 0; k < 4 && !outline[q]; ++k) {
                const int ax = x + dx[k], ay = y + dy[k];
                if (ax < 0 || ay < 0 || ax >= w || ay >= h) continue;
                const size_t a = index(ax, ay);
                outline[q] = surfaces.covered(a) && view_depth[a] > view_depth[q] + sep &&
                             height_above(surfaces, a, surfaces.position[q]) > sep;
            }
        }
    // Halo pixels: the farther surfaces within the band of an outline that the outline's
    // surface overhangs: nearer by more than `separation` and more than that in front of them.
    const int b = std::max(0, settings.band);
    std::vector<uint8_t> out(n, 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const size_t p = index(x, y);
            if (!surfaces.covered(p)) continue;
            for (int qy = std::max(0, y - b); qy <= std::min(h - 1, y + b) && !out[p]; ++qy)
                for (int qx = std::max(0, x - b); qx <= std::min(w - 1, x + b) && !out[p]; ++qx) {
                    const size_t q = index(qx, qy);
                    out[p] = outline[q] && view_depth[q] < view_depth[p] - sep &&
                             height_above(surfaces, p, surfaces.position[q]) > sep;
                }
        }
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
