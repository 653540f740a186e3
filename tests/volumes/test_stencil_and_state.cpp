// The host's stencil and the technique's bookkeeping: only the counting run of granted
// bits is written (and counts are kept modulo its size, as documented), depth is never
// written, flags of instances and lights are honoured, statistics show the passes and the
// fill, prepare caches what depends on the light only, and a depth texture the technique
// cannot sample is refused with a message.
#include <catch2/catch.hpp>

#include "cpu_visibility.hpp"
#include "harness.hpp"
#include "scenes.hpp"

#include "host/image_io.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>
#include <string>

using namespace volumes_test;
using antumbra::host::Camera;
using antumbra::host::Scene;

namespace {

constexpr int kSize = 128;

// Two open panels stacked above the ground under a point light: the ground below both is
// crossed twice on its way to the light.
Scene stacked_panels() {
    Scene s;
    s.name = "stacked panels";
    s.add_instance(s.add_mesh(antumbra::host::make_plane(3.0, 2)), glm::dmat4(1.0), glm::vec3(0.8f), "ground");
    const uint32_t panel = s.add_mesh(antumbra::host::make_plane(0.7, 1));
    s.add_instance(panel, glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, 1.0, 0.0)), glm::vec3(0.7f), "low panel");
    s.add_instance(panel, glm::translate(glm::dmat4(1.0), glm::dvec3(0.3, 2.0, 0.2)), glm::vec3(0.7f), "high panel");
    s.lights = {point_light({0.1, 4.0, 0.1})};
    return s;
}

Camera low_view(int size) { return camera_at({2.2, 0.8, 2.8}, {0.0, 0.0, 0.0}, size, size, 0.1, 20.0); }
Camera blocks_view(int size) { return camera_at({1.2, 2.6, 3.4}, {0.0, 0.4, 0.0}, size, size, 0.1, 20.0); }

}  // namespace

TEST_CASE("only the counting run of the granted bits is written, depth never", "[stencil]") {
    SceneUnderTest sut(blocks_scene(), kSize, kSize);
    const Camera camera = blocks_view(kSize);
    for (int construction : {kPerTriangle, kSilhouette}) {
        INFO(construction_name(construction));
        RenderOptions o;
        o.construction = construction;
        o.counting = kZFail;
        o.stencil_mask = 0x0B;          // bits 0, 1 and 3: the run is bits 0 and 1
        o.stencil_before = 0xA7;        // bits 0, 1, 2, 5, 7 set by the host
        const Frame before = sut.render(camera, {});  // same G-buffer, to read the host depth
        const Frame f = sut.render(camera, o);
        REQUIRE(f.status == ANTUMBRA_OK);
        size_t outside_run_changed = 0, depth_changed = 0;
        for (size_t i = 0; i < f.stencil.size(); ++i) {
            outside_run_changed += (f.stencil[i] & ~0x03u & 0xFFu) != (0xA7u & ~0x03u);
            depth_changed += std::memcmp(&f.depth[i], &before.depth[i], 4) != 0;
        }
        CHECK(outside_run_changed == 0);
        CHECK(depth_changed == 0);
        // Inside the run the count is exact modulo 4 (the host's 1s in bits 0, 1 were cleared).
        const std::vector<PixelTruth> truth = cpu_visibility(sut.scene(), camera, sut.scene().lights[0], f);
        const Comparison c = compare(truth, f, 0x03);
        CHECK(c.shadowed > 100);
        CHECK(c.wrong_count == 0);
        CHECK(c.misclassified == 0);
    }
}

TEST_CASE("counts are kept modulo 2^k of the granted run, as documented", "[stencil]") {
    SceneUnderTest sut(stacked_panels(), kSize, kSize);
    const Camera camera = low_view(kSize);
    RenderOptions eight_bits, one_bit;
    one_bit.stencil_mask = 0x01;
    const Frame wide = sut.render(camera, eight_bits);
    const Frame narrow = sut.render(camera, one_bit);
    const std::vector<PixelTruth> truth = cpu_visibility(sut.scene(), camera, sut.scene().lights[0], wide);
    size_t crossed_twice = 0, twice_lit_with_one_bit = 0;
    for (size_t i = 0; i < truth.size(); ++i) {
        if (truth[i].kind != PixelTruth::kCompared || truth[i].count != 2) continue;
        ++crossed_twice;
        twice_lit_with_one_bit += narrow.visibility[i] >= 0.5f;
    }
    CHECK(crossed_twice > 200);
    // Eight bits count to 2 and see shadow; one bit keeps the parity, which is 0.
    CHECK(compare(truth, wide).misclassified == 0);
    CHECK(compare(truth, narrow, 0x01).wrong_count == 0);
    CHECK(twice_lit_with_one_bit == crossed_twice);
}

