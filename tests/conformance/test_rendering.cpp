// Rules 5, 6, 8 and 9 of docs/design.md, for every light type the technique declares:
// the host's GL state is unchanged after prepare and render (from a deliberately odd host
// state), no GL error is raised, the output is in [0, 1] and never NaN inside the viewport
// and untouched outside it and in its other channels, host depth is untouched and host
// stencil bits outside the grant are preserved, and the same input gives the same bits.
#include <catch2/catch.hpp>

#include "fixture.hpp"

#include "host/image_io.hpp"

#include <array>
#include <cmath>
#include <cstring>

using namespace conformance;

namespace {

constexpr float kSentinel = -3.0f;

// Stencil content a host might have: two values in two regions.
void paint_stencil(Fixture& f) {
    const GladGLContext& gl = f.gl();
    const GLuint fbo = f.gbuffer().framebuffer();
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.StencilMask(0xFF);
    gl.Disable(GL_SCISSOR_TEST);
    gl.ClearBufferiv(GL_STENCIL, 0, std::array<GLint, 1>{0xA5}.data());
    gl.Enable(GL_SCISSOR_TEST);
    gl.Scissor(0, 0, f.gbuffer().width() / 2, f.gbuffer().height());
    gl.ClearBufferiv(GL_STENCIL, 0, std::array<GLint, 1>{0x5A}.data());
    gl.Disable(GL_SCISSOR_TEST);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
}

struct Run {
    antumbra_status prepare = ANTUMBRA_OK, render = ANTUMBRA_OK;
    std::vector<std::string> state_changes, gl_errors;
    std::vector<float> output;
    std::string message;
};

// One prepare + render from the given host state (odd or GL defaults).
Run run_once(const Technique& t, antumbra_light light, bool odd_host_state, uint32_t stencil_mask,
             antumbra_stats* stats = nullptr) {
    Fixture& f = Fixture::get();
    f.redraw_gbuffer();
    paint_stencil(f);
    f.fill_output(kSentinel);
    (void)f.drain_gl_errors();
    const antumbra::gl::StateSnapshot pristine = f.snapshot();
    HostState host(f.gl());
    if (odd_host_state) host.apply();
    const antumbra::gl::StateSnapshot before = f.snapshot();
    antumbra_frame_desc frame = f.frame(stencil_mask);
    Run r;
    r.prepare = antumbra_technique_prepare(t.get(), f.scene(), light, &frame, stats);
    if (r.prepare == ANTUMBRA_OK) r.render = antumbra_technique_render(t.get(), f.scene(), light, &frame, stats);
    r.message = antumbra_get_error_message(f.context());
    const antumbra::gl::StateSnapshot after = f.snapshot();
    r.state_changes = before.differences(after);
    pristine.restore(f.gl());  // the host's own readback below needs its usual state
    r.gl_errors = f.drain_gl_errors();
    r.output = f.read_output();
    return r;
}

}  // namespace

TEST_CASE("prepare and render leave the host's GL state as they found it", "[state]") {
    Fixture& f = Fixture::get();
    for (antumbra_light light : f.supported_lights()) {
        INFO("light " << f.light_name(light));
        Technique t;
        for (bool odd : {true, false}) {
            INFO((odd ? "from an odd host state" : "from GL's default state"));
            const Run r = run_once(t, light, odd, 0x0F);
            INFO(r.message);
            REQUIRE(r.prepare == ANTUMBRA_OK);
            REQUIRE(r.render == ANTUMBRA_OK);
            for (const std::string& d : r.state_changes) FAIL_CHECK("GL state changed: " << d);
            for (const std::string& e : r.gl_errors) FAIL_CHECK("GL error: " << e);
        }
    }
}

TEST_CASE("no GL debug error is reported while the technique runs", "[state]") {
    Fixture& f = Fixture::get();
    for (antumbra_light light : f.supported_lights()) {
        INFO("light " << f.light_name(light));
        Technique t;
        const Run r = run_once(t, light, true, 0x0F);
        REQUIRE(r.render == ANTUMBRA_OK);
        for (const std::string& e : r.gl_errors) FAIL_CHECK("GL error: " << e);
    }
}

