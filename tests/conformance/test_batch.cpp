// antumbra_technique_render_lights for the plugin under test: a batch of several lights of
// every type the technique handles (overlapping spots and point lights with ranges, so a
// batching plugin's per-light-list path is reached) writes, per light, exactly the mask a single render writes (into 2D
// textures and into layers of a 2D array, untouched elsewhere), leaves the host's GL state
// as it was, and bad batches are refused with a message and no side effect.
#include <catch2/catch.hpp>

#include "fixture.hpp"

#include "host/image_io.hpp"

#include <cmath>
#include <functional>
#include <memory>

using namespace conformance;

namespace {

constexpr float kSentinel = -3.0f;

GLenum output_format(const Fixture& f) {
    GLint format = 0;
    f.gl().GetTextureLevelParameteriv(f.gbuffer().visibility(), 0, GL_TEXTURE_INTERNAL_FORMAT, &format);
    return GLenum(format);
}

// Host-owned outputs for a batch: one 2D texture per light, or one immutable 2D array
// with a spare layer before and after the batch's layers.
struct Outputs {
    Outputs(const Fixture& f, size_t count, bool array) : gl(f.gl()), w(f.gbuffer().width()), h(f.gbuffer().height()) {
        const GLenum format = output_format(f);
        if (array) {
            gl.CreateTextures(GL_TEXTURE_2D_ARRAY, 1, &array_texture);
            gl.TextureStorage3D(array_texture, 1, format, w, h, GLsizei(count + 2));
            gl.ClearTexImage(array_texture, 0, GL_RED, GL_FLOAT, &kSentinel);
            desc.kind = ANTUMBRA_LIGHT_OUTPUTS_TEXTURE_ARRAY;
            desc.array_texture = array_texture;
            desc.first_layer = 1;
        } else {
            textures.resize(count);
            gl.CreateTextures(GL_TEXTURE_2D, GLsizei(count), textures.data());
            for (GLuint t : textures) {
                gl.TextureStorage2D(t, 1, format, w, h);
                gl.ClearTexImage(t, 0, GL_RED, GL_FLOAT, &kSentinel);
            }
            desc.kind = ANTUMBRA_LIGHT_OUTPUTS_TEXTURES;
            desc.textures = textures.data();
        }
        desc.struct_size = sizeof desc;
    }
    ~Outputs() {
        if (!textures.empty()) gl.DeleteTextures(GLsizei(textures.size()), textures.data());
        if (array_texture) gl.DeleteTextures(1, &array_texture);
    }
    // The red channel of output `i` (array layer `i` counts the spare layer 0).
    std::vector<float> read(size_t i) const {
        if (!array_texture) return antumbra::host::read_red_float(gl, textures[i], w, h);
        std::vector<float> out(size_t(w) * size_t(h));
        gl.GetTextureSubImage(array_texture, 0, 0, 0, GLint(i), w, h, 1, GL_RED, GL_FLOAT,
                              GLsizei(out.size() * sizeof(float)), out.data());
        return out;
    }
    const GladGLContext& gl;
    int w, h;
    std::vector<GLuint> textures;
    GLuint array_texture = 0;
    antumbra_light_outputs desc{};
};

size_t differing(const std::vector<float>& a, const std::vector<float>& b) {
    size_t n = 0;
    for (size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
    return n;
}

}  // namespace

TEST_CASE("a batch of lights writes the masks of single renders", "[batch]") {
    Fixture& f = Fixture::get();
    // Several lights of each type the technique handles (Fixture::batch_lights).
    const std::vector<antumbra_light> lights = f.batch_lights();
    // Reference: one render per light, back to back in one frame as a host would call them
    // (the G-buffer drawn once), each into a texture made as the batch's are, from the same
    // odd host state as the batch below: only the batching differs between the two.
    auto single_renders = [&] {
        std::vector<std::vector<float>> masks;
        Technique t;
        f.redraw_gbuffer();
        const antumbra::gl::StateSnapshot pristine = f.snapshot();
        HostState host(f.gl());
        host.apply();
        std::vector<std::unique_ptr<Outputs>> own;
        for (antumbra_light l : lights) {
            own.push_back(std::make_unique<Outputs>(f, 1, false));
            antumbra_frame_desc frame = f.frame();
            frame.output_texture = own.back()->textures[0];
            REQUIRE(antumbra_technique_render(t.get(), f.scene(), l, &frame, nullptr) == ANTUMBRA_OK);
        }
        pristine.restore(f.gl());
        for (const auto& o : own) masks.push_back(o->read(0));
        return masks;
    };
    const std::vector<std::vector<float>> single = single_renders();
    // The batch is compared with single renders of another instance: that needs two fresh
    // instances to agree on the same input, bit for bit (each is deterministic for a given
    // frame). A difference here is a fault of its own (a race, an uninitialised read, state
    // left from the previous light), reported apart from the batch's.
    const std::vector<std::vector<float>> again = single_renders();
    for (size_t i = 0; i < lights.size(); ++i) {
        INFO("two fresh instances, light " << f.light_name(lights[i]));
        CHECK(differing(single[i], again[i]) == 0);
    }
    for (bool array : {false, true}) {
        for (bool warm : {false, true}) {
            INFO((array ? "2D array layers" : "2D textures") << (warm ? ", cache warm" : ", fresh technique"));
            Technique t;
            Outputs out(f, lights.size(), array);
            std::vector<antumbra_light_stats> light_stats(lights.size());
            for (auto& s : light_stats) s.struct_size = sizeof s;
            antumbra_stats stats{};
            stats.struct_size = sizeof stats;
            f.redraw_gbuffer();
            antumbra_frame_desc frame = f.frame();
            frame.output_texture = 0;
            for (int pass = 0; pass < (warm ? 2 : 1); ++pass) {
                (void)f.drain_gl_errors();
                const antumbra::gl::StateSnapshot pristine = f.snapshot();
                HostState host(f.gl());
                host.apply();
                const antumbra::gl::StateSnapshot before = f.snapshot();
                const antumbra_status st = antumbra_technique_render_lights(t.get(), f.scene(), lights.data(),
                                                                            uint32_t(lights.size()), &frame, &out.desc,
                                                                            &stats, light_stats.data());
                INFO(antumbra_get_error_message(f.context()));
                REQUIRE(status_text(st) == status_text(ANTUMBRA_OK));
                for (const std::string& d : before.differences(f.snapshot())) FAIL_CHECK("GL state changed: " << d);
                pristine.restore(f.gl());
                for (const std::string& e : f.drain_gl_errors()) FAIL_CHECK("GL error: " << e);
            }
            for (size_t i = 0; i < lights.size(); ++i) {
                INFO("light " << f.light_name(lights[i]));
                CHECK(differing(out.read(array ? i + 1 : i), single[i]) == 0);
                CHECK(light_stats[i].light_id == lights[i].id);
                CHECK(light_stats[i].result != ANTUMBRA_LIGHT_RESULT_NONE);
            }
            CHECK(stats.pass_count > 0);
            if (array) {  // the spare layers around the batch's are untouched
                for (size_t layer : {size_t(0), lights.size() + 1}) {
                    const std::vector<float> spare = out.read(layer);
                    size_t touched = 0;
                    for (float v : spare) touched += v != kSentinel;
                    CHECK(touched == 0);
                }
            }
        }
    }
}

TEST_CASE("bad batches are refused with a message and no side effect", "[batch][bad-input]") {
    Fixture& f = Fixture::get();
    const std::vector<antumbra_light> lights = f.supported_lights();
    GLuint mutable_array = 0, colour = 0;
    f.gl().CreateTextures(GL_TEXTURE_2D_ARRAY, 1, &mutable_array);
    f.gl().BindTexture(GL_TEXTURE_2D_ARRAY, mutable_array);
    f.gl().TexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_R32F, f.gbuffer().width(), f.gbuffer().height(), 4, 0, GL_RED,
                      GL_FLOAT, nullptr);
    f.gl().BindTexture(GL_TEXTURE_2D_ARRAY, 0);
    f.gl().CreateTextures(GL_TEXTURE_2D, 1, &colour);
    f.gl().TextureStorage2D(colour, 1, GL_RGBA8, 8, 8);