TEST_CASE("instances that do not cast and lights without shadows are honoured", "[flags]") {
    Scene scene = blocks_scene();
    scene.instances[2].flags |= ANTUMBRA_INSTANCE_NO_CAST;  // the sphere
    scene.lights.push_back(spot_light({0.4, 3.2, 0.9}, {0.0, 0.0, 0.0}, 0.6));
    scene.lights.back().flags |= ANTUMBRA_LIGHT_NO_SHADOWS;
    scene.lights.push_back(point_light({0.4, 3.2, 0.9}, 2.9));  // a range cutting the ground
    SceneUnderTest sut(scene, kSize, kSize);
    const Camera camera = blocks_view(kSize);
    for (size_t light = 0; light < sut.scene().lights.size(); ++light) {
        for (int construction : {kPerTriangle, kSilhouette}) {
            INFO("light " << light << ", " << construction_name(construction));
            RenderOptions o;
            o.construction = construction;
            o.light = light;
            const Frame f = sut.render(camera, o);
            REQUIRE(f.status == ANTUMBRA_OK);
            const std::vector<PixelTruth> truth = cpu_visibility(sut.scene(), camera, sut.scene().lights[light], f);
            const Comparison c = compare(truth, f);
            CHECK(c.compared > 1000);
            CHECK(c.shadowed > 50);  // the box's shadow, the cone's outside, the range's end
            CHECK(c.misclassified == 0);
        }
    }
}

TEST_CASE("statistics show the passes, the fill and the memory", "[stats]") {
    SceneUnderTest sut(blocks_scene(), kSize, kSize);
    const Camera camera = blocks_view(kSize);
    auto pass = [](const Frame& f, const std::string& name) -> const antumbra_pass_stats* {
        for (uint32_t i = 0; i < f.stats.pass_count; ++i)
            if (name == f.stats.passes[i].name) return &f.stats.passes[i];
        return nullptr;
    };
    for (int construction : {kPerTriangle, kSilhouette}) {
        INFO(construction_name(construction));
        RenderOptions o;
        o.construction = construction;
        o.stats = true;
        o.counting = kZPass;
        const Frame zpass = sut.render(camera, o);
        o.counting = kZFail;
        const Frame zfail = sut.render(camera, o);
        for (const Frame* f : {&zpass, &zfail}) {
            REQUIRE(f->status == ANTUMBRA_OK);
            REQUIRE(pass(*f, "light"));
            REQUIRE(pass(*f, "volumes"));
            REQUIRE(pass(*f, "volume_fill"));
            REQUIRE(pass(*f, "resolve"));
            CHECK((pass(*f, "silhouettes") != nullptr) == (construction == kSilhouette));
            // Every fragment that changed the count was rasterized, and many more were.
            CHECK(pass(*f, "volume_fill")->samples_passed > pass(*f, "volumes")->samples_passed);
            CHECK(pass(*f, "volumes")->samples_passed > 0);
            CHECK(pass(*f, "volumes")->primitives > 0);
        }
        // z-fail draws the caps as well (the geometry shader makes them from the same input).
        CHECK(pass(zfail, "volume_fill")->samples_passed > pass(zpass, "volume_fill")->samples_passed);
        if (construction == kSilhouette)
            CHECK(pass(zfail, "volumes")->primitives > pass(zpass, "volumes")->primitives);
        CHECK(zfail.stats.gpu_memory_bytes > 0);
    }
}

TEST_CASE("prepare caches the silhouettes until the light or the geometry changes", "[stats]") {
    World& w = World::get();
    Scene scene = blocks_scene();
    SceneUnderTest sut(scene, kSize, kSize);
    const Camera camera = blocks_view(kSize);
    sut.render(camera);  // draws the G-buffer
    antumbra_technique* t = nullptr;
    REQUIRE(antumbra_technique_create(w.context(), w.plugin(), &t) == ANTUMBRA_OK);
    antumbra_frame_desc frame = sut.gbuffer().frame(camera);
    const antumbra_light light = sut.registered().lights()[0];
    auto prepare = [&]() {
        antumbra_stats s{};
        s.struct_size = sizeof s;
        REQUIRE(antumbra_technique_prepare(t, sut.registered().get(), light, &frame, &s) == ANTUMBRA_OK);
        return s;
    };
    const antumbra_stats first = prepare();
    CHECK(first.cached == 0);
    CHECK(first.draw_calls == 2 * 3);  // classify + edges for each of the three instances
    CHECK(prepare().cached == 1);
    REQUIRE(antumbra_light_update(sut.registered().get(), light, &sut.scene().lights[0]) == ANTUMBRA_OK);
    CHECK(prepare().cached == 0);
    CHECK(prepare().cached == 1);
    antumbra_technique_destroy(t);
}

