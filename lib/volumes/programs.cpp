#include "volumes/programs.hpp"

#include "volumes/shaders.hpp"

#include "gl/shader.hpp"
#include "shadow/glsl.hpp"

#include <vector>

namespace antumbra::volumes {

bool Programs::build(const GladGLContext& context, std::string& error) {
    using gl::ShaderStage;
    namespace s = shaders;
    const std::string common = s::kVolumeCommon;
    const std::string compute = common + s::kComputeCommon;
    std::vector<gl::ProgramJob> jobs = {
        {&classify, "classify", {{GL_COMPUTE_SHADER, s::kClassifyCompute}}, compute},
        {&silhouettes, "silhouettes", {{GL_COMPUTE_SHADER, s::kSilhouetteCompute}}, compute},
        {&sides, "sides", {{GL_VERTEX_SHADER, s::kSidesVertex}, {GL_FRAGMENT_SHADER, s::kEmptyFragment}}, common},
        {&caps, "caps", {{GL_VERTEX_SHADER, s::kCapsVertex}, {GL_FRAGMENT_SHADER, s::kEmptyFragment}}, common},
        {&triangles, "per-triangle volumes",
         {{GL_VERTEX_SHADER, s::kTriangleVertex},
          {GL_GEOMETRY_SHADER, s::kTriangleGeometry},
          {GL_FRAGMENT_SHADER, s::kEmptyFragment}},
         common},
        {&light, "light reach",
         {{GL_VERTEX_SHADER, gl::kFullscreenVertexShader},
          {GL_FRAGMENT_SHADER, std::string(plugin::kGlslScreenFrame) + s::kLightFragment}},
         ""},
        {&resolve, "resolve", {{GL_VERTEX_SHADER, s::kResolveVertex}, {GL_FRAGMENT_SHADER, s::kResolveFragment}},
         ""},
    };
    return gl::build_programs(context, jobs, error);
}

}  // namespace antumbra::volumes
