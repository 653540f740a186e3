#include "volume_samples.hpp"

#include "volumes/frame_geometry.hpp"

#include <vector>

namespace antumbra::arealight {

bool VolumeSamples::ensure(const GladGLContext& gl, std::string& error) {
    return volumes_.ensure_resources(gl, error);
}

void VolumeSamples::count(const GladGLContext& gl, gl::PassProfiler& profiler, const antumbra_call& call,
                          const glm::dvec3& position, uint32_t bits) {
    // The sample as a point light of its own: same id and range, its own position, and a
    // generation no earlier sample had, so the extraction cache never returns another's.
    antumbra_plugin_light sample = *call.light;
    sample.desc.type = ANTUMBRA_LIGHT_POINT;
    sample.desc.flags &= ~uint32_t(ANTUMBRA_LIGHT_NO_SHADOWS);
    for (int k = 0; k < 3; ++k) sample.desc.position[k] = position[k];
    sample.generation = ++generation_;
    antumbra_call sample_call = call;
    sample_call.light = &sample;

    bool issued = false;
    volumes_.prepare(gl, profiler, sample_call, volumes::kSilhouette, issued);
    const volumes::DepthConvention depth = volumes::depth_convention(*call.frame);
    const std::vector<volumes::InstancePlan> plans =
        volumes_.plan(gl, sample_call, depth, volumes::kSilhouette, volumes::kAutomatic);
    volumes_.begin_volumes(gl, depth);
    profiler.begin_pass("sample_volumes");
    gl.StencilMask(bits);
    const GLint zero = 0;
    gl.ClearBufferiv(GL_STENCIL, 0, &zero);  // only the granted bits, only in the scissor box
    profiler.count_draw();
    gl.Enable(GL_STENCIL_TEST);
    gl.StencilFunc(GL_ALWAYS, 0, bits);
    volumes_.draw(gl, profiler, sample_call, plans, depth, false);
    profiler.end_pass();
}

uint32_t granted_counting_bits(const antumbra_plugin_frame& frame) {
    if (frame.depth_stencil.name == 0) return 0;
    return volumes::counting_bits(frame.stencil_mask);
}

}  // namespace antumbra::arealight
