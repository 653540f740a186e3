// Deterministic random numbers and the maps from the unit square that turn stratified
// points into stratified samples of a disc, a sphere and a cosine-weighted hemisphere.
#ifndef ANTUMBRA_REFERENCE_SAMPLING_HPP
#define ANTUMBRA_REFERENCE_SAMPLING_HPP

#include <cstdint>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace antumbra::reference {

// splitmix64 (Steele, Lea, Flood 2014): tiny, fast, and every 64-bit seed gives a good
// stream, which is what one independent stream per pixel needs.
class Random {
public:
    explicit Random(uint64_t seed) : state_(seed) {}
    uint64_t next_u64();
    // Uniform in [0, 1), 53 random bits.
    double next_unit();

private:
    uint64_t state_;
};

// The seed of one pixel's stream for one purpose, so a pixel's samples do not depend on
// which thread traced it or in which order.
uint64_t stream_seed(uint64_t seed, uint64_t pixel, uint64_t purpose);

// The side k of the k x k strata for a requested sample count: the nearest square, >= 1.
int strata_per_side(int sample_count);

// The jittered point of stratum (i, j) of a k x k grid.
glm::dvec2 jittered_point(int i, int j, int k, Random& random);

// Shirley & Chiu's concentric map of [0,1)^2 onto the unit disc: area preserving and of
// low distortion, so strata of the square stay compact strata of the disc.
glm::dvec2 concentric_disc(glm::dvec2 uv);

// Uniform by area on the unit sphere (Archimedes: z uniform in [-1, 1]).
glm::dvec3 uniform_sphere(glm::dvec2 uv);

// A unit vector about +z with density cos(theta) / pi (Malley: lift the concentric disc).
glm::dvec3 cosine_hemisphere(glm::dvec2 uv);

// Two unit vectors completing n (unit) to a right-handed orthonormal frame, without the
// loss of precision near n = -z of the classic branch-free formula (Duff et al.,
// "Building an Orthonormal Basis, Revisited", JCGT 2017).
void orthonormal_frame(const glm::dvec3& n, glm::dvec3& tangent, glm::dvec3& bitangent);

}  // namespace antumbra::reference

#endif
