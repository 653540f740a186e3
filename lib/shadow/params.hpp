// The parameters every shadow-map technique shares, with stable ids and names, so the
// shadowmap and cubemap plugins (and later ones built on lib/shadow) read the same way to
// a host and a benchmark. A plugin's table starts with these and appends its own with ids
// from kFirstPluginParamId; values are read by id (plugin::param), never by position.
#pragma once

#include "shadow/bias.hpp"
#include "shadow/depth_format.hpp"
#include "shadow/filter.hpp"
#include "shadow/light_space.hpp"

#include "plugin/params.hpp"

#include <antumbra/plugin.h>

#include <vector>

namespace antumbra::shadow {

inline constexpr plugin::Param<int> kParamResolution{1};
inline constexpr plugin::Param<DepthFormat> kParamDepthFormat{2};
inline constexpr plugin::Param<BiasMode> kParamBiasMode{3};
inline constexpr plugin::Param<double> kParamConstantBias{4};
inline constexpr plugin::Param<double> kParamSlopeBias{5};
inline constexpr plugin::Param<double> kParamNormalOffset{6};
inline constexpr plugin::Param<Filter> kParamFilter{7};
inline constexpr plugin::Param<double> kParamFilterRadius{8};
inline constexpr plugin::Param<int> kParamPoissonSamples{9};
// A map technique whose resolve is 0 outside the light's reach (MapTechniqueOf::
// resolve_within_reach) declares this one too (reach_bound_param()).
inline constexpr plugin::Param<bool> kParamReachBound{10};
// A map technique that leaves out casters that cannot shadow any receiver (caster_cull.hpp)
// declares this one (caster_culling_param()).
inline constexpr plugin::Param<bool> kParamCasterCulling{11};
// A map technique whose batch resolves its lights' reach by tiles (tile_light_culling.hpp)
// declares this one (tile_culling_param()).
inline constexpr plugin::Param<bool> kParamTileCulling{12};
// A map technique whose single resolve is split by surface_in_reach() (screen_split.hpp,
// MapTechniqueOf::resolve_split_by_reach) declares this one (screen_split_param()).
inline constexpr plugin::Param<bool> kParamScreenSplit{13};
// Ids from here on are a plugin's own.
inline constexpr uint32_t kFirstPluginParamId = 100;

struct ParamDefaults {
    int resolution = 2048;
    int max_resolution = 16384;
    plugin::Sweep resolution_sweep;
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

// "reach_bound": resolve only over the light's reach's screen rectangle (on by default;
// the mask is the same either way, off is for comparing its cost).
antumbra_param_info reach_bound_param();
// "caster_culling": leave casters that cannot shadow any receiver from the light out of its
// map (on by default; the mask is the same either way, off is for comparing its cost).
antumbra_param_info caster_culling_param();
// "tile_culling": a batch's per-pixel light list is drawn only over the screen tiles some
// light's reach meets (on by default; the masks are the same either way, off is for
// comparing its cost: the list is then drawn over the union of the lights' rectangles).
antumbra_param_info tile_culling_param();
// "screen_split": a single render's resolve first sorts the pixels its map cannot change
// (the background, those out of the light's reach), then runs the filtered lookup only on
// the others (on by default; the mask is the same either way, off is for comparing its
// cost).
antumbra_param_info screen_split_param();

// Reads the shared parameters of a call.
MapSettings read_settings(const antumbra_call& call);
// Reads only the map's storage and bias (resolution .. normal_offset), for techniques that
// filter in their own way and declare only those (arealight, pcss); the filter is none.
MapSettings read_map_settings(const antumbra_call& call);
// The first parameters of common_params(): the map's storage and bias.
constexpr size_t kMapParamCount = 6;

// The map layout these settings ask for: resolution, the depth convention of the format,
// and a margin for the filter's footprint and for receivers the bias moves sideways.
MapLayout map_layout(const MapSettings& settings);

}  // namespace antumbra::shadow
