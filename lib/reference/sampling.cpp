#include "reference/sampling.hpp"

#include <algorithm>
#include <cmath>

namespace antumbra::reference {
namespace {

constexpr double kPi = 3.14159265358979323846;

uint64_t mix64(uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

}  // namespace

uint64_t Random::next_u64() {
    state_ += 0x9E3779B97F4A7C15ull;
    return mix64(state_);
}

double Random::next_unit() { return double(next_u64() >> 11) * 0x1.0p-53; }

uint64_t stream_seed(uint64_t seed, uint64_t pixel, uint64_t purpose) {
    return mix64(mix64(mix64(seed) ^ pixel) ^ (purpose * 0xD6E8FEB86659FD93ull));
}

int strata_per_side(int sample_count) {
    if (sample_count <= 1) return 1;
    return std::max(1, int(std::lround(std::sqrt(double(sample_count)))));
}

glm::dvec2 jittered_point(int i, int j, int k, Random& random) {
    const double u = (i + random.next_unit()) / k;
    const double v = (j + random.next_unit()) / k;
    return {u, v};
}

glm::dvec2 concentric_disc(glm::dvec2 uv) {
    const double a = 2.0 * uv.x - 1.0;
    const double b = 2.0 * uv.y - 1.0;
    if (a == 0.0 && b == 0.0) return {0.0, 0.0};
    double r, phi;
    if (std::fabs(a) > std::fabs(b)) {
        r = a;
        phi = (kPi / 4) * (b / a);
    } else {
        r = b;
        phi = (kPi / 2) - (kPi / 4) * (a / b);
    }
    return {r * std::cos(phi), r * std::sin(phi)};
}

glm::dvec3 uniform_sphere(glm::dvec2 uv) {
    const double z = 1.0 - 2.0 * uv.x;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = 2.0 * kPi * uv.y;
    return {r * std::cos(phi), r * std::sin(phi), z};
}

glm::dvec3 cosine_hemisphere(glm::dvec2 uv) {
    const glm::dvec2 d = concentric_disc(uv);
    const double z = std::sqrt(std::max(0.0, 1.0 - d.x * d.x - d.y * d.y));
    return {d.x, d.y, z};
}

void orthonormal_frame(const glm::dvec3& n, glm::dvec3& tangent, glm::dvec3& bitangent) {
    const double sign = std::copysign(1.0, n.z);
    const double a = -1.0 / (sign + n.z);
    const double b = n.x * n.y * a;
    tangent = glm::dvec3(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x);
    bitangent = glm::dvec3(b, sign + n.y * n.y * a, -n.y);
}

}  // namespace antumbra::reference
