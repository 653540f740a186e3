// How wrong a configuration is: its mask against the ray-traced reference of the same
// scene, camera and light (traced once per view and light, cached on disk), with an
// error image for the report.
#pragma once

#include "host/camera.hpp"
#include "host/scene.hpp"

#include "reference/reference.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace bench {

struct ErrorFigures {
    std::optional<double> misclassified;     // hard lights: misclassified fraction (docs/accuracy.md)
    std::optional<uint64_t> silhouette_pixels;
    std::optional<double> mae, rmse, max;    // fractional comparison (every light, and AO)
    double reference_shadowed = 0.0;         // hard lights: the reference's shadowed fraction
    std::optional<double> halo_mae;          // AO: MAE over the halo pixels (docs/accuracy.md)
    std::optional<uint64_t> halo_pixels;
};

class Accuracy {
public:
    Accuracy(const antumbra::host::Scene& scene, int area_samples, int ao_samples, double ao_radius);

    // light == nullptr: ambient occlusion. Writes the error image to error_png unless empty.
    ErrorFigures evaluate(const std::string& view_key, const antumbra::host::Camera& camera,
                          const antumbra_light_desc* light, const std::vector<float>& technique,
                          const antumbra::reference::RasterSurfaces& raster, const std::string& error_png);

    const antumbra::reference::TraceStats& traced() const { return tracer_.total_stats(); }
    size_t from_cache() const { return from_cache_; }
    double ao_radius() const { return settings_.ao_radius; }

private:
    const antumbra::reference::VisibilityImage& reference_for(const std::string& key, const antumbra::host::Camera& camera,
                                                              const antumbra_light_desc* light);
    antumbra::reference::Tracer tracer_;
    antumbra::reference::ResultCache cache_;
    antumbra::reference::Settings settings_;
    std::map<std::string, antumbra::reference::VisibilityImage> images_;
    std::map<std::string, antumbra::reference::SurfaceImage> surfaces_;  // AO views, for the halo metric
    size_t from_cache_ = 0;
};

}  // namespace bench
