#include "settings.hpp"

#include "shaders.hpp"

namespace ssao {

namespace {

using antumbra::plugin::param_enum;
using antumbra::plugin::param_float;
using antumbra::plugin::param_int;

const char* const kMethods[] = {"crytek", "hemisphere", "thesis_disc", "horizon"};
const char* const kHalos[] = {"none", "attenuate", "range_discard", "two_layer"};
const char* const kScales[] = {"full", "half"};
const char* const kLayerFaces[] = {"front", "front_and_back"};
const char* const kOutlines[] = {"auto", "upsample", "recompute"};
const double kMethodSweep[] = {0, 1, 2, 3};
const double kHaloSweep[] = {0, 1, 2, 3};
const double kSampleSweep[] = {4, 8, 16, 32};
const double kBlurSweep[] = {0, 1, 2, 4};
const double kScaleSweep[] = {0, 1};
const double kOutlineSweep[] = {0, 1, 2};

const Settings kDefaults{};

const antumbra_param_info kParams[] = {
    param_enum(kParamMethod, "method",
               "crytek: sphere about the point (greys flat surfaces); hemisphere: about the normal; "
               "thesis_disc: screen-space disc weighted by the normal; horizon: GTAO-style horizons, cosine-weighted",
               kMethods, uint32_t(kDefaults.method), ANTUMBRA_PARAM_SWEEP, kMethodSweep),
    param_enum(kParamHalo, "halo",
               "what keeps a near figure from darkening the wall behind it: none; attenuate (fade past the radius); "
               "range_discard (drop samples past the radius); two_layer (a dropped sample reads a second depth layer)",
               kHalos, uint32_t(kDefaults.halo), ANTUMBRA_PARAM_SWEEP, kHaloSweep),
    param_float(kParamRadius, "radius",
                "world distance within which surfaces occlude (the reference's ao_radius)", 1e-6, 1e9,
                kDefaults.radius),
    param_int(kParamSamples, "samples",
              "samples per pixel (horizon: slices x steps x 2 sides; 2 steps a side below 16 samples, else 4)", 4,
              kMaxSamples, kDefaults.samples, ANTUMBRA_PARAM_SWEEP, kSampleSweep),
    param_int(kParamBlur, "blur", "depth-aware bilateral blur radius in AO pixels; 0 = off", 0, 8, kDefaults.blur,
              ANTUMBRA_PARAM_SWEEP, kBlurSweep),
    param_enum(kParamResolutionScale, "resolution_scale",
               "occlusion computed at full or half resolution (then upsampled, depth-aware)", kScales,
               kDefaults.scale == 2 ? 1u : 0u, ANTUMBRA_PARAM_SWEEP, kScaleSweep),
    param_float(kParamMinSeparation, "min_separation",
                "two_layer: the second layer lies at least this fraction of the radius behind the first", 0.0, 4.0,
                kDefaults.min_separation),
    param_enum(kParamLayerFaces, "layer_faces",
               "two_layer: front faces only (the next surface behind, e.g. the wall behind a figure) or front and "
               "back faces (also the figure's own far side: its thickness, which occludes what is under it)",
               kLayerFaces, kDefaults.layer_back_faces ? 1u : 0u),
    param_enum(kParamOutlines, "outlines",
               "half resolution: pixels whose AO-grid neighbours lie on another surface (a figure's outline) take "
               "the depth-aware upsample, or are computed again at full resolution in one more pass (with the second "
               "layer at full resolution); auto: recompute with two_layer for thesis_disc and horizon, else upsample",
               kOutlines, uint32_t(kDefaults.outlines), ANTUMBRA_PARAM_SWEEP, kOutlineSweep),
    param_float(kParamThickness, "thickness",
                "horizon with range_discard or two_layer: the depth a surface is taken to have behind its front where "
                "no second layer gives its back, as a fraction of the radius (the visibility bitmask's thickness)",
                0.0, 64.0, kDefaults.thickness),
};

}  // namespace

antumbra::plugin::ParamList param_table() { return kParams; }

Settings read_settings(const antumbra_call& call) {
    using antumbra::plugin::param;
    Settings s;
    s.method = param(call, kParamMethod);
    s.halo = param(call, kParamHalo);
    s.radius = param(call, kParamRadius);
    s.samples = param(call, kParamSamples);
    s.blur = param(call, kParamBlur);
    s.scale = param(call, kParamResolutionScale) != 0 ? 2 : 1;
    s.min_separation = param(call, kParamMinSeparation);
    s.layer_back_faces = param(call, kParamLayerFaces);
    s.outlines = param(call, kParamOutlines);
    s.thickness = param(call, kParamThickness);
    return s;
}

}  // namespace ssao
