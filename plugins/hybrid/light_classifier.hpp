// The shadow-map half of the hybrid: the light's depth map of the casters (lib/shadow: a 2D
// map for a directional or spot light, the cube block for a point light) and beside it the
// edge map, the light-space footprint of every silhouette edge (lib/volumes' extraction)
// grown by the classification margin, one layer per cube face; then the screen pass that
// sorts every pixel into lit, shadowed or unsure, writes the map's answer where it is sure
// and flags the screen tiles that hold unsure pixels. Without a map (no caster in the
// light's view) every surface is unsure and the plugin skips the classification
// (has_map()), except for the unsure-mask output.
#pragma once

#include "volumes/frame_geometry.hpp"
#include "volumes/silhouettes.hpp"

#include "shadow/light_space.hpp"
#include "shadow/map_inputs.hpp"
#include "plugin/screen_frame.hpp"
#include "shadow/shadow_map_2d.hpp"
#include "shadow/shadow_map_cube.hpp"

#include "gl/objects.hpp"
#include "gl/profiler.hpp"

#include <antumbra/plugin.h>

#include <map>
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

    // Brings the call's light's map, edge map and cell bounds up to date: nothing when that
    // light's entry holds them for the same light generation, casters in reach, settings and
    // fitted frustum (`issued` tells). Each light keeps its own entry (up to kMaxCachedLights). `silhouettes` holds this light's extraction. False with `error` on GL failure.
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

    // Whether update() drew a map for this light (none when no caster is in the light's
    // view): without one every surface pixel is unsure.
    bool has_map() const { return has_map_; }
    int tiles_x() const { return tiles_x_; }
    int tiles_y() const { return tiles_y_; }
    uint64_t gpu_bytes() const;

private:
    struct Key {
        shadow::MapInputs inputs;   // geometry_generation 0 for 2D maps: `casters` says it
        glm::dmat4 view_proj{0.0};  // 2D maps; cube maps: face 0's clip from world
        uint64_t casters = 0;       // 2D maps: shadow::casters_in_reach
        double far_plane = 0.0;     // cube maps
        uint32_t faces = 0;         // cube maps: the faces drawn
        double margin = 0.0;
        bool operator==(const Key& o) const;
    };
    struct EdgeMap {
        gl::Texture texture;  // R8: GL_TEXTURE_2D, or GL_TEXTURE_2D_ARRAY of six faces
        int resolution = 0;
        bool cube = false;
    };
    // One light's maps, kept across calls while its key holds (a static light seen by a
    // moving camera re-runs only the classification and the count): the depth map, the edge
    // map and the cell bounds, and the fit they were drawn with.
    struct LightMaps {
        shadow::ShadowMap2D map;
        shadow::LightSpace light;
        shadow::CubeShadowMap cube;
        shadow::CubeLight cube_light;
        uint32_t cube_valid_faces = 0;  // drawn, or holding no caster (their clear value is right)
        EdgeMap edges;
        gl::Texture cells;  // R32F per map cell: the 4x4 block's curvature bound (kCellBoundsCompute)
        int cells_resolution = 0;
        bool cube_cells = false;
        bool cells_ready = false;  // formed for the map as drawn
        int uses = 0;              // classifications since the map was drawn
        std::optional<Key> key;
        uint64_t last_use = 0;
        uint64_t bytes() const;
    };
    // One layer of the edge map: the light clip it is drawn in, and where edges are cut off.
    struct EdgeView {
        glm::dmat4 clip_from_world{1.0};
        float min_w = -1e30f;
        int layer = -1;     // -1: a 2D edge map
        bool edges = true;  // false: the layer is only cleared (a cube face not drawn)
    };
    LightMaps& entry_for(uint32_t light_id);
    bool update_cube(const GladGLContext& gl, gl::PassProfiler& profiler, const antumbra_call& call,
                     const ClassifierSettings& settings, const volumes::Silhouettes& silhouettes, bool& issued,
                     std::string& error);
    bool ensure_edge_map(const GladGLContext& gl, EdgeMap& edges, int resolution, bool cube, std::string& error);
    void draw_edges(const GladGLContext& gl, const EdgeMap& edges, const antumbra_scene_data& scene,
                    const volumes::Silhouettes& silhouettes, double margin, const std::vector<EdgeView>& views);
    // A reused map: from its second classification on, its cell bounds (formed once here,
    // layer by layer; cube faces not drawn hold their clear value: bound 0).
    // `issued` is set when it forms them (a pass ran: the call is not simply cached).
    bool reuse(const GladGLContext& gl, gl::PassProfiler& profiler, LightMaps& maps, int resolution, bool cube,
               uint32_t drawn_faces, bool& issued, std::string& error);
    void ensure_screen_targets(const GladGLContext& gl, int width, int height, int tile_size);

    // At most this many lights keep their maps; the least recently used goes first (a 1024^2
    // 2D entry holds 9 MiB, a cube entry 54 MiB).
    static constexpr size_t kMaxCachedLights = 8;

    gl::Program edge_program_, mark_program_, mask_program_;
    gl::Program classify_programs_[2][3];  // [from cell bounds][orthographic, perspective, cube map]
    gl::Program cell_bound_programs_[3];   // the same three projections
    gl::VertexArray empty_vao_;
    gl::Sampler nearest_;
    std::map<uint32_t, LightMaps> entries_;  // by light id
    LightMaps* current_ = nullptr;           // this call's light
    uint64_t clock_ = 0;
    bool has_map_ = false;
    bool is_cube_ = false;  // this call's map is the cube (a point light)
    gl::Framebuffer edge_fbo_;
    plugin::ScreenFrame screen_frame_;
    gl::Texture class_image_;
    int class_width_ = 0, class_height_ = 0;
    gl::Buffer tiles_;
    int tiles_x_ = 0, tiles_y_ = 0;
    std::vector<uint32_t> tile_flags_;
};

}  // namespace antumbra::hybrid