TEST_CASE("GPU times are measured for compute-only passes and stay sane after them", "[stats]") {
    // llvmpipe leaves a time query around compute dispatches alone unrecorded and the next
    // one reading ~4e6 ms; the plugin anchors its compute pass (silhouettes.hpp).
    World& w = World::get();
    SceneUnderTest sut(blocks_scene(), kSize, kSize);
    const Camera camera = blocks_view(kSize);
    sut.render(camera);
    antumbra_technique* t = nullptr;
    REQUIRE(antumbra_technique_create(w.context(), w.plugin(), &t) == ANTUMBRA_OK);
    antumbra_frame_desc frame = sut.gbuffer().frame(camera);
    const antumbra_light light = sut.registered().lights()[0];
    for (int round = 0; round < 3; ++round) {
        REQUIRE(antumbra_light_update(sut.registered().get(), light, &sut.scene().lights[0]) == ANTUMBRA_OK);
        for (bool render : {false, true}) {
            INFO((render ? "render" : "prepare") << " " << round);
            antumbra_stats s{};
            s.struct_size = sizeof s;
            s.flags = ANTUMBRA_STATS_GPU_TIME;
            const antumbra_status st = render ? antumbra_technique_render(t, sut.registered().get(), light, &frame, &s)
                                              : antumbra_technique_prepare(t, sut.registered().get(), light, &frame, &s);
            REQUIRE(st == ANTUMBRA_OK);
            for (uint32_t i = 0; i < s.pass_count; ++i) {
                INFO("pass " << s.passes[i].name << ": " << s.passes[i].gpu_ms << " ms");
                CHECK(s.passes[i].gpu_ms >= 0.0);
                CHECK(s.passes[i].gpu_ms < 60000.0);  // a frame of a 128x128 scene, not minutes
                if (std::string(s.passes[i].name) == "silhouettes") CHECK(s.passes[i].gpu_ms > 0.0);
            }
        }
    }
    antumbra_technique_destroy(t);
}

TEST_CASE("a depth texture that samples its stencil is refused for the spot cone", "[errors]") {
    World& w = World::get();
    Scene scene = blocks_scene();
    scene.lights = {spot_light({0.4, 3.2, 0.9}, {0.0, 0.0, 0.0}, 0.6)};
    SceneUnderTest sut(scene, kSize, kSize);
    const Camera camera = blocks_view(kSize);
    sut.render(camera);
    const GladGLContext& gl = w.gl();
    const GLuint depth = sut.gbuffer().depth_stencil();
    const float sentinel = 0.25f;
    gl.ClearTexImage(sut.gbuffer().visibility(), 0, GL_RED, GL_FLOAT, &sentinel);
    gl.TextureParameteri(depth, GL_DEPTH_STENCIL_TEXTURE_MODE, GL_STENCIL_INDEX);
    antumbra_technique* t = nullptr;
    REQUIRE(antumbra_technique_create(w.context(), w.plugin(), &t) == ANTUMBRA_OK);
    antumbra_frame_desc frame = sut.gbuffer().frame(camera);
    const antumbra_status st = antumbra_technique_render(t, sut.registered().get(), sut.registered().lights()[0], &frame, nullptr);
    const std::string message = antumbra_get_error_message(w.context());
    antumbra_technique_destroy(t);
    gl.TextureParameteri(depth, GL_DEPTH_STENCIL_TEXTURE_MODE, GL_DEPTH_COMPONENT);
    CHECK(st == ANTUMBRA_ERROR_MISSING_TARGET);
    CHECK(message.find("GL_DEPTH_STENCIL_TEXTURE_MODE") != std::string::npos);
    const std::vector<float> out = antumbra::host::read_red_float(gl, sut.gbuffer().visibility(), kSize, kSize);
    size_t written = 0;
    for (float v : out) written += v != sentinel;
    CHECK(written == 0);
}
