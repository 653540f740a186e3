// The cube map of a point light: six 90-degree faces storing distance to the light divided
// by the far distance (linear, so every face stores the same quantity, seamless filtering
// across face borders compares like with like, and precision does not depend on how close
// the near plane is; see docs/shadowmap.md), and the three ways to fill it:
//
//   six_passes            one pass per face; instances whose bounds miss a face's frustum
//                         are not drawn into it
//   geometry_fanout       one pass; a geometry shader emits each triangle to every face
//                         whose frustum it may touch (gl_Layer)
//   geometry_invocations  one pass; a geometry shader with invocations = 6, invocation i
//                         emitting the triangle to face i when it may touch it
//
// All three produce the same texels bit for bit: positions are the same float products in
// every stage (`precise`), face projections are exact permutations, and a triangle or
// instance is skipped only when it lies wholly outside one plane of a face (so clipping
// would have removed all of it anyway).
#pragma once

#include "shadow/bias.hpp"
#include "shadow/caster_geometry.hpp"
#include "shadow/depth_format.hpp"
#include "shadow/light_space.hpp"

#include "gl/objects.hpp"
#include "gl/profiler.hpp"

#include <antumbra/plugin.h>

#include <array>
#include <string>

namespace antumbra::cubemap {

enum class FillMethod : int { six_passes = 0, geometry_fanout = 1, geometry_invocations = 2 };

struct CubeLight {
    glm::dvec3 position{0.0};
    shadow::CubeRange range;
};

class CubeShadowMap {
public:
    bool ensure(const GladGLContext& gl, int resolution, shadow::DepthFormat format, std::string& error);
    // Fills the map; records one profiler pass per face (six_passes) or one in all.
    void render(const GladGLContext& gl, const antumbra_scene_data& scene, const CubeLight& light,
                const shadow::BiasSettings& bias, FillMethod method, gl::PassProfiler& profiler);
    // Binds the map with its comparison sampler (bilinear, LEQUAL) to `unit`.
    void bind_for_lookup(const GladGLContext& gl, GLuint unit) const;

    bool allocated() const { return bool(texture_); }
    uint64_t memory_bytes() const;
    GLuint texture() const { return texture_.get(); }

private:
    bool build_programs(const GladGLContext& gl, std::string& error);
    void draw_instance(const GladGLContext& gl, GLuint program, const antumbra_scene_data& scene,
                       const antumbra_instance_data& inst, const CubeLight& light, const shadow::BiasSettings& bias,
                       gl::PassProfiler& profiler);

    gl::Texture texture_;
    gl::Framebuffer fbo_;
    gl::Sampler compare_;
    std::array<gl::Program, 3> programs_;  // by FillMethod
    shadow::CasterGeometry geometry_;
    int resolution_ = 0;
    shadow::DepthFormat format_ = shadow::DepthFormat::depth32f;
};

}  // namespace antumbra::cubemap
