// Whether the hybrid classifies for a light or counts plain volumes, decided by what each
// path measurably costs (parameter `classify`, automatic). The classification pays a map
// pass, a per-pixel shader and a read-back to save stencil fill; where that fill is cheap
// (a small shadow on screen, a CPU rasterizer where any shader costs more than
// stencil-only fill) the plain volumes are faster, and both are exact, so the choice is
// free to follow the measurements. docs/hybrid.md, "Choosing the path", gives the numbers.
//
// One PathChooser per light. It runs one path, keeps a few of its measured costs, and now
// and then probes the other path for as many measured calls; it switches only when the
// other path's cost is below `switch_ratio` of the current one's (hysteresis: two
// paths within a few percent never flip back and forth), and probes less often each time
// a probe confirms the current path. A change of the current path's cost by more than
// `drift_ratio` (the view or the scene changed) probes again at once.
//
// A path's cost is the least of its last few measurements (8 of the current path, the
// probe's 3 of the other), not their mean or median: what disturbs a GPU timer (the
// machine's other work preempting a CPU rasterizer, a shader compiled on first use, a map
// redrawn once) only ever adds time. A disturbed probe makes the other path look dearer,
// which only delays a switch to the next probe; a wrong switch needs all 8 of the current
// path's measurements disturbed.
//
// Measurements arrive late (a GPU timer read a call or more later, without waiting):
// measured() takes them whenever they come, tagged with the path that produced them.
// Pure CPU logic, no GL: the tests drive it with injected costs.
#pragma once

#include <cstdint>
#include <deque>

namespace antumbra::hybrid {

// The two ways to render a light's shadow (values as ANTUMBRA_HYBRID_PATH_*).
enum class Path : uint32_t { classify = 1, volumes = 2 };

// Why a call ran its path (values as ANTUMBRA_HYBRID_REASON_*).
enum class Reason : uint32_t {
    forced = 1,      // the `classify` parameter names the path
    no_map = 2,      // there is no map to classify with (no caster in the light's view...)
    warming_up = 3,  // automatic: measuring the first path
    probing = 4,     // automatic: measuring the other path
    measured = 5,    // automatic: the cheaper path by the last comparison
};

struct ChoiceTuning {
    int samples = 3;                // measured calls a probe (and the warm-up) takes
    int window = 8;                 // a path's cost: the least of its last this many measurements
    double switch_ratio = 0.92;     // switch when the other path costs less than this fraction
    double drift_ratio = 1.5;       // re-probe when the current cost moves by this factor
    uint32_t first_interval = 32;   // calls between re-probes after a switch
    uint32_t max_interval = 512;    // ... growing to this while probes confirm the current path
    uint32_t probe_call_limit = 16; // a probe ends after this many calls even without results
};

class PathChooser {
public:
    explicit PathChooser(ChoiceTuning tuning = {}) : tuning_(tuning) {}

    struct Decision {
        Path path;
        Reason reason;
    };
    // What the next call runs. Const: a prepare may ask before its render.
    Decision next() const;
    // After a call that ran next()'s path (in automatic mode).
    void ran();
    // A measured cost of one call on `path`, in milliseconds (late is fine).
    void measured(Path path, double ms);

    // The least of `path`'s last `window` measurements, 0 when there is none.
    double cost(Path path) const;
    uint32_t calls_until_probe() const;

private:
    enum class Phase { warming_up, probing, settled };
    static int index(Path p) { return p == Path::classify ? 0 : 1; }
    Path other() const { return current_ == Path::classify ? Path::volumes : Path::classify; }
    void start_probe();
    void finish_probe();
    void settle_unmeasured();
    double least_of_last(Path path, int n) const;

    ChoiceTuning tuning_;
    Path current_ = Path::classify;
    Phase phase_ = Phase::warming_up;
    std::deque<double> recent_[2];
    int probe_samples_ = 0;      // measurements of the probed path since the probe began
    uint32_t calls_in_phase_ = 0;
    uint32_t interval_ = 0;      // settled: calls until the next probe
    double settled_cost_ = 0.0;  // the current path's cost when the last comparison settled
};

}  // namespace antumbra::hybrid
