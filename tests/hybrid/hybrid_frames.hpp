// What the hybrid's tests render and check beyond the volumes harness: the plugin's path,
// a frame with its unsure mask (the debug output, rendered right after with the same
// parameters), and the check every scene gets: exact as volumes is held to, the map's own
// answer outside the mask equal to the reference, and the mask leaving most pixels to the map.
#pragma once

#include "exactness.hpp"
#include "harness.hpp"
#include "reference_check.hpp"

#include <string>
#include <vector>

namespace hybrid_test {

using namespace volumes_test;

const char* hybrid_plugin_path();

struct HybridFrame {
    Frame frame;                 // the visibility
    std::vector<float> unsure;   // 1 where the volumes decided
    double unsure_fraction = 0;  // of the pixels with a surface
};

HybridFrame render_hybrid(SceneUnderTest& sut, const antumbra::host::Camera& camera, RenderOptions options = {});

// Exact (at most 0.05% misclassified, silhouette pixels apart), and outside the unsure mask
// no compared pixel misclassified at all. Returns the misclassified fraction.
double check_hybrid(const ReferenceImage& reference, const HybridFrame& f, const std::string& label,
                    uint64_t min_compared);

}  // namespace hybrid_test
