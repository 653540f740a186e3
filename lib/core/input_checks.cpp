// Numeric checks of host input that must hold at any scale: a matrix is singular because
// its columns are dependent, not because its determinant underflowed; a direction of
// length 1e300 is as good as one of length 1.
#include "core/internal.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>

namespace antumbra::core {

namespace {

// Below this, a determinant of unit columns means the columns are dependent to within
// double rounding of typical inputs (Hadamard: it is 1 for orthogonal columns).
constexpr double kSingularRatio = 1e-12;

// Scales a column to unit length without overflow; false for a zero column.
template <int N>
bool unit_column(const double* in, double* out) {
    double largest = 0.0;
    for (int i = 0; i < N; ++i) largest = std::max(largest, std::fabs(in[i]));
    if (largest == 0.0) return false;
    double sum = 0.0;
    for (int i = 0; i < N; ++i) {
        out[i] = in[i] / largest;
        sum += out[i] * out[i];
    }
    const double len = std::sqrt(sum);
    for (int i = 0; i < N; ++i) out[i] /= len;
    return true;
}

}  // namespace

bool is_singular(const double m[16]) {
    const bool affine = m[3] == 0.0 && m[7] == 0.0 && m[11] == 0.0 && m[15] == 1.0;
    if (affine) {
        glm::dmat3 l(1.0);
        for (int c = 0; c < 3; ++c) {
            double col[3];
            const double in[3] = {m[4 * c], m[4 * c + 1], m[4 * c + 2]};
            if (!unit_column<3>(in, col)) return true;
            l[c] = glm::dvec3(col[0], col[1], col[2]);
        }
        return !(std::fabs(glm::determinant(l)) > kSingularRatio);
    }
    glm::dmat4 g(1.0);
    for (int c = 0; c < 4; ++c) {
        double col[4];
        if (!unit_column<4>(m + 4 * c, col)) return true;
        g[c] = glm::dvec4(col[0], col[1], col[2], col[3]);
    }
    return !(std::fabs(glm::determinant(g)) > kSingularRatio);
}

bool normalize3(const double in[3], double out[3]) { return unit_column<3>(in, out); }

const char* light_type_name(uint32_t type) {
    switch (type) {
    case ANTUMBRA_LIGHT_NONE: return "none";
    case ANTUMBRA_LIGHT_DIRECTIONAL: return "directional";
    case ANTUMBRA_LIGHT_SPOT: return "spot";
    case ANTUMBRA_LIGHT_POINT: return "point";
    case ANTUMBRA_LIGHT_AREA_RECT: return "area rect";
    case ANTUMBRA_LIGHT_AREA_DISC: return "area disc";
    case ANTUMBRA_LIGHT_AREA_SPHERE: return "area sphere";
    default: return "unknown";
    }
}

}  // namespace antumbra::core
