// The accuracy overlay's worker: the ray-traced reference (lib/reference) of the current
// view and one light, traced in a thread of its own so the window stays responsive, in
// horizontal strips so the interface can show progress (and a new request can cancel the
// old one between strips), then compared with the technique's mask: misclassified
// fraction for hard lights, MAE / RMSE for all, and the error image of docs/accuracy.md.
#pragma once

#include "host/camera.hpp"
#include "host/scene.hpp"

#include <antumbra/antumbra.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace viewer {

struct AccuracyRequest {
    std::string label;                  // "volumes, light 0 (directional)"
    antumbra::host::Camera camera;      // the view the mask was rendered for
    antumbra_light_desc light{};
    std::vector<float> technique;       // the mask, width * height, row 0 at the bottom
    std::vector<int32_t> raster_instance;   // the G-buffer's ids (see reference::RasterSurfaces)
    std::vector<uint32_t> raster_triangle;
    int light_index = 0;                // which light of the rig
    uint64_t signature = 0;             // what the overlay was computed for (stale when it changes)
};

struct AccuracyResult {
    std::string label;
    std::string error;                  // non-empty when the reference failed
    bool hard = true;                   // directional, spot, point: lit/shadowed classes
    double misclassified = 0.0;         // fraction of compared pixels (hard lights)
    uint64_t compared = 0, wrong = 0, silhouette = 0;
    double mae = 0.0, rmse = 0.0;
    double seconds = 0.0;
    int width = 0, height = 0;
    std::vector<unsigned char> overlay;  // RGBA8, row 0 at the bottom; alpha 0 on background
    int light_index = 0;
    uint64_t signature = 0;
};

class AccuracyJob {
public:
    // Strips per image: the granularity of progress and cancellation.
    static constexpr int kStrips = 16;

    explicit AccuracyJob(const antumbra::host::Scene& scene);
    ~AccuracyJob();
    AccuracyJob(const AccuracyJob&) = delete;
    AccuracyJob& operator=(const AccuracyJob&) = delete;

    // Starts tracing `request`, cancelling a job still running.
    void start(AccuracyRequest request);
    bool busy() const { return busy_.load(); }
    // Fraction of the current job done, in [0, 1].
    float progress() const { return float(strips_done_.load()) / float(kStrips); }
    // The finished result, once.
    std::optional<AccuracyResult> take();

private:
    void run(AccuracyRequest request);
    void stop();

    struct Tracing;
    std::unique_ptr<Tracing> tracing_;   // the reference scene and tracer: used by the worker only
    std::thread worker_;
    std::atomic<bool> busy_{false}, cancel_{false};
    std::atomic<int> strips_done_{0};
    std::mutex mutex_;
    std::optional<AccuracyResult> result_;
};

}  // namespace viewer
