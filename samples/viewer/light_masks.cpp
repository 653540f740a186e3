#include "light_masks.hpp"

#include <cstring>

namespace viewer {

void TechniqueCost::add(const antumbra_stats& s) {
    ++calls;
    gpu_ms += s.gpu_ms;
    passes += s.pass_count;
    draws += s.draw_calls;
    samples += s.samples_passed;
    gpu_memory = s.gpu_memory_bytes;  // what the technique holds after its latest call
    const uint32_t listed = s.pass_count < ANTUMBRA_MAX_PASSES ? s.pass_count : ANTUMBRA_MAX_PASSES;
    for (uint32_t i = 0; i < listed; ++i) {
        const std::string name(s.passes[i].name, strnlen(s.passes[i].name, sizeof s.passes[i].name));
        Pass* found = nullptr;
        for (Pass& p : pass_ms)
            if (p.name == name) found = &p;
        if (!found) {
            pass_ms.push_back({name, 0.0});
            found = &pass_ms.back();
        }
        found->gpu_ms += s.passes[i].gpu_ms;
    }
}

void LightMasks::ensure(int width, int height, size_t count) {
    if (width != width_ || height != height_) {
        masks_.clear();
        width_ = width;
        height_ = height;
    }
    while (masks_.size() < count) {
        antumbra::gl::Texture t = antumbra::gl::make_texture(gl_, GL_TEXTURE_2D);
        gl_.TextureStorage2D(t.get(), 1, GL_R32F, width, height);
        gl_.TextureParameteri(t.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl_.TextureParameteri(t.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        masks_.push_back(std::move(t));
    }
    shadowed_.assign(masks_.size(), false);
}

void LightMasks::fill_lit(size_t index) const {
    const float one = 1.0f;
    gl_.ClearTexImage(masks_[index].get(), 0, GL_RED, GL_FLOAT, &one);
}

bool LightMasks::render_one(TechniqueEntry& t, antumbra_context* context, antumbra_scene* scene, antumbra_light light,
                            antumbra_frame_desc& frame, size_t index, bool measure, TechniqueCost& cost) {
    frame.output_texture = masks_[index].get();
    antumbra_stats stats{};
    stats.struct_size = sizeof stats;
    stats.flags = measure ? ANTUMBRA_STATS_GPU_TIME | ANTUMBRA_STATS_SAMPLES : 0;
    if (antumbra_technique_render(t.handle, scene, light, &frame, &stats) != ANTUMBRA_OK) {
        t.last_error = std::string("render: ") + antumbra_get_error_message(context);
        fill_lit(index);
        return false;
    }
    cost.add(stats);
    return true;
}

void LightMasks::render(TechniqueEntry& t, antumbra_context* context, antumbra_scene* scene,
                        const std::vector<ViewerLight>& lights, antumbra_frame_desc frame, bool measure,
                        TechniqueCost& cost) {
    ensure(width_, height_, lights.size());
    for (size_t i = 0; i < lights.size(); ++i) {
        shadowed_[i] = false;
        if (!lights[i].enabled) continue;
        if (t.ambient_occlusion() || !t.handles(lights[i].desc.type)) {
            fill_lit(i);
            continue;
        }
        shadowed_[i] = render_one(t, context, scene, lights[i].handle, frame, i, measure, cost);
    }
}

void LightMasks::render_ambient(TechniqueEntry& t, antumbra_context* context, antumbra_scene* scene,
                                antumbra_frame_desc frame, bool measure, TechniqueCost& cost) {
    ensure(width_, height_, 1);
    shadowed_[0] = render_one(t, context, scene, antumbra_light{0}, frame, 0, measure, cost);
}

}  // namespace viewer
