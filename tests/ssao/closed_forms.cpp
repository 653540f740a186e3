#include "closed_forms.hpp"

#include <algorithm>
#include <cmath>

namespace ssaotest {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double beside_wall(double d, double r) {
    const double a = std::min(1.0, d / r);
    return 1.0 - (std::acos(a) - a * std::sqrt(1.0 - a * a)) / kPi;
}

double in_corner(double d1, double d2, double r) {
    const double a = std::min(1.0, d1 / r), b = std::min(1.0, d2 / r);
    const int steps = 20000;
    double blocked = 0.0;
    for (int i = 0; i < steps; ++i) {
        const double x = -1.0 + (i + 0.5) * 2.0 / steps;
        const double s = std::sqrt(std::max(0.0, 1.0 - x * x));
        // The chord at x: all of it blocked towards the first plane, else its part y <= -b.
        blocked += (x <= -a ? 2.0 * s : std::max(0.0, s - b)) * (2.0 / steps);
    }
    return 1.0 - blocked / kPi;
}

}  // namespace ssaotest
