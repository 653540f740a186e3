// The ssao plugin's parameters: their descriptions (the plugin's table) and the values of
// one call read into a struct.
#pragma once

#include <antumbra/antumbra.h>

#include <cstdint>

namespace ssao {

enum class Method : int { crytek = 0, hemisphere = 1, thesis_disc = 2, horizon = 3 };
enum class Halo : int { none = 0, attenuate = 1, range_discard = 2, two_layer = 3 };

struct Settings {
    Method method = Method::horizon;
    Halo halo = Halo::range_discard;
    double radius = 0.5;           // world units: the reference's ao_radius
    int samples = 8;
    int blur = 2;                  // bilateral radius in AO-grid pixels, 0 = off
    int scale = 2;                 // 1 full resolution, 2 half
    double min_separation = 0.25;  // second layer: at least this fraction of the radius behind
    bool layer_back_faces = false; // second layer: back faces too (Mara's form)
};

// Parameter ids (stable) are their indices here.
enum ParamId : uint32_t {
    kParamMethod = 0,
    kParamHalo = 1,
    kParamRadius = 2,
    kParamSamples = 3,
    kParamBlur = 4,
    kParamResolutionScale = 5,
    kParamMinSeparation = 6,
    kParamLayerFaces = 7,
    kParamCount = 8
};

const antumbra_param_info* param_table();
Settings read_settings(const double* params);

}  // namespace ssao
