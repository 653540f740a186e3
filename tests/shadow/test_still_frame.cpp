// A still frame costs nothing over the unshadowed one only if nothing is re-rendered, and
// that is sound only if every reused mask is the mask this frame would get. The planner's
// KEEP_OUTPUTS reuse (antumbra_plan_execute) is checked here against what a fresh
// technique renders: a still frame writes nothing; a moved camera, and an instance that
// moves in view without ever entering the light's reach (it changes the host's depth image,
// not the light's map), both render again and give the fresh mask.
#include <catch2/catch.hpp>

#include "harness.hpp"

#include "host/image_io.hpp"

#include <antumbra/planner.h>

#include <glm/gtc/matrix_transform.hpp>

using namespace shadowtest;

namespace {

constexpr int kSize = 128;
constexpr size_t kBlocker = 1;

// A spot light over the ground, and a sphere between the camera and the spot's lit disc,
// outside the cone (it shadows nothing, but hides part of the disc from the camera).
Scene spot_and_blocker_scene() {
    Scene s;
    s.add_instance(s.add_mesh(antumbra::host::make_plane(8.0, 8)), glm::dmat4(1.0), glm::vec3(0.8f), "ground");
    const uint32_t sphere = s.add_mesh(antumbra::host::make_uv_sphere(0.25, 24, 48));
    s.add_instance(sphere, glm::translate(glm::dmat4(1.0), {-0.75, 2.5, 2.0}), glm::vec3(0.7f), "blocker");
    s.lights.push_back(spot_light({-1.5, 2.5, 0.0}, {-1.5, 0.0, 0.0}, 0.35, 4.0));
    return s;
}

struct PlannedFrame {
    std::vector<float> mask;
    antumbra_plan_entry entry{};
};

class KeptOutputs {
public:
    KeptOutputs() : gl_(Gl::get().gl()) {
        antumbra_planner_desc desc{};
        desc.struct_size = sizeof desc;
        REQUIRE(antumbra_planner_create(Gl::get().context(), &desc, &planner_) == ANTUMBRA_OK);
        gl_.CreateTextures(GL_TEXTURE_2D, 1, &output_);
        gl_.TextureStorage2D(output_, 1, GL_R32F, kSize, kSize);
    }
    ~KeptOutputs() {
        antumbra_planner_destroy(planner_);
        gl_.DeleteTextures(1, &output_);
    }
    KeptOutputs(const KeptOutputs&) = delete;
    KeptOutputs& operator=(const KeptOutputs&) = delete;

    // One host frame: the G-buffer, the plan with kept outputs, its execution.
    PlannedFrame frame(World& world, const Camera& camera) {
        antumbra::host::GBuffer gbuffer(gl_, kSize, kSize);
        world.renderer().draw_gbuffer(gbuffer, camera);
        const antumbra_frame_desc frame = gbuffer.frame(camera);
        antumbra_plan_policy policy{};
        policy.struct_size = sizeof policy;
        policy.kind = ANTUMBRA_POLICY_EXACT;
        policy.flags = ANTUMBRA_PLAN_KEEP_OUTPUTS;
        const antumbra_light light = world.light(0);
        REQUIRE(antumbra_plan(planner_, world.handle(), &light, 1, &frame, &policy) == ANTUMBRA_OK);
        REQUIRE(antumbra_plan_execute(planner_, world.handle(), &frame, &output_, 0) == ANTUMBRA_OK);
        PlannedFrame f;
        f.entry.struct_size = sizeof f.entry;
        REQUIRE(antumbra_plan_get_entry(planner_, 0, &f.entry) == ANTUMBRA_OK);
        f.mask = antumbra::host::read_red_float(gl_, output_, kSize, kSize);
        return f;
    }

private:
    const GladGLContext& gl_;
    antumbra_planner* planner_ = nullptr;
    GLuint output_ = 0;
};

// What a fresh instance of the planned technique renders for this frame.
std::vector<float> fresh_mask(World& world, const PlannedFrame& planned, const Camera& camera) {
    antumbra_technique_info info{};
    info.struct_size = sizeof info;
    REQUIRE(antumbra_plugin_get_info(planned.entry.plugin, &info) == ANTUMBRA_OK);
    Technique fresh(info.name);
    return render(world, fresh, world.light(0), camera).visibility;
}

size_t differing(const std::vector<float>& a, const std::vector<float>& b) {
    size_t n = 0;
    for (size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
    return n;
}

}  // namespace

TEST_CASE("a still frame reuses its kept mask; a moved camera or instance renders the fresh one", "[still_frame]") {
    World world(spot_and_blocker_scene());
    KeptOutputs kept;
    const Camera camera = look_camera({0.0, 5.0, 4.0}, {-1.0, 0.0, 0.0}, kSize);

    const PlannedFrame first = kept.frame(world, camera);
    CHECK(first.entry.pass_count > 0);
    CHECK(differing(first.mask, fresh_mask(world, first, camera)) == 0);
    // Nothing moved: nothing is drawn, and the output keeps the mask.
    (void)kept.frame(world, camera);  // the first execute with the output recorded
    const PlannedFrame still = kept.frame(world, camera);
    CHECK(still.entry.cached == 1);
    CHECK(still.entry.pass_count == 0);
    CHECK(differing(still.mask, first.mask) == 0);

    SECTION("the camera moves") {
        const Camera moved = look_camera({0.3, 5.0, 4.0}, {-0.8, 0.0, 0.0}, kSize);
        const PlannedFrame after = kept.frame(world, moved);
        CHECK(after.entry.pass_count > 0);
        CHECK(differing(after.mask, fresh_mask(world, after, moved)) == 0);
    }
    SECTION("an instance moves in view, never entering the light's reach") {
        world.update_instance(kBlocker, glm::translate(glm::dmat4(1.0), {-0.15, 2.5, 2.0}), 0);
        const std::vector<float> expected = fresh_mask(world, first, camera);
        REQUIRE(differing(expected, first.mask) > 0);  // the host's depth changed under the lit disc
        const PlannedFrame after = kept.frame(world, camera);
        CHECK(after.entry.pass_count > 0);
        CHECK(differing(after.mask, expected) == 0);
    }
}
