#include "kernels.hpp"

#include <cmath>

namespace ssao {

namespace {

constexpr double kPi = 3.14159265358979323846;

double radical_inverse(unsigned i, unsigned base) {
    double result = 0.0, digit = 1.0 / base;
    for (; i > 0; i /= base, digit /= base) result += double(i % base) * digit;
    return result;
}

// Radius of point i: quadratic in a second low-discrepancy sequence, so radius and
// direction are not correlated.
double radius_of(int i) {
    const double u = radical_inverse(unsigned(i) + 1u, 3);
    return 0.1 + 0.9 * u * u;
}

}  // namespace

std::vector<glm::vec3> sample_kernel(Method method, int count) {
    std::vector<glm::vec3> out;
    out.reserve(size_t(count));
    const double golden_angle = kPi * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < count; ++i) {
        const double u = (i + 0.5) / count;  // Hammersley's first coordinate
        const double phi = i * golden_angle;
        glm::dvec3 p(0.0);
        if (method == Method::crytek) {
            const double z = 1.0 - 2.0 * u, s = std::sqrt(std::max(0.0, 1.0 - z * z));
            p = glm::dvec3(s * std::cos(phi), s * std::sin(phi), z) * radius_of(i);
        } else if (method == Method::hemisphere) {
            // Malley: a point of the disc lifted onto the hemisphere is cosine-distributed.
            const double r = std::sqrt(u);
            p = glm::dvec3(r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0, 1.0 - u))) * radius_of(i);
        } else if (method == Method::thesis_disc) {
            const double r = std::sqrt(u);  // Vogel's spiral: even density over the disc
            p = glm::dvec3(r * std::cos(phi), r * std::sin(phi), 0.0);
        }
        out.emplace_back(p);
    }
    return out;
}

}  // namespace ssao
