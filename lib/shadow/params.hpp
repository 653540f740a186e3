// The parameters every shadow-map technique shares, with stable ids and names, so the
// shadowmap and cubemap plugins (and later ones built on lib/shadow) read the same way to
// a host and a benchmark. A plugin's table starts with these, in this order (params[i] of
// a call is by index), and appends its own with ids from kFirstPluginParamId.
#pragma once

#include "shadow/bias.hpp"
#include "shadow/depth_format.hpp"
#include "shadow/filter.hpp"
#include "shadow/light_space.hpp"

#include <antumbra/antumbra.h>

#include <vector>

namespace antumbra::shadow {

enum ParamId : uint32_t {
    kParamResolution = 1,
    kParamDepthFormat = 2,
    kParamBiasMode = 3,
    kParamConstantBias = 4,
    kParamSlopeBias = 5,
    kParamNormalOffset = 6,
    kParamFilter = 7,
    kParamFilterRadius = 8,
    kParamPoissonSamples = 9,
    kFirstPluginParamId = 100
};
constexpr uint32_t kCommonParamCount = 9;
// The leading parameters that say how a map is stored and biased (resolution .. normal
// offset), for techniques that filter in their own way (arealight, pcss).
constexpr uint32_t kMapParamCount = 6;

struct ParamDefaults {
    int resolution = 2048;
    int max_resolution = 16384;
    const double* resolution_sweep = nullptr;
    uint32_t resolution_sweep_count = 0;
};

// The shared parameter descriptions (static strings; valid while the plugin is loaded).
std::vector<antumbra_param_info> common_params(const ParamDefaults& defaults);

struct MapSettings {
    int resolution = 2048;
    DepthFormat format = DepthFormat::depth32f;
    BiasSettings bias;
    Filter filter = Filter::pcf3;
    double filter_radius = 2.0;
    int poisson_samples = 16;
};

// Reads the shared parameters from a call's values (the first kCommonParamCount).
MapSettings read_settings(const double* params);
// Reads only the first kMapParamCount (a table that starts with those and not the
// filter's); the filter is left at none.
MapSettings read_map_settings(const double* params);

// The map layout these settings ask for: resolution, the depth convention of the format,
// and a margin for the filter's footprint and for receivers the bias moves sideways.
MapLayout map_layout(const MapSettings& settings);

}  // namespace antumbra::shadow
