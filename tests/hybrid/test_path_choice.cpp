// The hybrid's automatic path choice (plugins/hybrid/path_choice), driven by injected
// costs so nothing here depends on the machine's timing: it settles on the cheaper path,
// pays the dearer one only in its probes (fewer as probes keep confirming), does not flip
// between paths within its hysteresis, follows a change of costs, and copes with
// measurements that come late or never.
#include <catch2/catch.hpp>

#include "path_choice.hpp"

#include <cmath>
#include <deque>
#include <functional>
#include <utility>

using antumbra::hybrid::Path;
using antumbra::hybrid::PathChooser;
using antumbra::hybrid::Reason;

namespace {

struct Run {
    int classify_calls = 0, volumes_calls = 0, switches = 0;
    int settled_on_classify = 0, settled_on_volumes = 0;  // calls with reason "measured"
    Path last = Path::classify;
    Reason last_reason = Reason::warming_up;
};

// `calls` calls, each costing cost(path, call index) and measured `latency` calls later.
Run drive(PathChooser& chooser, int calls, const std::function<double(Path, int)>& cost, int latency = 0,
          int first_call = 0) {
    Run run;
    std::deque<std::pair<int, std::pair<Path, double>>> in_flight;  // (due call, measurement)
    bool first = true;
    for (int i = first_call; i < first_call + calls; ++i) {
        while (!in_flight.empty() && in_flight.front().first <= i) {
            chooser.measured(in_flight.front().second.first, in_flight.front().second.second);
            in_flight.pop_front();
        }
        const PathChooser::Decision d = chooser.next();
        if (!first && d.path != run.last) ++run.switches;
        first = false;
        run.last = d.path;
        run.last_reason = d.reason;
        (d.path == Path::classify ? run.classify_calls : run.volumes_calls) += 1;
        if (d.reason == Reason::measured)
            (d.path == Path::classify ? run.settled_on_classify : run.settled_on_volumes) += 1;
        chooser.ran();
        in_flight.push_back({i + latency, {d.path, cost(d.path, i)}});
        if (latency == 0) {
            chooser.measured(in_flight.back().second.first, in_flight.back().second.second);
            in_flight.pop_back();
        }
    }
    return run;
}

std::function<double(Path, int)> fixed(double classify_ms, double volumes_ms) {
    return [=](Path p, int) { return p == Path::classify ? classify_ms : volumes_ms; };
}

}  // namespace

TEST_CASE("path choice: the cheaper path wins, the dearer one runs only in probes", "[path]") {
    for (int latency : {0, 1, 3}) {
        INFO("measurements " << latency << " calls late");
        SECTION("classifying costs more: plain volumes") {
            PathChooser chooser;
            const Run warm = drive(chooser, 20, fixed(30.0, 10.0), latency);
            CHECK(warm.last == Path::volumes);
            CHECK(warm.last_reason == Reason::measured);
            CHECK(chooser.cost(Path::classify) == 30.0);
            CHECK(chooser.cost(Path::volumes) == 10.0);
            const Run steady = drive(chooser, 4000, fixed(30.0, 10.0), latency, 20);
            // Probes: 3 measured calls (plus the latency) at intervals 32, 64, ... 512.
            CHECK(steady.classify_calls > 0);
            CHECK(double(steady.classify_calls) / 4000.0 < 0.03);
            CHECK(steady.last == Path::volumes);
        }
        SECTION("classifying saves: it stays") {
            PathChooser chooser;
            const Run run = drive(chooser, 4000, fixed(10.0, 30.0), latency);
            CHECK(run.last == Path::classify);
            CHECK(double(run.volumes_calls) / 4000.0 < 0.03);
        }
    }
}

TEST_CASE("path choice: within the hysteresis the first path stays", "[path]") {
    // 4 % apart, each call +-3 % of noise: below the 8 % a switch needs.
    PathChooser chooser;
    const Run run = drive(chooser, 3000, [](Path p, int i) {
        const double noise = (i % 3 == 0 ? 1.03 : i % 3 == 1 ? 0.97 : 1.0);
        return (p == Path::classify ? 10.0 : 9.6) * noise;
    });
    CHECK(run.last == Path::classify);
    // Only probes left the classify path, and each came back: 2 switches per probe.
    CHECK(run.switches % 2 == 0);
    CHECK(double(run.volumes_calls) / 3000.0 < 0.03);
}

TEST_CASE("path choice: a change of costs is followed at once", "[path]") {
    PathChooser chooser;
    // Classifying is cheap until call 200, then three times dearer (the view moved onto a
    // large shadow... or off it): the drift of the current path's cost starts a probe.
    auto cost = [](Path p, int i) { return p == Path::classify ? (i < 200 ? 10.0 : 60.0) : 20.0; };
    const Run before = drive(chooser, 200, cost, 1);
    CHECK(before.last == Path::classify);
    const Run after = drive(chooser, 12, cost, 1, 200);
    CHECK(after.last == Path::volumes);
    CHECK(after.last_reason == Reason::measured);
}

TEST_CASE("path choice: without measurements nothing flips", "[path]") {
    PathChooser chooser;
    for (int i = 0; i < 200; ++i) {
        chooser.measured(Path::volumes, std::nan(""));
        chooser.measured(Path::volumes, -1.0);  // "not measured"
        const PathChooser::Decision d = chooser.next();
        CHECK(d.path == Path::classify);
        chooser.ran();
    }
    CHECK(chooser.cost(Path::classify) == 0.0);
    CHECK(chooser.cost(Path::volumes) == 0.0);
}

TEST_CASE("path choice: a one-off spike does not decide", "[path]") {
    // The first classify call of a probe redraws the map and compiles shaders: the least
    // of three leaves that one out.
    PathChooser other;
    int classify_seen = 0;
    const Run run = drive(other, 30, [&](Path p, int) {
        if (p != Path::classify) return 20.0;
        return ++classify_seen == 1 ? 500.0 : 10.0;
    });
    CHECK(run.last == Path::classify);
}

TEST_CASE("path choice: a loaded machine's delays do not decide", "[path]") {
    // A CPU rasterizer preempted by other processes: every call's time is its cost plus a
    // delay of 0 to 150 % (fixed pseudo-random sequence). Classifying costs 10, the
    // volumes 7: whatever the delays, the volumes must win every comparison.
    uint32_t state = 12345u;
    auto delay = [&state]() {
        state = state * 1664525u + 1013904223u;
        const double u = double(state >> 8) / double(1u << 24);
        return u < 0.5 ? 1.0 : 1.0 + 3.0 * (u - 0.5);  // half the calls undisturbed
    };
    for (int trial = 0; trial < 20; ++trial) {
        PathChooser chooser;
        const Run run = drive(chooser, 300, [&](Path p, int) { return (p == Path::classify ? 10.0 : 7.0) * delay(); }, 1);
        INFO("trial " << trial);
        CHECK(run.settled_on_classify == 0);
        CHECK(run.settled_on_volumes > 250);
    }
}
