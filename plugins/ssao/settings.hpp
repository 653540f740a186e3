// The ssao plugin's parameters: their descriptions (the plugin's table) and the values of
// one call read into a struct.
#pragma once

#include "plugin/params.hpp"

#include <antumbra/plugin.h>

namespace ssao {

enum class Method : int { crytek = 0, hemisphere = 1, thesis_disc = 2, horizon = 3 };
enum class Halo : int { none = 0, attenuate = 1, range_discard = 2, two_layer = 3 };
// Half resolution: host pixels whose 2x2 grid pixels are not all on their surface (a
// figure's outline) take the upsample, or are computed again at full resolution.
enum class Outlines : int { automatic = 0, upsample = 1, recompute = 2 };

// The defaults are the tuning's choice (docs/ssao.md, "Tuning"): the lowest error within
// the budget of 1.5 times the unshadowed frame, measured on llvmpipe: the disc at
// 4 samples with no blur pass (at half resolution the occlusion pass's own 2x2 quad
// filter). A blur pass costs about a tenth of a frame there before it reads anything;
// 8 samples lower the training MAE by a sixth for about 0.07 of a frame more.
struct Settings {
    Method method = Method::thesis_disc;
    Halo halo = Halo::range_discard;
    double radius = 0.5;           // world units: the reference's ao_radius
    int samples = 4;
    int blur = 0;                  // bilateral radius in AO-grid pixels, 0 = off
    int scale = 2;                 // 1 full resolution, 2 half
    double min_separation = 0.25;  // second layer: at least this fraction of the radius behind
    bool layer_back_faces = true;  // second layer: back faces too, which bound the first surface's solid
    Outlines outlines = Outlines::automatic;
    // horizon with range_discard or two_layer: how deep a surface is taken to be behind its
    // front, as a fraction of the radius, where no second layer gives its back (the
    // visibility bitmask's thickness; tuned on the training scenes, docs/ssao.md).
    double thickness = 1.0;

    // Whether outline pixels are computed again at full resolution (half resolution only).
    // Automatic: with two_layer, whose gain is at outlines, for the methods that integrate
    // directions (disc, horizon). The volume methods' own error beside a seam is larger at
    // full resolution than after the upsample (hemisphere, wall view: halo MAE 0.0317
    // recomputed, 0.0286 upsampled), and two layers change little for them.
    bool recompute_outlines() const {
        if (scale == 1 || outlines == Outlines::upsample) return false;
        return outlines == Outlines::recompute ||
               (halo == Halo::two_layer && (method == Method::thesis_disc || method == Method::horizon));
    }
};

// Parameter ids (stable).
constexpr antumbra::plugin::Param<Method> kParamMethod{0};
constexpr antumbra::plugin::Param<Halo> kParamHalo{1};
constexpr antumbra::plugin::Param<double> kParamRadius{2};
constexpr antumbra::plugin::Param<int> kParamSamples{3};
constexpr antumbra::plugin::Param<int> kParamBlur{4};
constexpr antumbra::plugin::Param<int> kParamResolutionScale{5};  // 0 full, 1 half
constexpr antumbra::plugin::Param<double> kParamMinSeparation{6};
constexpr antumbra::plugin::Param<bool> kParamLayerFaces{7};      // 0 front, 1 front and back
constexpr antumbra::plugin::Param<Outlines> kParamOutlines{8};
constexpr antumbra::plugin::Param<double> kParamThickness{9};

antumbra::plugin::ParamList param_table();
Settings read_settings(const antumbra_call& call);

}  // namespace ssao
