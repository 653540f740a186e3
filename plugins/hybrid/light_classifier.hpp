// The shadow-map half of the hybrid: for a directional or spot light, the 2D depth map of
// the casters (lib/shadow) and beside it the edge map, the light-space footprint of every
// silhouette edge (lib/volumes' extraction) grown by the classification margin; then the
// screen pass that sorts every pixel into lit, shadowed or unsure, writes the map's answer
// where it is sure and flags the screen tiles that hold unsure pixels. A point light has no
// map here yet: every surface is unsure, and the plugin skips the classification then
// (has_map()), except for the unsure-mask output.
#pragma once

#include "volumes/frame_geometry.hpp"
#include "volumes/silhouettes.hpp"

#include "shadow/light_space.hpp"
#include "shadow/map_inputs.hpp"
#include "plugin/screen_frame.hpp"
#include "shadow/shadow_map_2d.hpp"

#include "gl/objects.hpp"
#include "gl/profiler.hpp"

#include <antumbra/plugin.h>

#include <optional>
#include <string>
#include <vector>

namespace antumbra::hybrid {

struct ClassifierSettings {
    int resolution = 1024;
    double margin = 1.0;  // scales every tolerance; 0 = the bare map (not exact)
    int tile_size = 16;
};

class LightClassifier {
public:
    bool ensure_programs(const GladGLContext& gl, std::string& error);

    // Brings the map and the edge map up to date for the call's light (nothing when the
    // light, the casters, the settings and the fitted frustum are as they were; `issued`
    // tells). `silhouettes` holds this light's extraction. False with `error` on GL failure.
    bool update(const GladGLContext& gl, gl::PassProfiler& profiler, const antumbra_call& call,
                const ClassifierSettings& settings, const volumes::Silhouettes& silhouettes, bool& issued,
                std::string& error);

    // Into the bound output (viewport and scissor set): 0 where the map is sure of shadow,
    // untouched elsewhere; the class image and the tile flags for the rest. Returns the
    // tile flags (read back: the volume pass's scissors are chosen on the CPU).
    const std::vector<uint32_t>& classify(const GladGLContext& gl, gl::PassProfiler& profiler,
                                          const antumbra_call& call, const ClassifierSettings& settings,
                                          const volumes::DepthConvention& depth);

    // The class image's unsure pixels, as the pass that marks them in the stencil and as
    // the debug mask (1 unsure, 0 elsewhere) reads them.
    void draw_unsure(const GladGLContext& gl, const antumbra_plugin_frame& frame, bool mask_output) const;

    // Whether update() drew a map for this light (none for a point light, or when no caster
    // is in the light's view): without one every surface pixel is unsure.
    bool has_map() const { return has_map_; }
    int tiles_x() const { return tiles_x_; }
    int tiles_y() const { return tiles_y_; }
    uint64_t gpu_bytes() const;

private:
    struct Key {
        shadow::MapInputs inputs;
        glm::dmat4 view_proj{0.0};
        double margin = 0.0;
        bool operator==(const Key& o) const;
    };
    bool ensure_edge_map(const GladGLContext& gl, int resolution, std::string& error);
    void draw_edges(const GladGLContext& gl, const antumbra_scene_data& scene, const volumes::Silhouettes& silhouettes,
                    double margin);
    void ensure_screen_targets(const GladGLContext& gl, int width, int height, int tile_size);

    gl::Program edge_program_, mark_program_, mask_program_;
    gl::Program classify_programs_[2];  // orthographic and perspective maps
    gl::VertexArray empty_vao_;
    gl::Sampler nearest_;
    shadow::ShadowMap2D map_;
    shadow::LightSpace light_;
    bool has_map_ = false;
    gl::Texture edges_;
    gl::Framebuffer edge_fbo_;
    int edge_resolution_ = 0;
    std::optional<Key> key_;
    plugin::ScreenFrame screen_frame_;
    gl::Texture class_image_;
    int class_width_ = 0, class_height_ = 0;
    gl::Buffer tiles_;
    int tiles_x_ = 0, tiles_y_ = 0;
    std::vector<uint32_t> tile_flags_;
};

}  // namespace antumbra::hybrid