    struct Case {
        const char* what;
        antumbra_status expected;
        std::function<void(std::vector<antumbra_light>&, uint32_t&, antumbra_frame_desc&, antumbra_light_outputs&,
                           std::vector<GLuint>&, antumbra_light_stats*&)>
            spoil;
    };
    using V = std::vector<antumbra_light>;
    using O = antumbra_light_outputs;
    using T = std::vector<GLuint>;
    using S = antumbra_light_stats*;
    const antumbra_light missing{0xBAD};
    const std::vector<Case> cases = {
        {"no lights", ANTUMBRA_ERROR_INVALID_ARGUMENT, [](V&, uint32_t& n, antumbra_frame_desc&, O&, T&, S&) { n = 0; }},
        {"too many lights", ANTUMBRA_ERROR_OUT_OF_RANGE,
         [](V&, uint32_t& n, antumbra_frame_desc&, O&, T&, S&) { n = ANTUMBRA_MAX_BATCH_LIGHTS + 1; }},
        {"a light twice", ANTUMBRA_ERROR_INVALID_ARGUMENT,
         [](V& l, uint32_t& n, antumbra_frame_desc&, O&, T& tex, S&) {
             l.push_back(l.front());
             tex.push_back(tex.front() + 1000);  // never reached: the repeat is found first
             n = uint32_t(l.size());
         }},
        {"a light not in the scene", ANTUMBRA_ERROR_INVALID_HANDLE,
         [missing](V& l, uint32_t&, antumbra_frame_desc&, O&, T&, S&) { l.back() = missing; }},
        {"frame->output_texture set", ANTUMBRA_ERROR_INVALID_ARGUMENT,
         [](V&, uint32_t&, antumbra_frame_desc& fr, O&, T& tex, S&) { fr.output_texture = tex.front(); }},
        {"outputs struct_size", ANTUMBRA_ERROR_STRUCT_SIZE,
         [](V&, uint32_t&, antumbra_frame_desc&, O& o, T&, S&) { o.struct_size = 3; }},
        {"outputs kind", ANTUMBRA_ERROR_INVALID_ARGUMENT,
         [](V&, uint32_t&, antumbra_frame_desc&, O& o, T&, S&) { o.kind = 7; }},
        {"outputs->textures NULL", ANTUMBRA_ERROR_INVALID_ARGUMENT,
         [](V&, uint32_t&, antumbra_frame_desc&, O& o, T&, S&) { o.textures = nullptr; }},
        {"two lights, one texture", ANTUMBRA_ERROR_INVALID_ARGUMENT,
         [](V&, uint32_t&, antumbra_frame_desc&, O&, T& tex, S&) {
             tex[1] = tex[0];  // run only with two lights or more (below)
         }},
        {"an output that is the depth texture", ANTUMBRA_ERROR_MISSING_TARGET,
         [](V&, uint32_t&, antumbra_frame_desc& fr, O&, T& tex, S&) { tex.back() = fr.depth_texture; }},
        {"an output smaller than the viewport", ANTUMBRA_ERROR_MISSING_TARGET,
         [](V&, uint32_t&, antumbra_frame_desc&, O&, T& tex, S&) { tex.back() = 0xC0104u; }},  // the 8x8 texture
        {"an output that is no texture", ANTUMBRA_ERROR_MISSING_TARGET,
         [](V&, uint32_t&, antumbra_frame_desc&, O&, T& tex, S&) { tex.back() = 0xFFFFFu; }},
        {"a mutable array", ANTUMBRA_ERROR_MISSING_TARGET,
         [mutable_array](V&, uint32_t&, antumbra_frame_desc&, O& o, T&, S&) {
             o.kind = ANTUMBRA_LIGHT_OUTPUTS_TEXTURE_ARRAY;
             o.array_texture = mutable_array;
         }},
        {"a 2D texture as the array", ANTUMBRA_ERROR_MISSING_TARGET,
         [](V&, uint32_t&, antumbra_frame_desc&, O& o, T& tex, S&) {
             o.kind = ANTUMBRA_LIGHT_OUTPUTS_TEXTURE_ARRAY;
             o.array_texture = tex.front();
         }},
        {"light_stats struct_size", ANTUMBRA_ERROR_STRUCT_SIZE,
         [](V&, uint32_t&, antumbra_frame_desc&, O&, T&, S& s) { s[0].struct_size = 1; }},
        {"a frame with NaN", ANTUMBRA_ERROR_INVALID_ARGUMENT,
         [](V&, uint32_t&, antumbra_frame_desc& fr, O&, T&, S&) { fr.view[3] = std::nan(""); }},
    };
    const GLenum format = output_format(f);
    for (const Case& c : cases) {
        if (lights.size() < 2 && std::string(c.what) == "two lights, one texture") continue;
        INFO(c.what);
        Technique t;
        std::vector<antumbra_light> batch = lights;
        uint32_t count = uint32_t(batch.size());
        T textures(lights.size());
        f.gl().CreateTextures(GL_TEXTURE_2D, GLsizei(textures.size()), textures.data());
        for (GLuint tex : textures) {
            f.gl().TextureStorage2D(tex, 1, format, f.gbuffer().width(), f.gbuffer().height());
            f.gl().ClearTexImage(tex, 0, GL_RED, GL_FLOAT, &kSentinel);
        }
        const T owned = textures;
        antumbra_light_outputs outputs{};
        outputs.struct_size = sizeof outputs;
        outputs.kind = ANTUMBRA_LIGHT_OUTPUTS_TEXTURES;
        outputs.textures = textures.data();
        std::vector<antumbra_light_stats> light_stats(lights.size() + 1);
        for (auto& s : light_stats) s.struct_size = sizeof s;
        antumbra_light_stats* stats_ptr = light_stats.data();
        f.redraw_gbuffer();
        antumbra_frame_desc frame = f.frame();
        frame.output_texture = 0;
        c.spoil(batch, count, frame, outputs, textures, stats_ptr);
        for (GLuint& tex : textures)
            if (tex == 0xC0104u) tex = colour;
        if (outputs.textures) outputs.textures = textures.data();  // a spoil may have grown the vector
        (void)f.drain_gl_errors();
        const antumbra::gl::StateSnapshot pristine = f.snapshot();
        HostState host(f.gl());
        host.apply();
        const antumbra::gl::StateSnapshot before = f.snapshot();
        const antumbra_status st = antumbra_technique_render_lights(t.get(), f.scene(), batch.data(), count, &frame,
                                                                    &outputs, nullptr, stats_ptr);
        const std::string message = antumbra_get_error_message(f.context());
        INFO("message: " << message);
        CHECK(status_text(st) == status_text(c.expected));
        CHECK(!message.empty());
        for (const std::string& d : before.differences(f.snapshot())) FAIL_CHECK("GL state changed: " << d);
        pristine.restore(f.gl());
        for (const std::string& e : f.drain_gl_errors()) FAIL_CHECK("GL error: " << e);
        for (GLuint tex : owned) {
            size_t touched = 0;
            for (float v : antumbra::host::read_red_float(f.gl(), tex, f.gbuffer().width(), f.gbuffer().height()))
                touched += v != kSentinel;
            CHECK(touched == 0);
        }
        f.gl().DeleteTextures(GLsizei(owned.size()), owned.data());
    }
    // NULL arguments, each with its message.
    Technique t;
    antumbra_frame_desc frame = f.frame();
    frame.output_texture = 0;
    CHECK(antumbra_technique_render_lights(nullptr, f.scene(), lights.data(), 1, &frame, nullptr, nullptr, nullptr) ==
          ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(std::string(antumbra_get_error_message(nullptr)).find("technique is NULL") != std::string::npos);
    CHECK(antumbra_technique_render_lights(t.get(), f.scene(), nullptr, 1, &frame, nullptr, nullptr, nullptr) ==
          ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(antumbra_technique_render_lights(t.get(), f.scene(), lights.data(), 1, &frame, nullptr, nullptr, nullptr) ==
          ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(std::string(antumbra_get_error_message(f.context())).find("outputs is NULL") != std::string::npos);
    f.gl().DeleteTextures(1, &mutable_array);
    f.gl().DeleteTextures(1, &colour);
}

TEST_CASE("the cache entry points answer every plugin", "[batch][cache]") {
    Fixture& f = Fixture::get();
    Technique t;
    antumbra_cache_info info{};
    CHECK(antumbra_technique_get_cache_info(t.get(), &info) == ANTUMBRA_ERROR_STRUCT_SIZE);
    info.struct_size = sizeof info;
    CHECK(antumbra_technique_get_cache_info(t.get(), nullptr) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(antumbra_technique_set_cache_budget(t.get(), 1) == ANTUMBRA_OK);
    REQUIRE(antumbra_technique_get_cache_info(t.get(), &info) == ANTUMBRA_OK);
    CHECK(info.budget_bytes == 1);
    CHECK(antumbra_technique_invalidate(t.get(), f.scene(), antumbra_light{0xBAD}) == ANTUMBRA_ERROR_INVALID_HANDLE);
    CHECK(std::string(antumbra_get_error_message(f.context())).find("light 2989 is not in this scene") !=
          std::string::npos);
    CHECK(antumbra_technique_invalidate(t.get(), nullptr, antumbra_light{0}) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(antumbra_technique_invalidate(t.get(), f.scene(), antumbra_light{0}) == ANTUMBRA_OK);
    CHECK(antumbra_technique_set_cache_budget(nullptr, 0) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    // An invalidated light is re-made by every plugin: its next render is not cached.
    const antumbra_light light = f.supported_lights().front();
    if (light.id != 0) {
        f.redraw_gbuffer();
        antumbra_frame_desc frame = f.frame();
        antumbra_stats stats{};
        stats.struct_size = sizeof stats;
        REQUIRE(antumbra_technique_set_cache_budget(t.get(), 0) == ANTUMBRA_OK);
        REQUIRE(antumbra_technique_render(t.get(), f.scene(), light, &frame, &stats) == ANTUMBRA_OK);
        REQUIRE(antumbra_technique_render(t.get(), f.scene(), light, &frame, &stats) == ANTUMBRA_OK);
        const uint32_t caches = stats.cached;  // 1 for techniques that cache at all
        REQUIRE(antumbra_technique_invalidate(t.get(), f.scene(), light) == ANTUMBRA_OK);
        REQUIRE(antumbra_technique_render(t.get(), f.scene(), light, &frame, &stats) == ANTUMBRA_OK);
        CHECK(stats.cached == 0);
        REQUIRE(antumbra_technique_render(t.get(), f.scene(), light, &frame, &stats) == ANTUMBRA_OK);
        CHECK(stats.cached == caches);
    }
}
