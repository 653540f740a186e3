// Light culling in the library's render path: a light behind the camera with a short range
// runs no pass; a light whose only receivers in view have no caster between them and it
// runs no shadow pass; culled masks equal unculled ones; a light's passes see only the
// instances in its reach, so moving an instance outside it keeps the light's cache.
#include <catch2/catch.hpp>

#include "harness.hpp"

#include "gl/state.hpp"

#include <antumbra/planner.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

using namespace shadowtest;

namespace {

// A 12 x 12 ground, a unit box on it at the origin, another box far off at x = 40.
Scene yard() {
    Scene s;
    const uint32_t ground = s.add_mesh(antumbra::host::make_plane(6.0));
    const uint32_t box = s.add_mesh(antumbra::host::make_box({0.5, 0.5, 0.5}));
    s.add_instance(ground, glm::dmat4(1.0), glm::vec3(0.8f), "ground");
    s.add_instance(box, glm::translate(glm::dmat4(1.0), {0.0, 0.5, 0.0}), glm::vec3(0.7f), "box");
    s.add_instance(box, glm::translate(glm::dmat4(1.0), {40.0, 0.5, 0.0}), glm::vec3(0.7f), "far box");
    return s;
}

Camera yard_camera() { return look_camera({0.0, 3.0, 6.0}, {0.0, 0.0, 0.0}, 96); }

// A 20 x 20 ground, a 6 x 4 wall standing across it at z = 0 (0.2 thick), and a small cube
// behind the wall at `cube_at`: the depth-bounds tests look at the wall from +z.
Scene walled_yard(const glm::dvec3& cube_at) {
    Scene s;
    const uint32_t ground = s.add_mesh(antumbra::host::make_plane(10.0));
    const uint32_t wall = s.add_mesh(antumbra::host::make_box({3.0, 2.0, 0.1}));
    const uint32_t cube = s.add_mesh(antumbra::host::make_box({0.25, 0.25, 0.25}));
    s.add_instance(ground, glm::dmat4(1.0), glm::vec3(0.8f), "ground");
    s.add_instance(wall, glm::translate(glm::dmat4(1.0), {0.0, 2.0, 0.0}), glm::vec3(0.7f), "wall");
    s.add_instance(cube, glm::translate(glm::dmat4(1.0), cube_at), glm::vec3(0.7f), "cube");
    return s;
}

// Every piece of GL state the library's snapshot covers, to compare around a call.
antumbra::gl::StateSnapshot gl_state(const GladGLContext& gl) {
    return antumbra::gl::StateSnapshot::capture(gl, antumbra::gl::StateScope::everything(gl));
}

// The call since `before` left the host's GL state as it found it: each difference is listed.
void check_gl_state_unchanged(const GladGLContext& gl, const antumbra::gl::StateSnapshot& before) {
    const std::vector<std::string> changed = before.differences(gl_state(gl));
    for (const std::string& d : changed) UNSCOPED_INFO(d);
    CHECK(changed.empty());
}

bool only_screen_passes(const antumbra_stats& s) {
    static const std::set<std::string> screen{"resolve", "light"};
    for (uint32_t i = 0; i < s.pass_count && i < ANTUMBRA_MAX_PASSES; ++i)
        if (!screen.count(s.passes[i].name)) return false;
    return true;
}

void set_culling(Technique& t, antumbra_culling c) {
    REQUIRE(antumbra_technique_set_culling(t.get(), c) == ANTUMBRA_OK);
}

}  // namespace

