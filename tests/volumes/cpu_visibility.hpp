// A brute-force CPU oracle, independent of the plugin's code: for each pixel, the surface
// point the rasterizer saw (the pixel-centre ray against the triangle in the G-buffer's id,
// in double), its hard visibility by the definition of docs/accuracy.md (light on the
// camera-facing side, inside range and cone, segment to the light hitting no caster), and
// the exact count the stencil must hold: per casting instance, the triangles the segment
// crosses (light-facing ones only for a closed mesh with the light outside its box).
// Pixels where the answer hangs on a tie (a crossing through an edge, a surface edge-on to
// the light, a rasterized surface that another one hides within depth precision: the
// reference's silhouette pixels) are marked ambiguous and left out.
// O(pixels x triangles): small scenes only.
#pragma once

#include "harness.hpp"

#include <cstdint>
#include <vector>

namespace volumes_test {

struct PixelTruth {
    enum Kind : uint8_t { kBackground, kBackFacing, kAmbiguous, kCompared };
    Kind kind = kBackground;
    bool lit = true;
    int count = 0;  // the stencil count (before wrapping) a correct technique leaves
};

std::vector<PixelTruth> cpu_visibility(const antumbra::host::Scene& scene, const antumbra::host::Camera& camera,
                                       const antumbra_light_desc& light, const Frame& frame);

// Over compared pixels: how many, how many the technique's mask gets wrong (< 0.5 = shadow),
// and how many leave a stencil count other than the truth modulo 2^bits.
struct Comparison {
    size_t compared = 0, misclassified = 0, wrong_count = 0, shadowed = 0;
    double misclassified_fraction() const { return compared ? double(misclassified) / double(compared) : 0.0; }
    double wrong_count_fraction() const { return compared ? double(wrong_count) / double(compared) : 0.0; }
};
Comparison compare(const std::vector<PixelTruth>& truth, const Frame& frame, uint32_t count_bits = 0xFF);

// Writes mask, truth and difference side by side (for looking at a failure).
void write_comparison_png(const std::string& path, const std::vector<PixelTruth>& truth, const Frame& frame);

}  // namespace volumes_test
