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
    // The same from one technique kept across calls, once its map is cached: the second and
    // third calls classify from the per-cell bounds formed when the map is reused (a static
    // light), where the fresh calls above form each pixel's bound from its 16 texels.
    bool has_cached = false;
    Frame cached;
    std::vector<float> cached_unsure;
    bool cached_drew_map = true;      // the cached calls drew a map pass (they must not)
    bool cached_formed_bounds = false;  // the second call formed the cell bounds
};

// With options.technique unset: fresh techniques (the frame and its mask) and then one kept
// technique called three times (the map drawn, then reused twice). With a technique given:
// that technique's frame and mask only.
HybridFrame render_hybrid(SceneUnderTest& sut, const antumbra::host::Camera& camera, RenderOptions options = {});

// Exact (at most 0.05% misclassified, silhouette pixels apart), and outside the unsure mask
// no compared pixel misclassified at all; for the cached calls too, whose mask must equal the
// fresh one (the cell bounds are the per-pixel bound, formed once). Returns the misclassified
// fraction.
double check_hybrid(const ReferenceImage& reference, const HybridFrame& f, const std::string& label,
                    uint64_t min_compared);

}  // namespace hybrid_test