TEST_CASE("the output is in [0, 1] inside the viewport and untouched outside it", "[output]") {
    Fixture& f = Fixture::get();
    const int* vp = f.viewport();
    const int w = f.gbuffer().width(), h = f.gbuffer().height();
    for (antumbra_light light : f.supported_lights()) {
        INFO("light " << f.light_name(light));
        Technique t;
        const Run r = run_once(t, light, false, 0x0F);
        REQUIRE(r.render == ANTUMBRA_OK);
        size_t outside_range = 0, nan = 0, written_outside = 0;
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                const float v = r.output[size_t(y) * size_t(w) + size_t(x)];
                const bool inside = x >= vp[0] && x < vp[0] + vp[2] && y >= vp[1] && y < vp[1] + vp[3];
                if (inside) {
                    nan += std::isnan(v);
                    outside_range += !(v >= 0.0f && v <= 1.0f);
                } else {
                    written_outside += v != kSentinel;
                }
            }
        }
        CHECK(nan == 0);
        CHECK(outside_range == 0);
        CHECK(written_outside == 0);
    }
}

TEST_CASE("the output does not depend on the host's GL state, and repeats bit for bit", "[output]") {
    Fixture& f = Fixture::get();
    for (antumbra_light light : f.supported_lights()) {
        INFO("light " << f.light_name(light));
        Technique t;
        const Run plain = run_once(t, light, false, 0x0F);
        const Run again = run_once(t, light, false, 0x0F);
        const Run odd = run_once(t, light, true, 0x0F);
        Technique fresh;
        const Run other_instance = run_once(fresh, light, false, 0x0F);
        REQUIRE(plain.render == ANTUMBRA_OK);
        CHECK(std::memcmp(plain.output.data(), again.output.data(), plain.output.size() * 4) == 0);
        CHECK(std::memcmp(plain.output.data(), odd.output.data(), plain.output.size() * 4) == 0);
        CHECK(std::memcmp(plain.output.data(), other_instance.output.data(), plain.output.size() * 4) == 0);
    }
}

TEST_CASE("host depth is untouched and stencil bits outside the grant are preserved", "[output]") {
    Fixture& f = Fixture::get();
    const int w = f.gbuffer().width(), h = f.gbuffer().height();
    for (uint32_t mask : {0x0Fu, 0x01u, 0x00u}) {
        if (mask == 0 && f.needs_stencil()) continue;  // refused, tested with bad input
        for (antumbra_light light : f.supported_lights()) {
            INFO("light " << f.light_name(light) << ", stencil grant 0x" << std::hex << mask);
            Technique t;
            f.redraw_gbuffer();
            paint_stencil(f);
            const std::vector<float> depth_before = antumbra::host::read_depth(f.gl(), f.gbuffer().depth_stencil(), w, h);
            const std::vector<unsigned char> stencil_before =
                antumbra::host::read_stencil(f.gl(), f.gbuffer().depth_stencil(), w, h);
            antumbra_frame_desc frame = f.frame(mask);
            REQUIRE(antumbra_technique_render(t.get(), f.scene(), light, &frame, nullptr) == ANTUMBRA_OK);
            const std::vector<float> depth_after = antumbra::host::read_depth(f.gl(), f.gbuffer().depth_stencil(), w, h);
            const std::vector<unsigned char> stencil_after =
                antumbra::host::read_stencil(f.gl(), f.gbuffer().depth_stencil(), w, h);
            CHECK(std::memcmp(depth_before.data(), depth_after.data(), depth_before.size() * 4) == 0);
            size_t changed = 0;
            for (size_t i = 0; i < stencil_before.size(); ++i)
                changed += ((stencil_before[i] ^ stencil_after[i]) & ~mask & 0xFFu) != 0;
            CHECK(changed == 0);
        }
    }
}

