// The screen pass of the cubemap technique: per host pixel, reconstruct the surface, test
// the range, move the receiver by the bias, and filter the cube map in direction space.
#pragma once

#include "cube_shadow_map.hpp"

#include "shadow/params.hpp"
#include "shadow/screen_frame.hpp"

#include "gl/objects.hpp"

#include <antumbra/plugin.h>

#include <map>
#include <string>
#include <utility>

namespace antumbra::cubemap {

class CubeResolve {
public:
    // `map` is null when nothing can shadow: then only the range decides.
    bool draw(const GladGLContext& gl, const antumbra_call& call, const shadow::MapSettings& settings,
              const CubeLight& light, const CubeShadowMap* map, std::string& error);

private:
    GLuint program_for(const GladGLContext& gl, shadow::Filter filter, int poisson_samples, std::string& error);

    std::map<std::pair<int, int>, gl::Program> programs_;
    gl::VertexArray empty_vao_;
    shadow::ScreenFrame frame_;
};

}  // namespace antumbra::cubemap
