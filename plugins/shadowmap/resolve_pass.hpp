// The screen pass of the shadowmap technique: per host pixel, reconstruct the surface,
// test the spot cone and range, move the receiver by the bias, and filter the 2D map.
#pragma once

#include "shadow/light_space.hpp"
#include "shadow/params.hpp"
#include "shadow/screen_pass.hpp"
#include "shadow/shadow_map_2d.hpp"

#include <antumbra/plugin.h>

#include <string>

namespace antumbra::shadowmap {

class ResolvePass {
public:
    ResolvePass();
    // Draws into the currently bound output framebuffer (viewport = frame viewport).
    // `map` is null when nothing can shadow (a NO_SHADOWS light, no casters): then only
    // the cone and range decide. Returns false with `error` when a shader fails to build.
    bool draw(const GladGLContext& gl, const antumbra_call& call, const shadow::MapSettings& settings,
              const shadow::LightSpace& light, const shadow::ShadowMap2D* map, std::string& error);

private:
    shadow::ScreenPass pass_;
};

}  // namespace antumbra::shadowmap