TEST_CASE("only the red channel of the output is written", "[output]") {
    Fixture& f = Fixture::get();
    const int w = f.gbuffer().width(), h = f.gbuffer().height();
    GLuint rgba = 0;
    f.gl().CreateTextures(GL_TEXTURE_2D, 1, &rgba);
    f.gl().TextureStorage2D(rgba, 1, GL_RGBA8, w, h);
    for (antumbra_light light : f.supported_lights()) {
        INFO("light " << f.light_name(light));
        Technique t;
        const unsigned char pattern[4] = {3, 77, 150, 201};
        f.gl().ClearTexImage(rgba, 0, GL_RGBA, GL_UNSIGNED_BYTE, pattern);
        f.redraw_gbuffer();
        antumbra_frame_desc frame = f.frame();
        frame.output_texture = rgba;
        REQUIRE(antumbra_technique_render(t.get(), f.scene(), light, &frame, nullptr) == ANTUMBRA_OK);
        const std::vector<unsigned char> px = antumbra::host::read_rgba8(f.gl(), rgba, w, h);
        size_t other_channels = 0;
        for (size_t i = 0; i < px.size(); i += 4)
            other_channels += px[i + 1] != pattern[1] || px[i + 2] != pattern[2] || px[i + 3] != pattern[3];
        CHECK(other_channels == 0);
    }
    f.gl().DeleteTextures(1, &rgba);
}

TEST_CASE("host texture parameters are not changed", "[state]") {
    Fixture& f = Fixture::get();
    const GladGLContext& gl = f.gl();
    const GLenum params[] = {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T,
                             GL_TEXTURE_COMPARE_MODE, GL_TEXTURE_COMPARE_FUNC, GL_DEPTH_STENCIL_TEXTURE_MODE,
                             GL_TEXTURE_BASE_LEVEL, GL_TEXTURE_MAX_LEVEL, GL_TEXTURE_SWIZZLE_R, GL_TEXTURE_SWIZZLE_G,
                             GL_TEXTURE_SWIZZLE_B, GL_TEXTURE_SWIZZLE_A};
    const GLuint textures[] = {f.gbuffer().depth_stencil(), f.gbuffer().normals(), f.gbuffer().visibility()};
    auto read_all = [&] {
        std::vector<GLint> v;
        for (GLuint t : textures)
            for (GLenum p : params) {
                GLint x = 0;
                gl.GetTextureParameteriv(t, p, &x);
                v.push_back(x);
            }
        return v;
    };
    const std::vector<GLint> before = read_all();
    for (antumbra_light light : f.supported_lights()) {
        Technique t;
        antumbra_frame_desc frame = f.frame();
        REQUIRE(antumbra_technique_render(t.get(), f.scene(), light, &frame, nullptr) == ANTUMBRA_OK);
    }
    CHECK(read_all() == before);
}

TEST_CASE("statistics are consistent", "[stats]") {
    Fixture& f = Fixture::get();
    for (antumbra_light light : f.supported_lights()) {
        INFO("light " << f.light_name(light));
        Technique t;
        antumbra_stats stats{};
        stats.struct_size = sizeof stats;
        stats.flags = ANTUMBRA_STATS_GPU_TIME | ANTUMBRA_STATS_SAMPLES;
        antumbra_frame_desc frame = f.frame();
        REQUIRE(antumbra_technique_render(t.get(), f.scene(), light, &frame, &stats) == ANTUMBRA_OK);
        CHECK(stats.pass_count >= 1);
        CHECK(stats.draw_calls >= stats.pass_count);
        CHECK(std::isfinite(stats.gpu_ms));
        CHECK(stats.gpu_ms >= 0.0);
        double sum = 0.0;
        uint64_t samples = 0;
        for (uint32_t i = 0; i < std::min<uint32_t>(stats.pass_count, ANTUMBRA_MAX_PASSES); ++i) {
            CHECK(std::string(stats.passes[i].name).size() > 0);
            sum += stats.passes[i].gpu_ms;
            samples += stats.passes[i].samples_passed;
        }
        CHECK(sum == Approx(stats.gpu_ms));
        CHECK(samples == stats.samples_passed);
        // Without measurement flags the call issues no queries and reports no time.
        antumbra_stats counts{};
        counts.struct_size = sizeof counts;
        REQUIRE(antumbra_technique_render(t.get(), f.scene(), light, &frame, &counts) == ANTUMBRA_OK);
        CHECK(counts.gpu_ms == 0.0);
        CHECK(counts.samples_passed == 0);
        for (const std::string& e : f.drain_gl_errors()) FAIL_CHECK("GL error: " << e);
    }
}
