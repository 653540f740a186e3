// The screen passes of the arealight technique. The resolve reads every sample's map
// from one texture unit (a sampler2DArrayShadow) and sums in float inside the shader, so
// N dim contributions never round in an 8-bit target and no texture-unit limit applies.
// When the maps of one frame do not fit the memory budget at once, each batch's resolve
// adds its sums into a float target of the technique's own and a last pass divides.
#pragma once

#include "shadow/array_lookup.hpp"
#include "shadow/caster_spheres.hpp"
#include "shadow/params.hpp"
#include "plugin/screen_frame.hpp"
#include "plugin/screen_split.hpp"

#include "gl/objects.hpp"

#include <antumbra/plugin.h>

#include <string>
#include <vector>

namespace antumbra::arealight {

class UnsureRegionBuffer;

struct ResolveRange {
    int first_layer = 0;    // in the layer data; the maps of the range start at array slot 0
    int layer_count = 0;
    int total_samples = 0;  // N of the whole frame (the denominator for rect and disc)
    // false: the reference's conditions without occlusion (emits towards p, above its
    // horizon, in range): nothing casts, or the caller counts occlusion in the stencil.
    bool has_maps = true;
    bool accumulate = false;
    // Adaptive: the first `coarse` layers decide alone where they agree (all see the light
    // or none does); only where they disagree are the rest read. 0 = read every layer.
    int coarse = 0;
    // Adaptive in two stages (unsure_region.hpp): `classify` reads the coarse layers only,
    // writes their estimate everywhere and flags the pixels where they disagree;
    // `refine` then reads every layer, only at the flagged pixels (the rest keep the
    // classify pass's value). Both need the unsure-region buffer bound.
    enum class Stage { whole, classify, refine } stage = Stage::whole;
    // refine: every pixel of the listed tiles (volumes), not only the flagged ones (maps).
    bool whole_tiles = false;
};

class Resolve {
public:
    // Draws into the bound framebuffer (viewport and scissor set by the caller); the maps
    // and layers must be bound. With range.accumulate, writes the sums (lit, faced,
    // stand-in lit, stand-ins) for additive blending and nothing on the background
    // (normalize writes it); else the visible fraction into red. A rect's or disc's
    // fraction is lit / N; a sphere's is lit / faced, or, where no sample faces p, that of
    // the samples standing in (each one's segment to p enters the sphere where p sees it).
    // With maps, they are read only where a caster drawn into them (`may_cast`, per scene
    // instance) may shadow p (caster_spheres.hpp); elsewhere p's samples count unoccluded.
    // The refine stage draws the tiles `unsure` lists (it must be given for that stage).
    bool draw(const GladGLContext& gl, const antumbra_call& call, const shadow::MapSettings& settings,
              const ResolveRange& range, const shadow::CasterReach& reach, const std::vector<bool>& may_cast,
              std::string& error, UnsureRegionBuffer* unsure = nullptr);
    // Draws the last draw() issued (2 when split).
    int draws() const { return draws_; }
    // GPU memory of the split resolve's depth buffer (plugin/screen_split.hpp).
    uint64_t gpu_bytes() const { return split_.bytes(); }
    // The last pass of accumulation: reads `accumulated` (RGBA32F sums) and writes the fraction
    // (1 on the background). With `coarse_samples` > 0 (adaptive), a pixel outside the tiles
    // the bound unsure-region buffer lists summed only that many (a rect's or disc's
    // divisor): the volumes' refinement adds every pixel of the listed tiles.
    bool normalize(const GladGLContext& gl, const antumbra_call& call, GLuint accumulated, int total_samples,
                   std::string& error, int coarse_samples = 0);
    // Adaptive with volumes: reads the coarse samples' sums in `accumulated` and, in the
    // bound unsure-region buffer, flags the pixels where they disagree (or p's horizon cuts
    // the light) and lists their tiles; writes no colour (the caller masks it off; the
    // target may be `accumulated` itself after a texture barrier).
    bool classify_sums(const GladGLContext& gl, const antumbra_call& call, GLuint accumulated, int coarse_samples,
                       std::string& error);

private:
    void draw_fullscreen(const GladGLContext& gl);
    // Binds `program`, the frame, the sums in `accumulated` (unit 4) and the light's type:
    // what the passes reading the float target share.
    void use_reading_sums(const GladGLContext& gl, GLuint program, const antumbra_call& call, GLuint accumulated);

    gl::Program resolve_[3];  // per Stage
    gl::Program sort_;        // the split's sort pass (stage whole)
    plugin::ScreenSplit split_;
    int draws_ = 0;
    gl::Program normalize_[2];  // fixed, adaptive
    gl::Program classify_sums_;
    gl::VertexArray empty_vao_;
    plugin::ScreenFrame frame_;
};

}  // namespace antumbra::arealight
