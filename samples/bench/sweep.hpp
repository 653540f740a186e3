// The configurations to measure, made from each plugin's own parameter descriptions: no
// technique is named here. A parameter flagged ANTUMBRA_PARAM_SWEEP contributes its sweep
// values; everything else stays at its default.
#pragma once

#include <antumbra/antumbra.h>

#include <string>
#include <vector>

namespace bench {

struct ParamValue {
    uint32_t id;
    std::string name;
    double value;
    std::string text;  // the enum label, or the number
    bool is_default;
};

struct Configuration {
    antumbra_plugin* plugin = nullptr;
    std::string technique;
    std::vector<ParamValue> params;  // every parameter of the technique
    bool is_default = true;          // every parameter at its default
    // "resolution=1024 filter=pcf5" (the non-default values), or "defaults".
    std::string label() const;
};

enum class SweepMode { OneAtATime, Full, Quick };

// The default configuration first, then the swept ones. `only` (names) restricts the
// sweep to those parameters; empty = every parameter flagged ANTUMBRA_PARAM_SWEEP.
std::vector<Configuration> configurations(antumbra_plugin* plugin, SweepMode mode,
                                          const std::vector<std::string>& only = {});

}  // namespace bench