TEST_CASE("a light behind the camera with a short range runs no pass", "[culling]") {
    Scene s = yard();
    s.lights.push_back(point_light({0.0, 3.0, 9.0}, 2.0));                          // behind the eye
    s.lights.push_back(spot_light({0.0, 3.0, 9.0}, {0.0, 3.0, 20.0}, 0.5, 3.0));   // behind, facing away
    s.lights.push_back(point_light({0.0, 2.0, 1.0}, 2.0));                          // in front: must run
    World world(std::move(s));
    const Camera cam = yard_camera();

    for (const char* plugin : {"cubemap", "volumes"}) {
        DYNAMIC_SECTION(plugin) {
            Technique t(plugin);
            set_culling(t, ANTUMBRA_CULLING_WRITE_ONE);
            const Frame f = render(world, t, world.light(0), cam);
            CHECK(f.stats.skipped == ANTUMBRA_SKIP_OUT_OF_VIEW);
            CHECK(f.stats.pass_count == 0);
            CHECK(f.stats.draw_calls == 0);
            size_t not_one = 0;
            for (float v : f.visibility) not_one += v != 1.0f;
            CHECK(not_one == 0);

            // The check can fail: the same range in front of the camera runs its passes.
            const Frame g = render(world, t, world.light(2), cam);
            CHECK(g.stats.skipped == ANTUMBRA_SKIP_NONE);
            CHECK(g.stats.pass_count > 0);
            CHECK_FALSE(only_screen_passes(g.stats));
        }
    }
    SECTION("the spot facing away, with nothing written when the host asks so") {
        Technique t("shadowmap");
        set_culling(t, ANTUMBRA_CULLING_WRITE_NOTHING);
        const Frame f = render(world, t, world.light(1), cam);
        CHECK(f.stats.skipped == ANTUMBRA_SKIP_OUT_OF_VIEW);
        CHECK(f.stats.pass_count == 0);
        size_t untouched = 0;
        for (float v : f.visibility) untouched += v == -7.0f;  // the harness's sentinel
        CHECK(untouched == f.visibility.size());
    }
    SECTION("by default the technique writes its own reach mask, the one culling off writes") {
        for (size_t light : {size_t(0), size_t(1)}) {
            Technique culled(light == 0 ? "cubemap" : "shadowmap"), unculled(light == 0 ? "cubemap" : "shadowmap");
            set_culling(unculled, ANTUMBRA_CULLING_OFF);
            const Frame a = render(world, culled, world.light(light), cam);
            const Frame b = render(world, unculled, world.light(light), cam);
            CHECK(a.stats.skipped == ANTUMBRA_SKIP_OUT_OF_VIEW);
            CHECK(b.stats.skipped == ANTUMBRA_SKIP_NONE);
            CHECK(only_screen_passes(a.stats));
            CHECK(a.visibility == b.visibility);
        }
    }
}

TEST_CASE("write-one culling leaves the host's GL state and other channels alone", "[culling]") {
    Scene s = yard();
    s.lights.push_back(point_light({0.0, 3.0, 9.0}, 2.0));
    World world(std::move(s));
    const Camera cam = yard_camera();
    Gl& g = Gl::get();
    const GladGLContext& gl = g.gl();
    antumbra::host::GBuffer gbuffer(gl, cam.width, cam.height);
    world.renderer().draw_gbuffer(gbuffer, cam);
    const antumbra_frame_desc frame = gbuffer.frame(cam);
    // An RGBA output: only red may change.
    GLuint rgba = 0;
    gl.CreateTextures(GL_TEXTURE_2D, 1, &rgba);
    gl.TextureStorage2D(rgba, 1, GL_RGBA32F, cam.width, cam.height);
    const float start[4] = {0.25f, 0.5f, 0.75f, 0.125f};
    gl.ClearTexImage(rgba, 0, GL_RGBA, GL_FLOAT, start);
    antumbra_frame_desc f = frame;
    f.output_texture = rgba;
    // Host state a careless clear would obey or leave behind.
    gl.Enable(GL_SCISSOR_TEST);
    gl.Scissor(1, 1, 2, 2);
    gl.ColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
    gl.Enable(GL_RASTERIZER_DISCARD);
    gl.BindFramebuffer(GL_FRAMEBUFFER, gbuffer.framebuffer());
    const auto before = gl_state(gl);

    Technique t("cubemap");
    set_culling(t, ANTUMBRA_CULLING_WRITE_ONE);
    antumbra_stats stats{};
    stats.struct_size = sizeof stats;
    const antumbra_status st = antumbra_technique_render(t.get(), world.handle(), world.light(0), &f, &stats);
    INFO(antumbra_get_error_message(g.context()));
    REQUIRE(st == ANTUMBRA_OK);
    check_gl_state_unchanged(gl, before);
    gl.Disable(GL_RASTERIZER_DISCARD);
    gl.Disable(GL_SCISSOR_TEST);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    CHECK(stats.skipped == ANTUMBRA_SKIP_OUT_OF_VIEW);
    std::vector<float> px(size_t(cam.width) * cam.height * 4);
    gl.GetTextureImage(rgba, 0, GL_RGBA, GL_FLOAT, GLsizei(px.size() * 4), px.data());
    size_t wrong = 0;
    for (size_t i = 0; i < px.size(); i += 4)
        wrong += px[i] != 1.0f || px[i + 1] != 0.5f || px[i + 2] != 0.75f || px[i + 3] != 0.125f;
    CHECK(wrong == 0);
    gl.DeleteTextures(1, &rgba);
}

