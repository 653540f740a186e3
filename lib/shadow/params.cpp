#include "shadow/params.hpp"

#include "plugin/technique_base.hpp"

#include <iterator>

namespace antumbra::shadow {

namespace {
const char* const kFormatLabels[] = {"depth16", "depth24", "depth32f"};
const char* const kBiasLabels[] = {"constant", "slope_scaled", "normal_offset", "back_faces"};
const char* const kFilterLabels[] = {"none", "pcf3", "pcf5", "pcf7", "pcf9", "pcf13", "poisson"};
const double kFilterSweep[] = {0, 1, 2, 3, 4, 5, 6};
static_assert(std::size(kFilterLabels) == kFilterCount && std::size(kFilterSweep) == kFilterCount);
}  // namespace

std::vector<antumbra_param_info> common_params(const ParamDefaults& d) {
    using namespace antumbra::plugin;
    const BiasSettings bias;
    const MapSettings map;
    return {
        param_int(kParamResolution, "resolution", "Shadow-map width and height in texels (per cube face for cube maps).",
                  128, d.max_resolution, d.resolution, ANTUMBRA_PARAM_SWEEP | ANTUMBRA_PARAM_LOG_SCALE, d.resolution_sweep),
        param_enum(kParamDepthFormat, "depth_format",
                   "Depth storage: 16- or 24-bit fixed point, or 32-bit float (stored reversed for precision).",
                   kFormatLabels, uint32_t(map.format)),
        param_enum(kParamBiasMode, "bias_mode",
                   "Against self-shadowing: constant offset towards the light, slope-scaled polygon offset, "
                   "normal offset, or casting from back faces only.",
                   kBiasLabels, uint32_t(bias.mode)),
        param_float(kParamConstantBias, "constant_bias",
                    "bias_mode constant: receivers move this many texels towards the light.", 0.0, 64.0,
                    bias.constant_texels),
        param_float(kParamSlopeBias, "slope_bias",
                    "bias_mode slope_scaled (and open meshes under back_faces): polygon offset factor, in texels "
                    "of the caster's own depth slope.",
                    0.0, 16.0, bias.slope_factor),
        param_float(kParamNormalOffset, "normal_offset",
                    "bias_mode normal_offset: receivers move this many texels along their normal "
                    "(times the sine of the light's angle).",
                    0.0, 16.0, bias.normal_offset_texels),
        param_enum(kParamFilter, "filter",
                   "none = one hardware 2x2 comparison; pcfK = K x K percentage-closer filtering from bilinear "
                   "comparisons; poisson = a rotated Poisson disc.",
                   kFilterLabels, uint32_t(map.filter), ANTUMBRA_PARAM_SWEEP, kFilterSweep),
        param_float(kParamFilterRadius, "filter_radius", "filter poisson: disc radius in texels.", 0.5, 16.0,
                    map.filter_radius),
        param_int(kParamPoissonSamples, "poisson_samples", "filter poisson: comparisons per pixel.", 4, 64,
                  map.poisson_samples),
    };
}

MapSettings read_map_settings(const antumbra_call& call) {
    using plugin::param;
    MapSettings s;
    s.resolution = param(call, kParamResolution);
    s.format = param(call, kParamDepthFormat);
    s.bias.mode = param(call, kParamBiasMode);
    s.bias.constant_texels = param(call, kParamConstantBias);
    s.bias.slope_factor = param(call, kParamSlopeBias);
    s.bias.normal_offset_texels = param(call, kParamNormalOffset);
    s.filter = Filter::none;
    return s;
}

MapSettings read_settings(const antumbra_call& call) {
    using plugin::param;
    MapSettings s = read_map_settings(call);
    s.filter = param(call, kParamFilter);
    s.filter_radius = param(call, kParamFilterRadius);
    s.poisson_samples = param(call, kParamPoissonSamples);
    return s;
}

MapLayout map_layout(const MapSettings& settings) {
    MapLayout layout;
    layout.resolution = settings.resolution;
    layout.reversed_depth = depth_format_info(settings.format).reversed;
    layout.pad_texels = filter_reach_texels(settings.filter, settings.filter_radius) +
                        receiver_offset(settings.bias).along_normal + 1.0;
    return layout;
}

antumbra_param_info reach_bound_param() {
    return plugin::param_bool(kParamReachBound, "reach_bound",
                              "Run the filtered resolve only over the screen rectangle the light's reach (cone, "
                              "range) can cover, and write the rest (unlit, or 1 on the background) without the "
                              "map. The mask is the same either way.",
                              true);
}

antumbra_param_info caster_culling_param() {
    return plugin::param_bool(kParamCasterCulling, "caster_culling",
                              "Leave out of the light's map every caster that no segment from the light to a "
                              "receiver can enter (a ground under everything). The mask is the same either way.",
                              true);
}

antumbra_param_info tile_culling_param() {
    return plugin::param_bool(kParamTileCulling, "tile_culling",
                              "In a batch, draw the per-pixel light list only over the 16x16 screen tiles whose "
                              "depth some light's reach meets (the depth reduced once per batch), instead of over "
                              "the union of the lights' rectangles. The masks are the same either way.",
                              true);
}

antumbra_param_info screen_split_param() {
    return plugin::param_bool(kParamScreenSplit, "screen_split",
                              "Resolve in two passes: a cheap one writes the pixels the map cannot change (the "
                              "background, those outside the light's cone and range) and marks the rest in a depth "
                              "buffer of the plugin's own (2 bytes a pixel), then the filtered lookup runs only "
                              "where marked, rejected before the fragment shader. The mask is the same either way.",
                              true);
}

}  // namespace antumbra::shadow
