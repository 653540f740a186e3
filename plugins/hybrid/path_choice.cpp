#include "path_choice.hpp"

#include <algorithm>
#include <cstddef>

namespace antumbra::hybrid {

PathChooser::Decision PathChooser::next() const {
    switch (phase_) {
    case Phase::warming_up: return {current_, Reason::warming_up};
    case Phase::probing: return {other(), Reason::probing};
    case Phase::settled: break;
    }
    return {current_, Reason::measured};
}

void PathChooser::ran() {
    ++calls_in_phase_;
    switch (phase_) {
    case Phase::warming_up:
        // No measurement of the first path in all this time (a timer that reads nothing on
        // this driver): without a cost to compare, there is nothing to probe for.
        if (calls_in_phase_ >= tuning_.probe_call_limit) settle_unmeasured();
        break;
    case Phase::probing:
        if (calls_in_phase_ >= tuning_.probe_call_limit) finish_probe();
        break;
    case Phase::settled:
        if (calls_in_phase_ < interval_) break;
        if (recent_[index(current_)].empty())
            settle_unmeasured();
        else
            start_probe();
        break;
    }
}

void PathChooser::measured(Path path, double ms) {
    if (!(ms >= 0.0)) return;  // NaN or negative: not a measurement
    std::deque<double>& r = recent_[index(path)];
    r.push_back(ms);
    while (int(r.size()) > std::max(tuning_.samples, tuning_.window)) r.pop_front();
    if (phase_ == Phase::probing && path == other()) {
        if (++probe_samples_ >= tuning_.samples) finish_probe();
    } else if (phase_ == Phase::warming_up && path == current_ && int(r.size()) >= tuning_.samples) {
        start_probe();
    } else if (phase_ == Phase::settled && path == current_ && settled_cost_ > 0.0 &&
               calls_in_phase_ >= uint32_t(2 * tuning_.samples)) {
        // Only once the recent samples are all from this settled stretch.
        const double now = cost(current_);
        if (now > settled_cost_ * tuning_.drift_ratio || now * tuning_.drift_ratio < settled_cost_) {
            interval_ = tuning_.first_interval;
            start_probe();
        }
    }
}

double PathChooser::cost(Path path) const { return least_of_last(path, tuning_.window); }

double PathChooser::least_of_last(Path path, int n) const {
    const std::deque<double>& r = recent_[index(path)];
    const size_t count = std::min(r.size(), size_t(std::max(n, 0)));
    if (count == 0) return 0.0;
    return *std::min_element(r.end() - std::ptrdiff_t(count), r.end());
}

uint32_t PathChooser::calls_until_probe() const {
    return phase_ == Phase::settled && interval_ > calls_in_phase_ ? interval_ - calls_in_phase_ : 0;
}

void PathChooser::start_probe() {
    phase_ = Phase::probing;
    calls_in_phase_ = 0;
    probe_samples_ = 0;
}

void PathChooser::settle_unmeasured() {
    phase_ = Phase::settled;
    calls_in_phase_ = 0;
    interval_ = interval_ == 0 ? tuning_.first_interval : std::min(interval_ * 2, tuning_.max_interval);
    settled_cost_ = 0.0;
}

void PathChooser::finish_probe() {
    // The other path counts only by what this probe measured (older samples are from
    // another view, another scene state).
    const double mine = cost(current_), theirs = least_of_last(other(), probe_samples_);
    const bool have_mine = !recent_[index(current_)].empty(), have_theirs = probe_samples_ > 0;
    const bool switched = have_theirs && (!have_mine || theirs < mine * tuning_.switch_ratio);
    if (switched) {
        current_ = other();
        interval_ = tuning_.first_interval;
    } else {
        interval_ = interval_ == 0 ? tuning_.first_interval : std::min(interval_ * 2, tuning_.max_interval);
    }
    phase_ = Phase::settled;
    calls_in_phase_ = 0;
    settled_cost_ = cost(current_);
}

}  // namespace antumbra::hybrid
