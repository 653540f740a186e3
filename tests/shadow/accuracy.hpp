// A technique's frame against the ray-traced reference of the same scene, camera and
// light (lib/reference, docs/accuracy.md): the hard-shadow metrics, and how many compared
// pixels lie on the reference's own shadow edges.
#pragma once

#include "harness.hpp"
#include "raster_surfaces.hpp"

#include "reference/reference.hpp"

#include <memory>

namespace shadowtest {

struct Accuracy {
    antumbra::reference::HardMetrics hard;
    // Compared pixels with a 4-neighbour that is compared and of the other reference class:
    // where a map's texel grid decides, which no resolution removes at a fixed image size.
    size_t edge_pixels = 0;
    // Misclassified pixels that are not on such an edge.
    size_t misclassified_off_edges = 0;
};

// A frame, its reference and how they compare.
struct Comparison {
    Frame frame;
    antumbra::reference::VisibilityImage reference;
    Accuracy accuracy;
};

// A world and the reference tracer of its scene (built once).
class ReferenceWorld {
public:
    explicit ReferenceWorld(Scene scene);
    World& world() { return world_; }
    const Scene& scene() const { return world_.scene(); }
    // Renders the technique and compares it with the reference (traced once per camera
    // and light, kept in memory).
    Comparison compare(Technique& technique, size_t light, const Camera& camera, const std::string& save_as = {});
    Accuracy measure(Technique& technique, size_t light, const Camera& camera, const std::string& save_as = {}) {
        return compare(technique, light, camera, save_as).accuracy;
    }

private:
    World world_;
    std::unique_ptr<antumbra::reference::Tracer> tracer_;
};

}  // namespace shadowtest