TEST_CASE("a light with no caster between it and the visible receivers runs no shadow pass", "[culling]") {
    // A spot over the ground in view, away from the box: only flat ground in its cone,
    // which cannot shadow itself.
    Scene s = yard();
    s.lights.push_back(spot_light({1.0, 2.0, 2.0}, {1.0, 0.0, 2.0}, 0.4, 4.0));
    s.lights.push_back(spot_light({-1.5, 2.0, 0.0}, {0.0, 0.0, 0.0}, 0.6, 6.0));  // the box in its cone
    World world(std::move(s));
    const Camera cam = yard_camera();
    Technique culled("shadowmap"), unculled("shadowmap");
    set_culling(unculled, ANTUMBRA_CULLING_OFF);
    const Frame a = render(world, culled, world.light(0), cam);
    const Frame b = render(world, unculled, world.light(0), cam);
    CHECK(a.stats.skipped == ANTUMBRA_SKIP_NO_CASTER);
    CHECK(only_screen_passes(a.stats));
    CHECK(a.visibility == b.visibility);
    size_t lit = 0;
    float brightest = 0.0f;
    for (float v : a.visibility) {
        lit += v > 0.5f;
        brightest = std::max(brightest, v);
    }
    INFO("brightest " << brightest);
    CHECK(lit > 0);  // the cone reaches the view: this is not the out-of-view case

    const Frame c = render(world, culled, world.light(1), cam);
    CHECK(c.stats.skipped == ANTUMBRA_SKIP_NONE);
    CHECK_FALSE(only_screen_passes(c.stats));

    antumbra_skip_reason reason = 99;
    antumbra::host::GBuffer gbuffer(Gl::get().gl(), cam.width, cam.height);
    const antumbra_frame_desc frame = gbuffer.frame(cam);
    REQUIRE(antumbra_light_cull(world.handle(), world.light(0), &frame, &reason) == ANTUMBRA_OK);
    CHECK(reason == ANTUMBRA_SKIP_NO_CASTER);
    CHECK(std::string(antumbra_skip_reason_name(reason)) == "no_caster");
    CHECK(antumbra_light_cull(world.handle(), antumbra_light{999}, &frame, &reason) == ANTUMBRA_ERROR_INVALID_HANDLE);
    CHECK(std::string(antumbra_get_error_message(Gl::get().context())).find("light 999") != std::string::npos);
    antumbra_frame_desc bad = frame;
    bad.view[3] = std::nan("");
    CHECK(antumbra_light_cull(world.handle(), world.light(0), &bad, &reason) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(antumbra_light_cull(world.handle(), world.light(0), nullptr, &reason) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(antumbra_technique_set_culling(culled.get(), 7) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
}

TEST_CASE("moving an instance outside a light's reach keeps its cache; moving one inside does not", "[culling]") {
    Scene s = yard();
    s.lights.push_back(spot_light({0.0, 3.0, 0.0}, {0.0, 0.0, 0.0}, 0.6, 5.0));
    World world(std::move(s));
    const Camera cam = yard_camera();
    Technique t("shadowmap");
    RenderOptions prepare;
    prepare.prepare_first = true;
    const Frame first = render(world, t, world.light(0), cam, prepare);
    CHECK(first.prepare_stats.cached == 0);
    world.update_instance(2, glm::translate(glm::dmat4(1.0), {41.0, 0.5, 0.0}), 0);  // the far box
    const Frame second = render(world, t, world.light(0), cam, prepare);
    CHECK(second.prepare_stats.cached == 1);
    CHECK(second.visibility == first.visibility);
    world.update_instance(1, glm::translate(glm::dmat4(1.0), {0.5, 0.5, 0.0}), 0);  // the box under the spot
    const Frame third = render(world, t, world.light(0), cam, prepare);
    CHECK(third.prepare_stats.cached == 0);
    Technique fresh("shadowmap");
    const Frame reference = render(world, fresh, world.light(0), cam, prepare);
    CHECK(third.visibility == reference.visibility);  // the re-made map is the right one
}

TEST_CASE("the planner's depth bounds skip a light behind every visible surface and leave the GL state alone",
          "[culling][depth_bounds]") {
    // A wall filling the view; behind it, inside the frustum, a point light whose reach meets
    // the ground's receiver box and holds a caster, so the frustum keeps it.
    Scene s = walled_yard({0.0, 0.25, -3.0});
    s.lights.push_back(point_light({0.0, 1.0, -3.0}, 2.0));  // behind the wall
    s.lights.push_back(point_light({0.0, 1.0, 1.5}, 2.0));   // in front of it: must run
    World world(std::move(s));
    const Camera cam = look_camera({0.0, 1.5, 4.0}, {0.0, 1.5, 0.0}, 96);
    Gl& g = Gl::get();
    const GladGLContext& gl = g.gl();
    antumbra::host::GBuffer gbuffer(gl, cam.width, cam.height);
    world.renderer().draw_gbuffer(gbuffer, cam);
    const antumbra_frame_desc frame = gbuffer.frame(cam);
    // Host bindings the reduction's own (texture unit 0, SSBO 0, program) would replace.
    GLuint host_buffer = 0, host_texture = 0;
    gl.CreateBuffers(1, &host_buffer);
    gl.NamedBufferStorage(host_buffer, 64, nullptr, 0);
    gl.CreateTextures(GL_TEXTURE_2D, 1, &host_texture);
    gl.TextureStorage2D(host_texture, 1, GL_RGBA8, 4, 4);
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, host_buffer);
    gl.BindTextureUnit(0, host_texture);
    gl.BindFramebuffer(GL_FRAMEBUFFER, gbuffer.framebuffer());

    antumbra_planner_desc desc{};
    desc.struct_size = sizeof desc;
    antumbra_planner* planner = nullptr;
    REQUIRE(antumbra_planner_create(g.context(), &desc, &planner) == ANTUMBRA_OK);
    antumbra_plan_policy policy{};
    policy.struct_size = sizeof policy;
    policy.kind = ANTUMBRA_POLICY_EXACT;
    const antumbra_light both[2] = {world.light(0), world.light(1)};
    auto action = [&](uint32_t i) {
        antumbra_plan_entry e{};
        e.struct_size = sizeof e;
        REQUIRE(antumbra_plan_get_entry(planner, i, &e) == ANTUMBRA_OK);
        return std::make_pair(uint32_t(e.action), uint32_t(e.skip_reason));
    };
    // The control: the frustum alone keeps both.
    REQUIRE(antumbra_plan(planner, world.handle(), both, 2, &frame, &policy) == ANTUMBRA_OK);
    CHECK(action(0).first == uint32_t(ANTUMBRA_PLAN_RUN));
    CHECK(action(1).first == uint32_t(ANTUMBRA_PLAN_RUN));

    policy.flags = ANTUMBRA_PLAN_DEPTH_BOUNDS;
    const auto before = gl_state(gl);
    const antumbra_status st = antumbra_plan(planner, world.handle(), both, 2, &frame, &policy);
    INFO(antumbra_get_error_message(g.context()));
    REQUIRE(st == ANTUMBRA_OK);
    check_gl_state_unchanged(gl, before);
    CHECK(gl.GetError() == GL_NO_ERROR);
    CHECK(action(0).first == uint32_t(ANTUMBRA_PLAN_SKIP));
    CHECK(action(0).second == uint32_t(ANTUMBRA_SKIP_OUT_OF_VIEW));
    CHECK(action(1).first == uint32_t(ANTUMBRA_PLAN_RUN));

    antumbra_planner_destroy(planner);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, 0);
    gl.BindTextureUnit(0, 0);
    gl.DeleteBuffers(1, &host_buffer);
    gl.DeleteTextures(1, &host_texture);
}

namespace {

std::vector<float> read_red(const GladGLContext& gl, GLuint texture, int width, int height) {
    std::vector<float> red(size_t(width) * size_t(height));
    gl.GetTextureImage(texture, 0, GL_RED, GL_FLOAT, GLsizei(red.size() * sizeof(float)), red.data());
    return red;
}

}  // namespace

TEST_CASE("the planner's depth bounds drop the cube faces that see only receivers hidden from the camera",
          "[culling][depth_bounds]") {
    // A wall filling the view; behind it a point light. The ground and a cube behind the
    // wall are in the camera's frustum but hidden by the wall: with the depth bounds both are
    // marked not receiving for the light's passes, and cubemap's face culling leaves undrawn
    // the faces only they reach: -z (the cube, the ground behind the light) and -y (the
    // ground below it). The wall's box, clipped to the camera's frustum, still reaches +z,
    // +y, +x and -x.
    Scene s = walled_yard({0.0, 1.0, -2.5});
    s.lights.push_back(point_light({0.0, 1.0, -1.0}, 3.0));
    World world(std::move(s));
    const Camera cam = look_camera({0.0, 1.5, 2.5}, {0.0, 1.5, 0.0}, 96);
    Gl& g = Gl::get();
    const GladGLContext& gl = g.gl();
    antumbra::host::GBuffer gbuffer(gl, cam.width, cam.height);
    world.renderer().draw_gbuffer(gbuffer, cam);
    const antumbra_frame_desc frame = gbuffer.frame(cam);

    // The six-face mask: cubemap alone, face culling off.
    Technique six("cubemap");
    six.set("face_culling", 0.0);
    REQUIRE(antumbra_technique_render(six.get(), world.handle(), world.light(0), &frame, nullptr) == ANTUMBRA_OK);
    const std::vector<float> expected = read_red(gl, gbuffer.visibility(), cam.width, cam.height);

    // A model that makes cubemap (six passes: one pass per face drawn) the planner's choice.
    const std::string model = (std::filesystem::temp_directory_path() / "antumbra-depth-bounds-faces.json").string();
    std::ofstream(model) << R"({"format": "antumbra-calibration/1", "unshadowed_ms": 1.0, "techniques": [
        {"technique": "cubemap", "light": "point", "params": {"fill": 0}, "cost_ratio": 1.1, "misclassified": 0}]})";
    antumbra_planner_desc desc{};
    desc.struct_size = sizeof desc;
    desc.calibration_path = model.c_str();
    antumbra_planner* planner = nullptr;
    REQUIRE(antumbra_planner_create(g.context(), &desc, &planner) == ANTUMBRA_OK);
    GLuint output = 0;
    gl.CreateTextures(GL_TEXTURE_2D, 1, &output);
    gl.TextureStorage2D(output, 1, GL_R32F, cam.width, cam.height);
    const antumbra_light light = world.light(0);
    auto planned = [&](uint32_t flags) {
        antumbra_plan_policy policy{};
        policy.struct_size = sizeof policy;
        policy.kind = ANTUMBRA_POLICY_MAX_ERROR;
        policy.flags = flags | ANTUMBRA_PLAN_NO_REUSE;
        REQUIRE(antumbra_plan(planner, world.handle(), &light, 1, &frame, &policy) == ANTUMBRA_OK);
        gl.BindFramebuffer(GL_FRAMEBUFFER, gbuffer.framebuffer());
        const auto before = gl_state(gl);
        const antumbra_status st = antumbra_plan_execute(planner, world.handle(), &frame, &output, 0);
        INFO(antumbra_get_error_message(g.context()));
        REQUIRE(st == ANTUMBRA_OK);
        check_gl_state_unchanged(gl, before);
        CHECK(gl.GetError() == GL_NO_ERROR);
        gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
        antumbra_plan_entry e{};
        e.struct_size = sizeof e;
        REQUIRE(antumbra_plan_get_entry(planner, 0, &e) == ANTUMBRA_OK);
        CHECK(e.action == uint32_t(ANTUMBRA_PLAN_RUN));
        antumbra_plugin* cubemap = nullptr;
        REQUIRE(antumbra_plugin_find(g.context(), "cubemap", &cubemap) == ANTUMBRA_OK);
        CHECK(e.plugin == cubemap);
        return e.pass_count;
    };
    // The frustum alone: the ground and the cube behind the wall are visible receivers, so
    // all six faces are drawn (six face passes and the resolve).
    CHECK(planned(0) == 7u);
    CHECK(read_red(gl, output, cam.width, cam.height) == expected);
    // With the depth bounds -z and -y are not drawn, and the mask is the six faces' bit for bit.
    CHECK(planned(ANTUMBRA_PLAN_DEPTH_BOUNDS) == 5u);
    CHECK(read_red(gl, output, cam.width, cam.height) == expected);

    // The camera decides which receivers are hidden, and through them which casters the
    // map holds: cubemap's caster culling leaves out a caster whose face plane separates it
    // from the light and every receiver, and with the ground and the cube marked, the cube
    // (which could shadow only them) is such a caster. So a camera from above (nothing
    // hidden: six faces, every caster) and then the wall camera redraw the map (cached 0,
    // four faces), the mask still the six faces'; the wall camera again reuses it (cached,
    // the resolve only).
    const Camera above = look_camera({0.0, 9.0, 3.0}, {0.0, 0.0, -1.0}, 96);
    antumbra::host::GBuffer above_gbuffer(gl, above.width, above.height);
    world.renderer().draw_gbuffer(above_gbuffer, above);
    auto execute_at = [&](const antumbra_frame_desc& at) {
        antumbra_plan_policy policy{};
        policy.struct_size = sizeof policy;
        policy.kind = ANTUMBRA_POLICY_MAX_ERROR;
        policy.flags = ANTUMBRA_PLAN_DEPTH_BOUNDS;
        REQUIRE(antumbra_plan(planner, world.handle(), &light, 1, &at, &policy) == ANTUMBRA_OK);
        REQUIRE(antumbra_plan_execute(planner, world.handle(), &at, &output, 0) == ANTUMBRA_OK);
        antumbra_plan_entry e{};
        e.struct_size = sizeof e;
        REQUIRE(antumbra_plan_get_entry(planner, 0, &e) == ANTUMBRA_OK);
        return e;
    };
    CHECK(execute_at(above_gbuffer.frame(above)).pass_count == 7u);
    const antumbra_plan_entry behind_wall = execute_at(frame);
    CHECK(behind_wall.cached == 0u);
    CHECK(behind_wall.pass_count == 5u);
    CHECK(read_red(gl, output, cam.width, cam.height) == expected);
    const antumbra_plan_entry again = execute_at(frame);
    CHECK(again.cached == 1u);
    CHECK(again.pass_count == 1u);
    CHECK(read_red(gl, output, cam.width, cam.height) == expected);

    antumbra_planner_destroy(planner);
    gl.DeleteTextures(1, &output);
    std::remove(model.c_str());
}
