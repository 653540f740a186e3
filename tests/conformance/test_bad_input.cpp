// Rule 7: bad input gets an error code and a message, and nothing else happens: no crash,
// no GL error, the host's GL state and the output texture as they were.
#include <catch2/catch.hpp>

#include "fixture.hpp"

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>

using namespace conformance;

namespace {

struct Case {
    const char* what;
    antumbra_status expected;
    std::function<void(antumbra_frame_desc&, antumbra_scene*&, antumbra_light&, antumbra_stats*&)> spoil;
};

void expect_refused(const Case& c) {
    Fixture& f = Fixture::get();
    Technique t;
    GLuint color_texture = 0;
    f.gl().CreateTextures(GL_TEXTURE_2D, 1, &color_texture);
    f.gl().TextureStorage2D(color_texture, 1, GL_RGBA8, 8, 8);
    for (bool render : {false, true}) {
        INFO(c.what << (render ? " (render)" : " (prepare)"));
        f.redraw_gbuffer();
        f.fill_output(0.25f);
        antumbra_frame_desc frame = f.frame();
        antumbra_scene* scene = f.scene();
        antumbra_light light = f.supported_lights().front();
        antumbra_stats stats{};
        stats.struct_size = sizeof stats;
        antumbra_stats* stats_ptr = &stats;
        c.spoil(frame, scene, light, stats_ptr);
        // A colour texture where depth belongs, or an output smaller than the viewport.
        if (frame.depth_texture == 0xC0104u) frame.depth_texture = color_texture;
        if (frame.output_texture == 0xC0104u) frame.output_texture = color_texture;
        (void)f.drain_gl_errors();
        const antumbra::gl::StateSnapshot pristine = f.snapshot();
        HostState host(f.gl());
        host.apply();
        const antumbra::gl::StateSnapshot before = f.snapshot();
        // Leave a known message behind, so the check below sees this call's own message.
        antumbra_plugin* none = nullptr;
        (void)antumbra_plugin_find(f.context(), "conformance-marker", &none);
        const std::string marker = antumbra_get_error_message(f.context());
        const antumbra_status st = render ? antumbra_technique_render(t.get(), scene, light, &frame, stats_ptr)
                                          : antumbra_technique_prepare(t.get(), scene, light, &frame, stats_ptr);
        const antumbra::gl::StateSnapshot after = f.snapshot();
        CHECK(status_text(st) == status_text(c.expected));
        const std::string message = antumbra_get_error_message(f.context());
        INFO("message: " << message);
        CHECK(!message.empty());
        CHECK(message != marker);
        const std::vector<std::string> changed = before.differences(after);
        for (const std::string& d : changed) FAIL_CHECK("GL state changed: " << d);
        pristine.restore(f.gl());
        for (const std::string& e : f.drain_gl_errors()) FAIL_CHECK("GL error: " << e);
        const std::vector<float> out = f.read_output();
        size_t touched = 0;
        for (float v : out) touched += v != 0.25f;
        CHECK(touched == 0);
    }
    f.gl().DeleteTextures(1, &color_texture);
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr uint32_t kColourTexture = 0xC0104u;  // replaced by a real RGBA8 texture

}  // namespace

TEST_CASE("bad frames are refused with a message and no side effect", "[bad-input]") {
    using F = antumbra_frame_desc;
    using S = antumbra_scene*;
    using L = antumbra_light;
    using T = antumbra_stats*;
    std::vector<Case> cases = {
        {"struct_size 0", ANTUMBRA_ERROR_STRUCT_SIZE, [](F& f, S&, L&, T&) { f.struct_size = 0; }},
        {"struct_size too small", ANTUMBRA_ERROR_STRUCT_SIZE, [](F& f, S&, L&, T&) { f.struct_size = sizeof(F) - 8; }},
        {"struct_size too large", ANTUMBRA_ERROR_STRUCT_SIZE, [](F& f, S&, L&, T&) { f.struct_size = sizeof(F) + 8; }},
        {"NaN in view", ANTUMBRA_ERROR_INVALID_ARGUMENT, [](F& f, S&, L&, T&) { f.view[5] = kNaN; }},
        {"Inf in projection", ANTUMBRA_ERROR_INVALID_ARGUMENT, [](F& f, S&, L&, T&) { f.projection[0] = kInf; }},
        {"singular projection", ANTUMBRA_ERROR_INVALID_ARGUMENT,
         [](F& f, S&, L&, T&) { std::memset(f.projection, 0, sizeof f.projection); }},
        {"singular view", ANTUMBRA_ERROR_INVALID_ARGUMENT, [](F& f, S&, L&, T&) { std::memset(f.view, 0, sizeof f.view); }},
        {"zero-width viewport", ANTUMBRA_ERROR_OUT_OF_RANGE, [](F& f, S&, L&, T&) { f.viewport[2] = 0; }},
        {"negative viewport offset", ANTUMBRA_ERROR_OUT_OF_RANGE, [](F& f, S&, L&, T&) { f.viewport[0] = -1; }},
        {"viewport larger than the targets", ANTUMBRA_ERROR_MISSING_TARGET, [](F& f, S&, L&, T&) { f.viewport[2] = 4096; }},
        {"unknown depth_range", ANTUMBRA_ERROR_INVALID_ARGUMENT, [](F& f, S&, L&, T&) { f.depth_range = 7; }},
        {"unknown normal_encoding", ANTUMBRA_ERROR_INVALID_ARGUMENT, [](F& f, S&, L&, T&) { f.normal_encoding = 9; }},
        {"no depth texture", ANTUMBRA_ERROR_MISSING_TARGET, [](F& f, S&, L&, T&) { f.depth_texture = 0; }},
        {"depth texture name that is no texture", ANTUMBRA_ERROR_MISSING_TARGET,
         [](F& f, S&, L&, T&) { f.depth_texture = 987654; }},
        {"colour texture as depth", ANTUMBRA_ERROR_MISSING_TARGET, [](F& f, S&, L&, T&) { f.depth_texture = kColourTexture; }},
        {"no output texture", ANTUMBRA_ERROR_MISSING_TARGET, [](F& f, S&, L&, T&) { f.output_texture = 0; }},
        {"output name that is no texture", ANTUMBRA_ERROR_MISSING_TARGET, [](F& f, S&, L&, T&) { f.output_texture = 987654; }},
        {"depth texture as output", ANTUMBRA_ERROR_MISSING_TARGET, [](F& f, S&, L&, T&) { f.output_texture = f.depth_texture; }},
        {"output smaller than the viewport", ANTUMBRA_ERROR_MISSING_TARGET,
         [](F& f, S&, L&, T&) { f.output_texture = kColourTexture; }},
        {"normal texture name that is no texture", ANTUMBRA_ERROR_MISSING_TARGET,
         [](F& f, S&, L&, T&) { f.normal_texture = 987654; }},
        {"bad depth_stencil target", ANTUMBRA_ERROR_INVALID_ARGUMENT, [](F& f, S&, L&, T&) { f.depth_stencil.target = 0x1234; }},
        {"stencil bits beyond the attachment's 8", ANTUMBRA_ERROR_OUT_OF_RANGE,
         [](F& f, S&, L&, T&) { f.stencil_mask = 0x1FF; }},
        {"no scene", ANTUMBRA_ERROR_INVALID_ARGUMENT, [](F&, S& s, L&, T&) { s = nullptr; }},
        {"unknown light handle", ANTUMBRA_ERROR_INVALID_HANDLE, [](F&, S&, L& l, T&) { l.id = 0x7FFF0000u; }},
        {"stats with a bad struct_size", ANTUMBRA_ERROR_STRUCT_SIZE, [](F&, S&, L&, T& t) { t->struct_size = 3; }},
        {"stats with unknown flags", ANTUMBRA_ERROR_INVALID_ARGUMENT, [](F&, S&, L&, T& t) { t->flags = 0x100; }},
    };
    Fixture& fx = Fixture::get();
    if (!fx.is_ao())
        cases.push_back({"no light for a technique that needs one", ANTUMBRA_ERROR_INVALID_HANDLE,
                         [](F&, S&, L& l, T&) { l.id = 0; }});
    if (antumbra_light u = fx.unsupported_light(); u.id != 0)
        cases.push_back({"a light type the technique does not declare",
                         fx.is_ao() ? antumbra_status(ANTUMBRA_ERROR_UNSUPPORTED) : antumbra_status(ANTUMBRA_ERROR_UNSUPPORTED),
                         [u](F&, S&, L& l, T&) { l = u; }});
    if (fx.needs_stencil()) {
        cases.push_back({"no depth-stencil for a stencil technique", ANTUMBRA_ERROR_MISSING_TARGET,
                         [](F& f, S&, L&, T&) { f.depth_stencil.name = 0; }});
        cases.push_back({"no stencil bits granted to a stencil technique", ANTUMBRA_ERROR_MISSING_TARGET,
                         [](F& f, S&, L&, T&) { f.stencil_mask = 0; }});
    }
    if (fx.info().flags & ANTUMBRA_TECHNIQUE_NEEDS_NORMALS)
        cases.push_back({"no normals for a technique that needs them", ANTUMBRA_ERROR_MISSING_TARGET,
                         [](F& f, S&, L&, T&) { f.normal_texture = 0; }});
    for (const Case& c : cases) expect_refused(c);
}

TEST_CASE("NULL frames and techniques are refused", "[bad-input]") {
    Fixture& f = Fixture::get();
    Technique t;
    const antumbra_light light = f.supported_lights().front();
    CHECK(antumbra_technique_render(t.get(), f.scene(), light, nullptr, nullptr) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(std::string(antumbra_get_error_message(f.context())).size() > 0);
    CHECK(antumbra_technique_prepare(t.get(), f.scene(), light, nullptr, nullptr) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    antumbra_frame_desc frame = f.frame();
    CHECK(antumbra_technique_render(nullptr, f.scene(), light, &frame, nullptr) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(antumbra_technique_create(f.context(), nullptr, nullptr) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    for (const std::string& e : f.drain_gl_errors()) FAIL_CHECK("GL error: " << e);
}
