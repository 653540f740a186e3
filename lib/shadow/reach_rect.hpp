// The window rectangle a light's reach can cover: a conservative bound on the pixels whose
// resolve depends on the light's map. Outside its reach (a spot's cone cut at its range, a
// point light's range sphere) a map technique's resolve writes what needs no map, 0 on a
// surface and 1 on the background (reach_fill.hpp), so only this rectangle runs the
// filtered lookup, and a light reaching a tenth of the screen costs about a tenth of a
// full-screen resolve, in a single render and in a batch alike.
//
// The bound is of the set the resolve's own GLSL tests (the spot in camera view space, the
// point light in world space relative to the light), widened by a margin far above float
// rounding of that test and of the depth reconstruction, and by one pixel; it is clipped at
// the camera's near plane before projecting, so a reach around or behind the camera is
// bounded correctly. No GL: plain math on the frame's double matrices.
#pragma once

#include <antumbra/plugin.h>

#include <optional>

namespace antumbra::shadow {

// Pixels [x, x + width) x [y, y + height) in window coordinates, inside the viewport.
// Empty (width or height 0) when the reach is nowhere on screen.
struct PixelRect {
    int x = 0, y = 0, width = 0, height = 0;
    bool empty() const { return width <= 0 || height <= 0; }
    bool operator==(const PixelRect& o) const {
        return x == o.x && y == o.y && width == o.width && height == o.height;
    }
};

// The rectangle of `light`'s reach in `frame`'s viewport; none when the reach is unbounded
// (directional lights, range 0) or the bound would not be smaller than the viewport, so
// the caller resolves the whole viewport as before. Spot lights use the cone and the
// range; point lights the range. Other light types: none.
std::optional<PixelRect> reach_rect(const antumbra_plugin_frame& frame, const antumbra_plugin_light_desc& light);

// Whether `light`'s reach is bounded at all (a spot or point light with a finite range):
// reach_rect gives none for such a light only when its rectangle is the whole viewport.
bool has_finite_reach(const antumbra_plugin_light_desc& light);

}  // namespace antumbra::shadow
