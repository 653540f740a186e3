// A still frame (nothing moved: camera, lights, instances, policy) gets its plan back from
// antumbra_plan without planning again; every kind of change the plan depends on plans
// again, and the plan made then is the plan a planner that never memoised would make.
#include <catch2/catch.hpp>

#include "harness.hpp"

#include "host/image_io.hpp"

#include <antumbra/planner.h>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>

#include <unistd.h>
#include <functional>

using namespace shadowtest;

namespace {

constexpr int kSize = 96;

// Two spots over the ground and a box under the first: one light runs, one is skipped (no
// caster in its shaft), so a plan holds both kinds of decision.
Scene two_spots_scene() {
    Scene s;
    s.add_instance(s.add_mesh(antumbra::host::make_plane(8.0, 4)), glm::dmat4(1.0), glm::vec3(0.8f), "ground");
    s.add_instance(s.add_mesh(antumbra::host::make_box({0.5, 0.5, 0.5})),
                   glm::translate(glm::dmat4(1.0), {-1.5, 0.5, 0.0}), glm::vec3(0.7f), "box");
    s.lights.push_back(spot_light({-1.5, 3.0, 0.0}, {-1.5, 0.0, 0.0}, 0.5, 5.0));
    s.lights.push_back(spot_light({2.0, 3.0, 0.0}, {2.0, 0.0, 0.0}, 0.5, 5.0));
    return s;
}

struct Planned {
    std::vector<antumbra_plan_entry> entries;
    bool memoised = false;
    uint64_t plans_made = 0;
};

class Planner {
public:
    Planner() {
        antumbra_planner_desc desc{};
        desc.struct_size = sizeof desc;
        REQUIRE(antumbra_planner_create(Gl::get().context(), &desc, &planner_) == ANTUMBRA_OK);
    }
    ~Planner() { antumbra_planner_destroy(planner_); }
    Planner(const Planner&) = delete;
    Planner& operator=(const Planner&) = delete;

    Planned plan(const World& world, const std::vector<antumbra_light>& lights, const antumbra_frame_desc& frame,
                 const antumbra_plan_policy& policy) {
        REQUIRE(antumbra_plan(planner_, world.handle(), lights.data(), uint32_t(lights.size()), &frame, &policy) ==
                ANTUMBRA_OK);
        Planned p;
        for (uint32_t i = 0; i < antumbra_plan_entry_count(planner_); ++i) {
            antumbra_plan_entry e{};
            e.struct_size = sizeof e;
            REQUIRE(antumbra_plan_get_entry(planner_, i, &e) == ANTUMBRA_OK);
            p.entries.push_back(e);
        }
        const nlohmann::json report = nlohmann::json::parse(antumbra_plan_report(planner_));
        p.memoised = report.at("memoised").get<bool>();
        p.plans_made = report.at("plans_made").get<uint64_t>();
        return p;
    }
    antumbra_planner* get() const { return planner_; }

private:
    antumbra_planner* planner_ = nullptr;
};

// The decisions of two plans (not what execute filled in), field by field.
bool same_decisions(const Planned& a, const Planned& b) {
    if (a.entries.size() != b.entries.size()) return false;
    for (size_t i = 0; i < a.entries.size(); ++i) {
        const antumbra_plan_entry &x = a.entries[i], &y = b.entries[i];
        if (x.action != y.action || x.light.id != y.light.id || x.skip_reason != y.skip_reason || x.plugin != y.plugin ||
            x.hard_by_penumbra != y.hard_by_penumbra || x.param_count != y.param_count ||
            std::memcmp(x.param_ids, y.param_ids, sizeof x.param_ids) != 0 ||
            std::memcmp(x.param_values, y.param_values, sizeof x.param_values) != 0 ||
            x.predicted_ms != y.predicted_ms || x.predicted_error != y.predicted_error ||
            !(x.penumbra_pixels == y.penumbra_pixels))
            return false;
    }
    return true;
}

antumbra_plan_policy max_error_policy() {
    antumbra_plan_policy p{};
    p.struct_size = sizeof p;
    p.kind = ANTUMBRA_POLICY_MAX_ERROR;
    return p;
}

}  // namespace

