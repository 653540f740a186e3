// Shadow-map filters, shared by every map technique (2D and cube).
//
//   none     one hardware comparison with linear filtering: GL compares the 2x2 texels
//            around the sample and blends the results bilinearly
//   pcfK     K x K percentage-closer filtering: the average of K x K bilinear comparisons
//            one texel apart, computed exactly with ((K+1)/2)^2 bilinear comparisons (each
//            covers a 2x2 footprint; their positions and weights reproduce the K x K sum)
//   poisson  bilinear comparisons on a Poisson disc of `filter_radius` texels, rotated
//            per pixel (interleaved gradient noise) so banding turns into fine noise
#pragma once

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace antumbra::shadow {

enum class Filter : int { none = 0, pcf3, pcf5, pcf7, pcf9, pcf13, poisson };
constexpr int kFilterCount = 7;

// K of a PCF filter (1 for none), 0 for poisson.
int pcf_size(Filter filter);
// Comparisons per pixel.
int filter_taps(Filter filter, int poisson_samples);
// How far from the sample point, in texels, the filter reads (for map margins).
double filter_reach_texels(Filter filter, double poisson_radius);

// `count` points in the unit disc, well spread (best-candidate sampling with a fixed
// seed: the same points on every run and machine).
std::vector<glm::vec2> poisson_disc(int count);

// The #defines that select the filter in kGlslFilterKernels (and SHADOW_OFF_CENTRE_TAPS,
// 0 or 1: whether the lookup needs the receiver's plane).
std::string filter_defines(Filter filter, int poisson_samples);

}  // namespace antumbra::shadow
