#include "accuracy_job.hpp"

#ifdef ANTUMBRA_VIEWER_REFERENCE
#include "host/reference_bridge.hpp"
#include "reference/reference.hpp"
#endif

#include <algorithm>
#include <chrono>

namespace viewer {

#ifdef ANTUMBRA_VIEWER_REFERENCE
namespace ref = antumbra::reference;

struct AccuracyJob::Tracing {
    ref::Scene scene;
    std::unique_ptr<ref::Tracer> tracer;  // built at the first request, in the worker
    ref::ResultCache cache = ref::ResultCache::from_environment();
};

AccuracyJob::AccuracyJob(const antumbra::host::Scene& scene) : tracing_(new Tracing) {
    tracing_->scene = antumbra::host::to_reference(scene);
}
#else
struct AccuracyJob::Tracing {};
AccuracyJob::AccuracyJob(const antumbra::host::Scene&) : tracing_(new Tracing) {}
#endif

AccuracyJob::~AccuracyJob() { stop(); }

void AccuracyJob::stop() {
    cancel_ = true;
    if (worker_.joinable()) worker_.join();
    cancel_ = false;
}

void AccuracyJob::start(AccuracyRequest request) {
    stop();
    {
        std::lock_guard<std::mutex> lock(mutex_);
        result_.reset();
    }
    strips_done_ = 0;
    busy_ = true;
    worker_ = std::thread([this, r = std::move(request)]() mutable { run(std::move(r)); });
}

std::optional<AccuracyResult> AccuracyJob::take() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::optional<AccuracyResult> out = std::move(result_);
    result_.reset();
    return out;
}

void AccuracyJob::run(AccuracyRequest request) {
    AccuracyResult result;
    result.label = request.label;
    result.signature = request.signature;
    result.light_index = request.light_index;
    result.width = request.camera.width;
    result.height = request.camera.height;
    const auto started = std::chrono::steady_clock::now();
#ifdef ANTUMBRA_VIEWER_REFERENCE
    try {
        if (!tracing_->tracer) tracing_->tracer = std::make_unique<ref::Tracer>(tracing_->scene);
        const int w = request.camera.width, h = request.camera.height;
        ref::Settings settings;
        settings.area_samples = 64;  // interactive: 8x8 strata of the emitter per pixel
        settings.progress = false;
        ref::VisibilityImage full;
        full.width = w;
        full.height = h;
        const size_t pixels = size_t(w) * size_t(h);
        full.value.resize(pixels);
        full.pixel_class.resize(pixels);
        full.instance.resize(pixels);
        full.triangle.resize(pixels);
        const ref::Camera camera = antumbra::host::to_reference(request.camera);
        const int strips = std::min(kStrips, h);
        for (int s = 0; s < strips; ++s) {
            if (cancel_) {
                busy_ = false;
                return;
            }
            const int y0 = h * s / strips, y1 = h * (s + 1) / strips;
            // The strip's own camera: the same pixel lines, the projection cropped in y to
            // rows [y0, y1) (clip y' = (y - b w) / a keeps z and w, so depth is unchanged).
            const double a = double(y1 - y0) / double(h), b = double(y0 + y1) / double(h) - 1.0;
            glm::dmat4 crop(1.0);
            crop[1][1] = 1.0 / a;
            crop[3][1] = -b / a;
            ref::Camera strip = camera;
            strip.projection = crop * camera.projection;
            strip.height = y1 - y0;
            const ref::VisibilityImage part =
                ref::visibility_cached(*tracing_->tracer, tracing_->cache, strip, request.light, settings);
            const size_t offset = size_t(y0) * size_t(w);
            std::copy(part.value.begin(), part.value.end(), full.value.begin() + std::ptrdiff_t(offset));
            std::copy(part.pixel_class.begin(), part.pixel_class.end(), full.pixel_class.begin() + std::ptrdiff_t(offset));
            std::copy(part.instance.begin(), part.instance.end(), full.instance.begin() + std::ptrdiff_t(offset));
            std::copy(part.triangle.begin(), part.triangle.end(), full.triangle.begin() + std::ptrdiff_t(offset));
            strips_done_ = int(double(s + 1) * kStrips / strips);
        }
        ref::RasterSurfaces raster;
        raster.instance = std::move(request.raster_instance);
        raster.triangle = std::move(request.raster_triangle);
        result.hard = request.light.type <= ANTUMBRA_LIGHT_POINT;
        const ref::SoftMetrics soft = ref::compare_soft(full, request.technique, &raster);
        result.mae = soft.mean_absolute_error;
        result.rmse = soft.rms_error;
        result.compared = soft.compared;
        result.silhouette = soft.silhouette;
        const ref::RgbImage image = result.hard ? ref::hard_error_image(full, request.technique, &raster)
                                                : ref::signed_error_image(full, request.technique, &raster);
        if (result.hard) {
            const ref::HardMetrics hm = ref::compare_hard(full, request.technique, &raster);
            result.misclassified = hm.misclassified_fraction;
            result.wrong = hm.misclassified;
            result.compared = hm.compared;
        }
        result.overlay.resize(pixels * 4);
        for (size_t i = 0; i < pixels; ++i) {
            const ref::Rgb c = image.pixels[i];
            result.overlay[4 * i + 0] = c.r;
            result.overlay[4 * i + 1] = c.g;
            result.overlay[4 * i + 2] = c.b;
            result.overlay[4 * i + 3] = ref::compared_as(full, &raster, i) == ref::ComparedAs::background ? 0 : 255;
        }
    } catch (const std::exception& e) {
        result.error = e.what();
    }
#else
    result.error = "this viewer was built without the ray-traced reference (ANTUMBRA_BUILD_REFERENCE=OFF)";
#endif
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    {
        std::lock_guard<std::mutex> lock(mutex_);
        result_ = std::move(result);
    }
    busy_ = false;
}

}  // namespace viewer