TEST_CASE("a still frame returns the previous plan; every kind of change plans again", "[plan_memo]") {
    World world(two_spots_scene());
    antumbra::host::GBuffer gbuffer(Gl::get().gl(), kSize, kSize);
    const Camera camera = look_camera({0.0, 6.0, 5.0}, {0.0, 0.0, 0.0}, kSize);
    const antumbra_frame_desc frame = gbuffer.frame(camera);
    const std::vector<antumbra_light> lights = {world.light(0), world.light(1)};
    const antumbra_plan_policy policy = max_error_policy();
    std::vector<GLuint> outputs(2);
    const GladGLContext& gl = Gl::get().gl();
    gl.CreateTextures(GL_TEXTURE_2D, 2, outputs.data());
    for (GLuint t : outputs) gl.TextureStorage2D(t, 1, GL_R32F, kSize, kSize);

    Planner planner;
    const Planned first = planner.plan(world, lights, frame, policy);
    CHECK_FALSE(first.memoised);
    CHECK(first.plans_made == 1);
    REQUIRE(first.entries.size() == 2);
    CHECK(first.entries[0].action == ANTUMBRA_PLAN_RUN);
    CHECK(first.entries[1].action == ANTUMBRA_PLAN_SKIP);

    SECTION("the same inputs: the same plan, not planned again") {
        const Planned again = planner.plan(world, lights, frame, policy);
        CHECK(again.memoised);
        CHECK(again.plans_made == 1);
        CHECK(same_decisions(again, first));
    }

    SECTION("an execute that changes what ran plans again (now reuse); a still frame after it is memoised") {
        REQUIRE(antumbra_plan_execute(planner.get(), world.handle(), &frame, outputs.data(), 0) == ANTUMBRA_OK);
        const Planned after = planner.plan(world, lights, frame, policy);
        CHECK_FALSE(after.memoised);
        CHECK(after.plans_made == 2);
        CHECK(after.entries[0].action == ANTUMBRA_PLAN_REUSE);
        REQUIRE(antumbra_plan_execute(planner.get(), world.handle(), &frame, outputs.data(), 0) == ANTUMBRA_OK);
        const Planned still = planner.plan(world, lights, frame, policy);
        CHECK(still.memoised);
        CHECK(still.plans_made == 2);
        CHECK(same_decisions(still, after));
        // A memoised plan is a plan not yet executed: execute's fields start over.
        for (const antumbra_plan_entry& e : still.entries) {
            CHECK(e.executed == 0);
            CHECK(e.pass_count == 0);
        }
    }

    // Each change the plan reads, made alone; the plan must be made again, and equal to the
    // plan a new planner (which has no memo) makes from the same inputs.
    struct Change {
        const char* what;
        std::function<void(antumbra_frame_desc&, antumbra_plan_policy&, std::vector<antumbra_light>&)> apply;
    };
    const std::vector<Change> changes = {
        {"camera moved", [](antumbra_frame_desc& f, antumbra_plan_policy&, std::vector<antumbra_light>&) { f.view[12] += 1e-6; }},
        {"projection", [](antumbra_frame_desc& f, antumbra_plan_policy&, std::vector<antumbra_light>&) { f.projection[5] *= 1.01; }},
        {"viewport", [](antumbra_frame_desc& f, antumbra_plan_policy&, std::vector<antumbra_light>&) { f.viewport[3] = kSize / 2; }},
        {"policy kind", [](antumbra_frame_desc&, antumbra_plan_policy& p, std::vector<antumbra_light>&) { p.kind = ANTUMBRA_POLICY_EXACT; }},
        {"policy flags", [](antumbra_frame_desc&, antumbra_plan_policy& p, std::vector<antumbra_light>&) { p.flags = ANTUMBRA_PLAN_NO_CULLING; }},
        {"policy target", [](antumbra_frame_desc&, antumbra_plan_policy& p, std::vector<antumbra_light>&) { p.max_misclassified = 0.02; }},
        {"light list", [](antumbra_frame_desc&, antumbra_plan_policy&, std::vector<antumbra_light>& l) { l.pop_back(); }},
    };
    for (const Change& c : changes) {
        SECTION(std::string("a change of ") + c.what + " plans again") {
            antumbra_frame_desc f = frame;
            antumbra_plan_policy p = policy;
            std::vector<antumbra_light> l = lights;
            c.apply(f, p, l);
            const Planned changed = planner.plan(world, l, f, p);
            CHECK_FALSE(changed.memoised);
            CHECK(changed.plans_made == 2);
            Planner fresh;
            CHECK(same_decisions(changed, fresh.plan(world, l, f, p)));
        }
    }

    SECTION("a light updated (even to the same values) plans again") {
        world.update_light(1, world.scene().lights[1]);
        const Planned changed = planner.plan(world, lights, frame, policy);
        CHECK_FALSE(changed.memoised);
        CHECK(changed.plans_made == 2);
    }

    SECTION("the box moved under the second spot: plans again, and the second spot now runs") {
        world.update_instance(1, glm::translate(glm::dmat4(1.0), {2.0, 0.5, 0.0}), 0);
        const Planned changed = planner.plan(world, lights, frame, policy);
        CHECK_FALSE(changed.memoised);
        CHECK(changed.plans_made == 2);
        CHECK(changed.entries[1].action == ANTUMBRA_PLAN_RUN);
        CHECK(changed.entries[0].action == ANTUMBRA_PLAN_SKIP);
    }

    SECTION("another scene with the same lights' inputs plans again") {
        World other(two_spots_scene());
        const std::vector<antumbra_light> other_lights = {other.light(0), other.light(1)};
        const Planned changed = planner.plan(other, other_lights, frame, policy);
        CHECK_FALSE(changed.memoised);
    }
    gl.DeleteTextures(2, outputs.data());
}

