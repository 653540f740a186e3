// The screen pass of a batch of lights (antumbra.light_batch/1): one full-screen draw
// resolves up to kMaxBatchLights lights of one technique into as many outputs (colour
// attachments 0 .. n-1, red only), sharing the pixel's depth fetch, its reconstructed
// surface and its normals (SCREEN_FRAME_ONE_SURFACE) among the lights.
//
// The program is the single screen pass's GLSL (screen_programs.hpp) compiled with
// SHADOW_BATCH_LIGHTS: every LIGHT_UNIFORM of the lookup and of the technique's
// surface_visibility() becomes a global that main loads from a per-light uniform array
// ("u_range_of[i]") before light i, and light i's map is read from unit kUnitShadowMap + i.
// Each light runs exactly the code and values of its single render, so its mask is the
// same bit for bit.
//
// Context rule: every call runs inside a plugin call (the caller's state scope must cover
// texture units 0 .. kUnitShadowMap + kMaxBatchLights - 1 and restores what is bound
// here). The GL objects live as long as the BatchResolve.
#pragma once

#include "shadow/light_uniforms.hpp"
#include "shadow/params.hpp"
#include "shadow/tile_light_culling.hpp"

#include "gl/objects.hpp"
#include "plugin/screen_frame.hpp"

#include <antumbra/plugin.h>

#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace antumbra::shadow {

// Lights per draw: GL 4.5 guarantees 8 draw buffers and colour attachments.
constexpr int kMaxBatchLights = 8;

// The name to set light `index`'s value of `name` under: `name` itself for a single
// render (index < 0), else "name_of[index]".
std::string light_uniform_name(const char* name, int index);

class BatchResolve {
public:
    // `lookup` is kGlslLookup2D or kGlslLookupCube with `lookup_uniforms` its per-light
    // uniforms, `surface`
    // the technique's surface_visibility() and `surface_uniforms` its LIGHT_UNIFORMs;
    // the strings are static.
    BatchResolve(const char* lookup, std::vector<LightUniform> lookup_uniforms, const char* surface,
                 std::vector<LightUniform> surface_uniforms);

    // The program for the settings' filter with the frame bound and the settings'
    // uniforms set; 0 with `error` when it does not build.
    GLuint begin(const GladGLContext& gl, const antumbra_plugin_frame& frame, const MapSettings& settings,
                 std::string& error);
    // Binds outputs[0 .. count-1] (count <= kMaxBatchLights) as the colour attachments of
    // a framebuffer of its own, the viewport and scissor to the frame's viewport, red
    // writes only; then draws once with `program`, whose lights 0 .. count-1 must be set.
    // False with `error` when the framebuffer is incomplete.
    bool draw(const GladGLContext& gl, GLuint program, const antumbra_plugin_frame& frame, const uint32_t* outputs,
              int count, std::string& error);

    // The per-pixel light list (2D maps only, their technique's GLSL defining
    // `bool surface_in_reach(ivec2 px, float depth)`, false only where surface_visibility
    // returns 0): one draw resolves up to kMaxBatchLights lights whose maps are layers of
    // one 2D array (bound to kUnitShadowMap; light i's layer in "u_layer_of[i]"). Each pixel
    // first tests every light's reach (cheap), then runs the lookup only for the lights
    // that reach it, in a loop over that bit set: a block of pixels pays for the most lights
    // any of its pixels has, not for every light whose rectangle covers it (on a CPU driver
    // an `if` runs under a lane mask and skips nothing; a loop stops when no lane is left). The
    // others get surface_visibility's value outside its reach: 0, or 1 on the background.
    // Each light computes its single render's code on its values: the same mask bit for
    // bit. begin_list is begin() for that program; draw_within is draw() scissored to
    // (x, y, width, height).
    GLuint begin_list(const GladGLContext& gl, const antumbra_plugin_frame& frame, const MapSettings& settings,
                      std::string& error);
    bool draw_within(const GladGLContext& gl, GLuint program, const antumbra_plugin_frame& frame,
                     const uint32_t* outputs, int count, const int32_t scissor[4], std::string& error);
    // The light list over tiles (tile_light_culling.hpp): the same program with the tile
    // quads' vertex stage, each pixel testing only the lights of its tile's mask, drawn over
    // only the tiles of `tiles`' list `group` (the others are the caller's to fill).
    // begin_tiled is begin_list for that program; draw_tiles binds the outputs as
    // bind_outputs does and draws the list.
    GLuint begin_tiled(const GladGLContext& gl, const antumbra_plugin_frame& frame, const MapSettings& settings,
                       std::string& error);
    bool draw_tiles(const GladGLContext& gl, GLuint program, const antumbra_plugin_frame& frame,
                    const uint32_t* outputs, int count, TileLightCulling& tiles, int group, std::string& error);
    // draw()'s binding alone: outputs[0 .. count-1] as colour attachments 0 .. count-1 of
    // the batch's framebuffer, bound with the frame's viewport and scissor (scissor test
    // on), red writes only; for the passes a batch draws with other programs (the fill
    // outside the lights' reach, a light's resolve inside its rectangle).
    bool bind_outputs(const GladGLContext& gl, const antumbra_plugin_frame& frame, const uint32_t* outputs, int count,
                      std::string& error);

private:
    // The three mains: every light per pixel, the per-pixel light list, the list within tiles.
    enum class Main { every_light, list, tiled_list };
    std::string fragment_source() const;
    std::string list_fragment_source() const;
    GLuint program_for(const GladGLContext& gl, const antumbra_plugin_frame& frame, const MapSettings& settings,
                       Main main, std::string& error);

    const char* lookup_;
    const char* surface_;
    std::vector<LightUniform> uniforms_;  // the lookup's, then the surface's
    std::map<std::tuple<int, int, Main>, gl::Program> programs_;  // by (filter, Poisson samples, main)
    plugin::ScreenFrame frame_;
    gl::Framebuffer fbo_;
    gl::VertexArray empty_vao_;
};

}  // namespace antumbra::shadow
