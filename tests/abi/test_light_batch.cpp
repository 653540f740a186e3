// The library's two paths of antumbra_technique_render_lights: a plugin offering
// "antumbra.light_batch/1" (the test plugin `batcher`) gets one call with frozen views of
// the batch and its outputs, and its masks equal its single renders; a plugin without it
// is driven by the per-light loop with the same result (the conformance suite's [batch]
// test, for every plugin). The GL state is as before.
#include <catch2/catch.hpp>

#include "gl/state.hpp"
#include "one_box_fixture.hpp"

#include <antumbra/ext/light_batch.h>

#include <string>

namespace {

std::vector<float> red(const antumbra::host::EglContext& egl, GLuint texture, int w, int h) {
    return antumbra::host::read_red_float(egl.gl(), texture, w, h);
}

void check_batch_equals_singles(OneBoxFixture& f, antumbra_light_result expected_result) {
    const GladGLContext& gl = f.egl.gl();
    const int w = f.gbuffer.width(), h = f.gbuffer.height();
    const std::vector<antumbra_light>& lights = f.registered->lights();
    std::vector<std::vector<float>> single;
    for (antumbra_light l : lights) {
        REQUIRE(f.render(l) == ANTUMBRA_OK);
        single.push_back(red(f.egl, f.gbuffer.visibility(), w, h));
    }
    REQUIRE(single[0] != single[1]);  // the two lights' masks differ, so a swap would show
    std::vector<GLuint> outputs(lights.size());
    gl.CreateTextures(GL_TEXTURE_2D, GLsizei(outputs.size()), outputs.data());
    for (GLuint t : outputs) gl.TextureStorage2D(t, 1, GL_R32F, w, h);
    antumbra_light_outputs out{};
    out.struct_size = sizeof out;
    out.kind = ANTUMBRA_LIGHT_OUTPUTS_TEXTURES;
    out.textures = outputs.data();
    antumbra_frame_desc frame = f.gbuffer.frame(f.camera);
    frame.output_texture = 0;
    antumbra_stats stats{};
    stats.struct_size = sizeof stats;
    std::vector<antumbra_light_stats> per_light(lights.size());
    for (auto& s : per_light) s.struct_size = sizeof s;
    const auto scope = antumbra::gl::StateScope::everything(gl);
    const auto before = antumbra::gl::StateSnapshot::capture(gl, scope);
    REQUIRE(antumbra_technique_render_lights(f.tech, f.registered->get(), lights.data(), uint32_t(lights.size()),
                                             &frame, &out, &stats, per_light.data()) == ANTUMBRA_OK);
    for (const std::string& d : before.differences(antumbra::gl::StateSnapshot::capture(gl, scope)))
        FAIL_CHECK("GL state changed: " << d);
    for (size_t i = 0; i < lights.size(); ++i) {
        CHECK(red(f.egl, outputs[i], w, h) == single[i]);
        CHECK(per_light[i].light_id == lights[i].id);
        CHECK(per_light[i].result == expected_result);
        CHECK(per_light[i].draw_calls == 1);
    }
    CHECK(stats.draw_calls == lights.size());
    gl.DeleteTextures(GLsizei(outputs.size()), outputs.data());
}

}  // namespace

TEST_CASE("a plugin's own batch gets the frozen views and writes the single masks", "[batch]") {
    OneBoxFixture f(test_plugin_dir() + "/batcher.so");
    void* instance = nullptr;
    REQUIRE(antumbra_technique_get_extension(f.tech, ANTUMBRA_EXT_LIGHT_BATCH, &instance) != nullptr);
    check_batch_equals_singles(f, ANTUMBRA_LIGHT_RESULT_SKIPPED);  // only batcher's batch says SKIPPED
}