TEST_CASE("a calibration entry naming more parameters than an entry shows runs with all of them", "[plan_memo]") {
    // A calibration names every parameter of a configuration (scripts/calibrate.py); the
    // public entry has ANTUMBRA_PLAN_MAX_PARAMS slots. Planned values past the eighth name
    // (shadowmap's slope_bias is its ninth, by name) must still be set at execute. The spot
    // is low and to the side, so the box's faces slope in its view and slope_bias shows.
    Scene scene = two_spots_scene();
    scene.lights[0] = spot_light({1.5, 2.0, 1.5}, {-1.5, 0.5, 0.0}, 0.6, 8.0);
    World world(std::move(scene));
    antumbra_plugin* plugin = Gl::get().plugin("shadowmap");
    antumbra_technique_info info{};
    info.struct_size = sizeof info;
    REQUIRE(antumbra_plugin_get_info(plugin, &info) == ANTUMBRA_OK);
    REQUIRE(info.param_count > ANTUMBRA_PLAN_MAX_PARAMS);
    nlohmann::json params = nlohmann::json::object();
    for (uint32_t i = 0; i < info.param_count; ++i) {
        antumbra_param_info p{};
        p.struct_size = sizeof p;
        REQUIRE(antumbra_plugin_get_param_info(plugin, i, &p) == ANTUMBRA_OK);
        params[p.name] = p.default_value;
    }
    params["slope_bias"] = 16.0;  // the last by name; at coarse texels the mask shows it
    params["resolution"] = 128.0;
    const nlohmann::json calibration = {
        {"format", "antumbra-calibration/1"},
        {"unshadowed_ms", 1.0},
        {"techniques",
         {{{"technique", "shadowmap"}, {"light", "spot"}, {"params", params}, {"cost_ratio", 1.5}, {"misclassified", 0.0}}}}};
    const std::string path = (std::filesystem::temp_directory_path() / ("antumbra_plan_memo_" + std::to_string(::getpid()) + ".json")).string();
    {
        std::ofstream out(path);
        out << calibration.dump();
    }
    antumbra_planner_desc desc{};
    desc.struct_size = sizeof desc;
    desc.calibration_path = path.c_str();
    antumbra_planner* planner = nullptr;
    const antumbra_status created = antumbra_planner_create(Gl::get().context(), &desc, &planner);
    std::filesystem::remove(path);
    REQUIRE(created == ANTUMBRA_OK);

    const Camera camera = look_camera({0.0, 6.0, 5.0}, {0.0, 0.0, 0.0}, kSize);
    antumbra::host::GBuffer gbuffer(Gl::get().gl(), kSize, kSize);
    world.renderer().draw_gbuffer(gbuffer, camera);
    const antumbra_frame_desc frame = gbuffer.frame(camera);
    const antumbra_plan_policy policy = max_error_policy();
    const antumbra_light light = world.light(0);
    GLuint output = 0;
    const GladGLContext& gl = Gl::get().gl();
    gl.CreateTextures(GL_TEXTURE_2D, 1, &output);
    gl.TextureStorage2D(output, 1, GL_R32F, kSize, kSize);
    REQUIRE(antumbra_plan(planner, world.handle(), &light, 1, &frame, &policy) == ANTUMBRA_OK);
    antumbra_plan_entry e{};
    e.struct_size = sizeof e;
    REQUIRE(antumbra_plan_get_entry(planner, 0, &e) == ANTUMBRA_OK);
    CHECK(e.plugin == plugin);
    CHECK(e.param_count == 2);  // only what differs from the defaults
    REQUIRE(antumbra_plan_execute(planner, world.handle(), &frame, &output, 0) == ANTUMBRA_OK);
    const std::vector<float> planned = antumbra::host::read_red_float(gl, output, kSize, kSize);
    gl.DeleteTextures(1, &output);
    antumbra_planner_destroy(planner);

    Technique by_hand("shadowmap");
    by_hand.set("slope_bias", 16.0).set("resolution", 128.0);
    Technique defaults("shadowmap");
    defaults.set("resolution", 128.0);
    const std::vector<float> expected = render(world, by_hand, light, camera).visibility;
    const std::vector<float> at_defaults = render(world, defaults, light, camera).visibility;
    REQUIRE(expected != at_defaults);  // the parameter shows in the mask
    CHECK(planned == expected);
}
