// Tiled light culling for a batch's resolve (the Forward+ / tiled-deferred design): the
// host's depth is reduced once per batch to one view-space box per 16x16 tile (the box of
// the surface points the resolve reconstructs there, background left out), each light's
// reach (a spot's cone cut at its range, a point light's range sphere) is tested against
// every tile's box, and only the tiles some light reaches are drawn, each as a quad that
// carries the mask of the lights reaching it. A pixel of such a tile then loops over its
// tile's lights only; a tile no light reaches is not drawn at all (the caller fills it).
//
// Everything stays on the GPU: one compute dispatch reduces the depth, one per group of
// lights tests them and appends the tiles they reach to that group's list, whose length is
// the instance count of an indirect draw. Nothing is read back, so the CPU never waits.
//
// Conservative by construction: the box holds every reconstructed point of its tile
// (padded by far more than the rounding between the compute and the fragment stage), and
// each light's reach is widened beyond the resolve's own surface_in_reach() margins, so a
// light is left out of a tile only where surface_visibility() returns 0 on every pixel of
// it: masks are bit for bit those of the untiled resolve. A tile with a non-finite point
// (a depth at an infinite far plane that is not the background) gets every light.
//
// Context rule: every call runs inside a plugin call whose state scope covers indexed
// buffer slots 0-1, the indirect buffer, the VAO and program bindings and texture units
// 0-1 (the default scope does). The GL objects live as long as the TileLightCulling.
#pragma once

#include "gl/objects.hpp"
#include "plugin/screen_frame.hpp"

#include <antumbra/plugin.h>

#include <cstdint>
#include <string>
#include <vector>

namespace antumbra::shadow {

// Lights one tile's mask holds: one group of a batch's resolve (batch_resolve.hpp).
constexpr int kMaxTileLights = 8;

// A light's reach as the tile test reads it, in the frame's camera view space.
struct TileLightReach {
    bool bounded = false;             // false: every tile with a surface (directional, range 0)
    double position[3] = {0, 0, 0};   // the light
    double direction[3] = {0, 0, -1}; // unit, the way light travels (spot)
    double range = 0.0;
    double cos_cone = -1.0;           // <= 0: no cone test (points, spots of 90 degrees or more)
};

// The reach of `light` in `frame`'s view space: spots their cone and range, points their
// range; anything unbounded gives bounded = false.
TileLightReach tile_light_reach(const antumbra_plugin_frame& frame, const antumbra_plugin_light_desc& light);

class TileLightCulling {
public:
    static constexpr int kTile = 16;  // pixels per tile side (the reduction's work group)

    // Reduces frame.depth_texture over frame.viewport to per-tile boxes, and readies
    // `groups` empty tile lists. Once per batch, before cull(). False with `error` when the
    // programs do not build (the caller resolves without tiles).
    bool reduce(const GladGLContext& gl, const antumbra_plugin_frame& frame, int groups, std::string& error);
    // Tests lights[0 .. count-1] (count <= kMaxTileLights; bit i of a tile's mask is
    // lights[i]) against every tile and writes list `group` (< reduce's groups).
    void cull(const GladGLContext& gl, const TileLightReach* lights, int count, int group);
    // Draws list `group`'s tiles with `program`, whose vertex stage is kGlslTileQuadVertex:
    // six vertices per tile, one instance per tile, the count taken from the GPU's own list.
    // Into the bound framebuffer, viewport and scissor (the frame's).
    void draw(const GladGLContext& gl, GLuint program, int group);

    // Diagnostics and tests (waits for the GPU): the tiles of list `group` as
    // (column, row, light mask), in no particular order.
    struct Tile {
        int column, row;
        uint32_t lights;
    };
    std::vector<Tile> read_list(const GladGLContext& gl, int group) const;
    int columns() const { return columns_; }
    int rows() const { return rows_; }

private:
    bool build(const GladGLContext& gl, std::string& error);

    gl::Program reduce_program_, cull_program_;
    gl::Buffer boxes_;     // two vec4 per tile: (min, state), (max, 0)
    gl::Buffer entries_;   // per group, per tile: (column | row << 16, light mask)
    gl::Buffer commands_;  // per group: DrawArraysIndirectCommand (6, tiles, 0, 0)
    gl::VertexArray tile_vao_;
    plugin::ScreenFrame frame_;
    int columns_ = 0, rows_ = 0, groups_ = 0;
    size_t box_capacity_ = 0, entry_capacity_ = 0, command_capacity_ = 0;  // in tiles, entries, groups
    bool failed_ = false;
    std::string error_;
};

// The vertex stage of a tiled draw (TileLightCulling::draw): places instance i's quad over
// its tile (clipped to the viewport) and hands the fragment stage the tile's light mask as
// `flat in uint v_tile_lights`. Reads u_viewport (as kGlslScreenFrame declares it).
extern const char* const kGlslTileQuadVertex;

}  // namespace antumbra::shadow
