// The screen pass of the cubemap technique: per host pixel, reconstruct the surface, test
// the range, move the receiver by the bias, and filter the cube map in direction space.
#pragma once

#include "shadow/params.hpp"
#include "shadow/screen_pass.hpp"
#include "shadow/shadow_map_cube.hpp"

#include <antumbra/plugin.h>

#include <string>

namespace antumbra::cubemap {

class CubeResolve {
public:
    CubeResolve();
    // `map` is null when nothing can shadow: then only the range decides.
    bool draw(const GladGLContext& gl, const antumbra_call& call, const shadow::MapSettings& settings,
              const shadow::CubeLight& light, const shadow::CubeShadowMap* map, std::string& error);

private:
    shadow::ScreenPass pass_;
};

}  // namespace antumbra::cubemap
