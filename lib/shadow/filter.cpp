#include "shadow/filter.hpp"

#include <cmath>
#include <cstdint>

namespace antumbra::shadow {

int pcf_size(Filter filter) {
    switch (filter) {
    case Filter::none: return 1;
    case Filter::pcf3: return 3;
    case Filter::pcf5: return 5;
    case Filter::pcf7: return 7;
    case Filter::pcf9: return 9;
    case Filter::pcf13: return 13;
    case Filter::poisson: return 0;
    }
    return 1;
}

int filter_taps(Filter filter, int poisson_samples) {
    if (filter == Filter::poisson) return poisson_samples;
    const int m = (pcf_size(filter) + 1) / 2;
    return m * m;
}

double filter_reach_texels(Filter filter, double poisson_radius) {
    if (filter == Filter::poisson) return poisson_radius + 1.0;
    return 0.5 * double(pcf_size(filter)) + 0.5;
}

std::vector<glm::vec2> poisson_disc(int count) {
    // Mitchell's best candidate: each new point is the farthest of many random candidates
    // from the points so far, which approximates a Poisson disc for any count.
    uint32_t state = 0x9E3779B9u;
    auto next = [&state]() {
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        return double(state) / 4294967296.0;
    };
    std::vector<glm::dvec2> points;
    while (int(points.size()) < count) {
        glm::dvec2 best(0.0);
        double best_d = -1.0;
        const int candidates = 8 * (int(points.size()) + 1);
        for (int c = 0; c < candidates; ++c) {
            // Uniform in the disc: sqrt for the radius.
            const double r = std::sqrt(next()), a = 6.283185307179586 * next();
            const glm::dvec2 p(r * std::cos(a), r * std::sin(a));
            double d = 1e9;
            for (const glm::dvec2& q : points) d = std::min(d, glm::length(p - q));
            if (d > best_d) {
                best_d = d;
                best = p;
            }
        }
        points.push_back(best);
    }
    std::vector<glm::vec2> out;
    for (const glm::dvec2& p : points) out.emplace_back(float(p.x), float(p.y));
    return out;
}

std::string filter_defines(Filter filter, int poisson_samples) {
    // Off-centre taps need the receiver's plane; a single centred one does not.
    const std::string off_centre =
        std::string("#define SHADOW_OFF_CENTRE_TAPS ") + (filter == Filter::none ? "0" : "1") + "\n";
    if (filter == Filter::poisson)
        return off_centre + "#define SHADOW_POISSON_SAMPLES " + std::to_string(poisson_samples) + "\n";
    return off_centre + "#define SHADOW_PCF_RADIUS " + std::to_string((pcf_size(filter) - 1) / 2) + "\n";
}

}  // namespace antumbra::shadow
