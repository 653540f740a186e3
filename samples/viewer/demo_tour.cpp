#include "demo_tour.hpp"

#include <algorithm>
#include <cmath>

namespace viewer {

DemoTour::DemoTour(std::vector<int> techniques, double seconds_per_shot)
    : techniques_(std::move(techniques)), shot_s_(seconds_per_shot) {}

double DemoTour::length_s() const { return shot_s_ * double(std::max<size_t>(techniques_.size(), 3)); }

TourPose DemoTour::at(double t) const {
    const double length = length_s();
    t = std::fmod(std::max(t, 0.0), length);
    TourPose p;
    p.shot = int(t / shot_s_);
    const double u = t / length;                   // 0..1 over the tour
    const double s = std::fmod(t, shot_s_) / shot_s_;  // 0..1 within the shot
    p.azimuth = 0.35 + 2.0 * M_PI * u;
    p.elevation = 0.45 + 0.25 * std::sin(2.0 * M_PI * u * 2.0);
    // Every other shot moves in close and back out.
    p.zoom = (p.shot % 2 == 1) ? 1.0 - 0.35 * std::sin(M_PI * s) : 1.0;
    p.light_turn = 2.0 * M_PI * u * 1.5;
    if (!techniques_.empty()) {
        const size_t n = techniques_.size();
        p.technique = techniques_[size_t(p.shot) % n];
        if (p.shot % 3 == 2 && n > 1) p.compare = techniques_[size_t(p.shot + 1) % n];
    }
    return p;
}

}  // namespace viewer
