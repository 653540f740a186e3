#include "accuracy.hpp"

#include "host/reference_bridge.hpp"

namespace bench {

namespace ref = antumbra::reference;

Accuracy::Accuracy(const antumbra::host::Scene& scene, int area_samples, int ao_samples, double ao_radius)
    : tracer_(antumbra::host::to_reference(scene)), cache_(ref::ResultCache::from_environment()) {
    settings_.area_samples = area_samples;
    settings_.ao_samples = ao_samples;
    settings_.ao_radius = ao_radius;
    settings_.progress = false;  // the benchmark draws its own progress bar
}

const ref::VisibilityImage& Accuracy::reference_for(const std::string& key, const antumbra::host::Camera& camera,
                                                    const antumbra_light_desc* light) {
    auto it = images_.find(key);
    if (it != images_.end()) return it->second;
    bool cached = false;
    const ref::Camera c = antumbra::host::to_reference(camera);
    ref::VisibilityImage image = light ? ref::visibility_cached(tracer_, cache_, c, *light, settings_, &cached)
                                       : ref::ambient_occlusion_cached(tracer_, cache_, c, settings_, &cached);
    from_cache_ += cached ? 1 : 0;
    return images_.emplace(key, std::move(image)).first->second;
}

ErrorFigures Accuracy::evaluate(const std::string& view_key, const antumbra::host::Camera& camera,
                                const antumbra_light_desc* light, const std::vector<float>& technique,
                                const ref::RasterSurfaces& raster, const std::string& error_png) {
    const ref::VisibilityImage& reference = reference_for(view_key, camera, light);
    ErrorFigures e;
    const bool hard = light && light->type <= ANTUMBRA_LIGHT_POINT;
    const ref::SoftMetrics soft = ref::compare_soft(reference, technique, &raster);
    e.mae = soft.mean_absolute_error;
    e.rmse = soft.rms_error;
    e.max = soft.max_error;
    e.silhouette_pixels = soft.silhouette;
    if (hard) {
        const ref::HardMetrics h = ref::compare_hard(reference, technique, &raster);
        e.misclassified = h.misclassified_fraction;
        e.reference_shadowed = h.reference_shadowed_fraction;
        if (!error_png.empty()) ref::write_hard_error_png(error_png, reference, technique, &raster);
    } else if (!error_png.empty()) {
        ref::write_signed_error_png(error_png, reference, technique, &raster);
    }
    if (!light) {
        const ref::Camera c = antumbra::host::to_reference(camera);
        auto it = surfaces_.find(view_key);
        if (it == surfaces_.end()) it = surfaces_.emplace(view_key, tracer_.surfaces(c, settings_)).first;
        ref::HaloSettings halo;
        halo.separation = settings_.ao_radius;
        const ref::HaloMetrics h = ref::compare_halo(reference, it->second, c, technique, &raster, halo);
        e.halo_mae = h.mean_absolute_error;
        e.halo_pixels = h.halo_pixels;
    }
    return e;
}

}  // namespace bench
