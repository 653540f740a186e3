// arealight's masks do not depend on what was queued before them: rect, disc and sphere
// lights rendered one by one and through the library's batch loop, frame after frame, all
// issued back to back with no readback in between (a readback waits for the queue and
// hides the class of fault this catches: a CPU write of data a queued pass still reads, a
// map or region left from the previous light, an uninitialised read), give the first
// frame's single renders bit for bit.
//
// Planted fault (how this test was shown to fail): MapLayerBuffer::upload back on one
// buffer re-specified with glNamedBufferData per upload (the code before lib/gl's
// StreamBuffer, which Mesa turns into an in-place write that llvmpipe's queued fragment
// shaders read) fails it in every run: see docs/arealight.md, "Deterministic batches".
#include "harness.hpp"
#include "scenes.hpp"

#include "host/image_io.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using namespace shadowtest;

namespace {

constexpr int kSize = 128;
constexpr int kRounds = 8;

Scene spot_under_three_area_lights() {
    Scene s = model_on_ground("spot/spot.glb", "spot");
    s.lights.clear();
    for (antumbra_light_type type : {ANTUMBRA_LIGHT_AREA_RECT, ANTUMBRA_LIGHT_AREA_DISC, ANTUMBRA_LIGHT_AREA_SPHERE})
        s.lights.push_back(antumbra::host::area_light_for(s.bounds(), type));
    return s;
}

size_t differing(const std::vector<float>& a, const std::vector<float>& b) {
    size_t n = 0;
    for (size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
    return n;
}

// Host-owned R32F outputs, filled with a value no mask holds.
struct Outputs {
    Outputs(const GladGLContext& g, size_t count) : gl(g), textures(count) {
        gl.CreateTextures(GL_TEXTURE_2D, GLsizei(count), textures.data());
        const float sentinel = -5.0f;
        for (GLuint t : textures) {
            gl.TextureStorage2D(t, 1, GL_R32F, kSize, kSize);
            gl.ClearTexImage(t, 0, GL_RED, GL_FLOAT, &sentinel);
        }
    }
    ~Outputs() { gl.DeleteTextures(GLsizei(textures.size()), textures.data()); }
    std::vector<float> read(size_t i) const { return antumbra::host::read_red_float(gl, textures[i], kSize, kSize); }
    const GladGLContext& gl;
    std::vector<GLuint> textures;
};

}  // namespace

TEST_CASE("batch and single renders agree bit for bit, frame after frame", "[arealight][batch]") {
    World world(spot_under_three_area_lights());
    const double d = world.scene().bounds().radius() / 2.1;
    const Camera cam = look_camera({1.1 * d, 0.8 * d, 1.5 * d}, {0.0, 0.25 * d, 0.0}, kSize, 0.9, 0.01 * d, 20.0 * d);
    const GladGLContext& gl = Gl::get().gl();
    std::vector<antumbra_light> lights;
    for (size_t i = 0; i < world.scene().lights.size(); ++i) lights.push_back(world.light(i));
    const char* const light_names[] = {"rect", "disc", "sphere"};

    struct Config {
        const char* name;
        std::vector<std::pair<const char*, double>> params;
    };
    const Config configs[] = {
        {"defaults (16 samples, one layered pass)", {}},
        {"adaptive 16 of 64", {{"samples", 64}, {"adaptive", 1}, {"coarse_samples", 16}}},
        {"32 samples in batches of 2 maps", {{"samples", 32}, {"map_memory_mb", 2}}},
    };
    for (const Config& config : configs) {
        INFO(config.name);
        Technique t("arealight");
        for (const auto& [name, value] : config.params) t.set(name, value);
        std::vector<std::vector<float>> first;  // round 0's single renders
        size_t total_differences = 0;
        for (int round = 0; round < kRounds; ++round) {
            antumbra::host::GBuffer gbuffer(gl, kSize, kSize);
            world.renderer().draw_gbuffer(gbuffer, cam);
            antumbra_frame_desc frame = gbuffer.frame(cam);
            Outputs single(gl, lights.size()), batch(gl, lights.size());
            // Every call of the round is queued before anything is read back.
            for (size_t i = 0; i < lights.size(); ++i) {
                frame.output_texture = single.textures[i];
                REQUIRE(antumbra_technique_render(t.get(), world.handle(), lights[i], &frame, nullptr) == ANTUMBRA_OK);
            }
            antumbra_light_outputs out{};
            out.struct_size = sizeof out;
            out.kind = ANTUMBRA_LIGHT_OUTPUTS_TEXTURES;
            out.textures = batch.textures.data();
            frame.output_texture = 0;
            REQUIRE(antumbra_technique_render_lights(t.get(), world.handle(), lights.data(), uint32_t(lights.size()),
                                                     &frame, &out, nullptr, nullptr) == ANTUMBRA_OK);
            for (size_t i = 0; i < lights.size(); ++i) {
                INFO("round " << round << ", " << light_names[i] << " light");
                const std::vector<float> s = single.read(i), b = batch.read(i);
                if (round == 0) {
                    first.push_back(s);
                    size_t unwritten = 0;
                    for (float v : s) unwritten += v == -5.0f;
                    CHECK(unwritten == 0);
                }
                const size_t ds = differing(s, first[i]), db = differing(b, first[i]);
                total_differences += ds + db;
                CHECK(ds == 0);
                CHECK(db == 0);
            }
        }
        INFO("pixels differing from round 0's single renders, all rounds and lights: " << total_differences);
        CHECK(total_differences == 0);
    }
}
