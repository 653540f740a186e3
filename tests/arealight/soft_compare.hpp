// Soft-shadow techniques against the ray-traced reference: a frame's visibility, the
// reference's (with a stated number of light samples, cached under the shared reference
// cache), and compare_soft over the compared pixels (docs/accuracy.md).
#pragma once

#include "harness.hpp"
#include "raster_surfaces.hpp"

#include "reference/reference.hpp"

#include <deque>
#include <memory>

namespace arealighttest {

using namespace shadowtest;
namespace ref = antumbra::reference;

// Reference light samples per pixel (k x k stratified). With 4096 a straight penumbra
// edge crossing a pixel's strata leaves a per-pixel standard deviation near
// sqrt(64 * 1/4) / 4096 = 0.002, and at most sqrt(V (1 - V) / 4096) <= 0.008: well below
// the errors the tests bound (measured: tests "reference noise").
constexpr int kReferenceSamples = 4096;

struct Soft {
    Frame frame;
    ref::VisibilityImage reference;
    ref::RasterSurfaces raster;
    ref::SoftMetrics metrics;
};

// A model from assets/models standing on a ground plane under the default area light of
// `type` for its bounds, that light's size scaled by `size_scale`.
Scene model_with_light(const char* model, const char* name, antumbra_light_type type, double size_scale = 1.0);
// Close to the model, where its penumbrae cover many pixels (the ground plane is 3 model
// diagonals wide, so the bounds' radius is about 2.1 diagonals): a square `size` view.
Camera close_view(const Scene& s, int size);

class SoftWorld {
public:
    explicit SoftWorld(Scene scene);
    World& world() { return world_; }
    const Scene& scene() const { return world_.scene(); }
    // The reference of light `light` from `camera` with `samples` per pixel and `seed`.
    const ref::VisibilityImage& reference(size_t light, const Camera& camera, int samples = kReferenceSamples,
                                          uint64_t seed = 1);
    Soft compare(Technique& technique, size_t light, const Camera& camera, const std::string& save_as = {});

private:
    World world_;
    std::unique_ptr<ref::Tracer> tracer_;
    ref::ResultCache cache_;
    // A deque: reference() hands out references that must survive later insertions.
    std::deque<std::pair<std::string, ref::VisibilityImage>> images_;
};

}  // namespace arealighttest
