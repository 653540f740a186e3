// A technique's visibility masks for every light of the rig, and what producing them cost.
//
// Today that is one antumbra_technique_render per light into that light's own mask: the
// ABI has no many-lights call yet. LightMasks::render is the one place that loop lives, so
// when the batch call arrives it replaces the loop (one call, every mask) and the shading
// pass, which already reads all masks at once, does not change.
#pragma once

#include "light_rig.hpp"
#include "technique_set.hpp"

#include "gl/objects.hpp"

#include <string>
#include <vector>

namespace viewer {

// The stats of every render call of one technique in one frame, summed.
struct TechniqueCost {
    struct Pass {
        std::string name;
        double gpu_ms = 0.0;
    };
    int calls = 0;
    double gpu_ms = 0.0;
    uint32_t passes = 0, draws = 0;
    uint64_t samples = 0, gpu_memory = 0;
    std::vector<Pass> pass_ms;  // by pass name, in first-seen order, summed over lights
    void add(const antumbra_stats& stats);
};

class LightMasks {
public:
    explicit LightMasks(const GladGLContext& gl) : gl_(gl) {}

    // Makes `count` R32F masks of width x height (re-made when the size changes).
    void ensure(int width, int height, size_t count);
    GLuint mask(size_t index) const { return index < masks_.size() ? masks_[index].get() : 0; }
    // Whether the technique shadowed light `index` this frame (false: the mask is all 1,
    // because the technique does not handle the light's type or the call failed).
    bool shadowed(size_t index) const { return index < shadowed_.size() && shadowed_[index]; }

    // Visibility of each light into mask(i). With `measure`, GPU time and fragments per
    // pass are queried (costs flushes: it is what the cost plot shows).
    void render(TechniqueEntry& technique, antumbra_context* context, antumbra_scene* scene,
                const std::vector<ViewerLight>& lights, antumbra_frame_desc frame, bool measure, TechniqueCost& cost);
    // An ambient-occlusion technique's accessibility into mask(0).
    void render_ambient(TechniqueEntry& technique, antumbra_context* context, antumbra_scene* scene,
                        antumbra_frame_desc frame, bool measure, TechniqueCost& cost);

    // For a host of the masks other than a technique (the planner writes them itself):
    // whether light `index`'s mask holds this frame's visibility, and a mask that reads lit.
    void mark(size_t index, bool shadowed) {
        if (index < shadowed_.size()) shadowed_[index] = shadowed;
    }
    void fill_lit(size_t index) const;

private:
    bool render_one(TechniqueEntry& technique, antumbra_context* context, antumbra_scene* scene, antumbra_light light,
                    antumbra_frame_desc& frame, size_t index, bool measure, TechniqueCost& cost);
    const GladGLContext& gl_;
    std::vector<antumbra::gl::Texture> masks_;
    std::vector<bool> shadowed_;
    int width_ = 0, height_ = 0;
};

}  // namespace viewer
