// Bad input to the planner (planner.h), added after issue 17's audit: calibration files,
// planner descriptors, policies, light lists and plan executions. Each is refused with its
// status and a message that names what was wrong, raises no GL error, leaves the host's GL
// state as it was and writes nothing into the host's output textures.
#include <catch2/catch.hpp>

#include "fixture.hpp"
#include "gl/state.hpp"

#include <antumbra/planner.h>

#include <cmath>
#include <fstream>
#include <limits>

using namespace reliability;

namespace {

std::string temp_file(const std::string& name, const std::string& text) {
    const std::string path = "/tmp/antumbra_planner_input_" + std::to_string(getpid()) + "_" + name;
    std::ofstream(path) << text;
    return path;
}

// A calibration with one shadowmap entry whose fields after "light" are `fields`.
std::string calibration_with(const std::string& fields) {
    return R"({"format": "antumbra-calibration/1", "unshadowed_ms": 2.0, "techniques": [)"
           R"({"technique": "shadowmap", "light": "point", )" +
           fields + "}]}";
}

antumbra_status create_planner(antumbra_context* ctx, const char* calibration, antumbra_planner** out) {
    antumbra_planner_desc d{};
    d.struct_size = sizeof d;
    d.calibration_path = calibration;
    return antumbra_planner_create(ctx, &d, out);
}

antumbra_plan_policy exact_policy() {
    antumbra_plan_policy p{};
    p.struct_size = sizeof p;
    p.kind = ANTUMBRA_POLICY_EXACT;
    return p;
}

// The host's GL state and its output texture, before a call and after it.
struct HostWatch {
    explicit HostWatch(BoxScene& scene) : f(scene), before(antumbra::gl::StateSnapshot::capture(scene.egl.gl())) {
        const GLfloat sentinel[4] = {0.25f, 0.25f, 0.25f, 0.25f};
        scene.egl.gl().ClearTexImage(scene.gbuffer.visibility(), 0, GL_RGBA, GL_FLOAT, sentinel);
    }
    // Every difference from the state before, and whether the output still holds the sentinel.
    std::vector<std::string> changes() const {
        std::vector<std::string> out = before.differences(antumbra::gl::StateSnapshot::capture(f.egl.gl()));
        if (const GLenum e = f.egl.gl().GetError(); e != GL_NO_ERROR) out.push_back("GL error " + std::to_string(e));
        for (float v : f.mask())
            if (std::fabs(v - 0.25f) > 0.01f) {
                out.push_back("the output texture was written");
                break;
            }
        return out;
    }
    BoxScene& f;
    antumbra::gl::StateSnapshot before;
};

}  // namespace

TEST_CASE("calibration values out of their range are refused with the key named", "[bad-input][planner]") {
    BoxScene f;
    struct Case {
        const char* fields;
        const char* message;
    };
    const Case cases[] = {
        {R"("cost_ratio": 2.0, "misclassified": -0.5)", "techniques[0].misclassified is not a fraction in [0, 1]"},
        {R"("cost_ratio": 2.0, "misclassified": 1.5)", "techniques[0].misclassified is not a fraction in [0, 1]"},
        {R"("cost_ratio": 2.0, "misclassified": "0.01")", "techniques[0].misclassified is not a fraction in [0, 1]"},
        {R"("cost_ratio": 2.0, "mae": -1)", "techniques[0].mae is not a mean absolute error in [0, 1]"},
        {R"("cost_ratio": 2.0, "mae": null)", "techniques[0].mae is not a mean absolute error in [0, 1]"},
        {R"("cost_ratio": 2.0, "cached_ratio": 0)", "techniques[0].cached_ratio is not a positive number"},
        {R"("cost_ratio": "2")", "techniques[0].cost_ratio is missing or not positive"},
        {R"("cost_ratio": -3)", "techniques[0].cost_ratio is missing or not positive"},
    };
    for (const Case& c : cases) {
        const std::string path = temp_file("range.json", calibration_with(c.fields));
        antumbra_planner* planner = nullptr;
        INFO(c.fields);
        CHECK(create_planner(f.lib.get(), path.c_str(), &planner) == ANTUMBRA_ERROR_OUT_OF_RANGE);
        CHECK(planner == nullptr);
        CHECK(last_error(f.lib.get()) == "antumbra_planner_create: calibration '" + path + "': " + c.message);
        std::remove(path.c_str());
    }
    // The same file with values in range is a calibration.
    const std::string path = temp_file(
        "good.json", calibration_with(R"("cost_ratio": 2.0, "cached_ratio": 1.2, "misclassified": 0.002, "mae": 0.004)"));
    antumbra_planner* planner = nullptr;
    REQUIRE(create_planner(f.lib.get(), path.c_str(), &planner) == ANTUMBRA_OK);
    antumbra_planner_destroy(planner);
    std::remove(path.c_str());
}

TEST_CASE("planner descriptors and calibration files that cannot be used say why", "[bad-input][planner]") {
    BoxScene f;
    antumbra_planner* planner = nullptr;
    antumbra_planner_desc d{};
    d.struct_size = sizeof d;
    CHECK(antumbra_planner_create(nullptr, &d, &planner) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(std::string(antumbra_get_error_message(nullptr)) == "antumbra_planner_create: context is NULL");
    CHECK(antumbra_planner_create(f.lib.get(), nullptr, &planner) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(last_error(f.lib.get()) == "antumbra_planner_create: desc and out_planner must not be NULL");
    d.reserved = 1;
    CHECK(antumbra_planner_create(f.lib.get(), &d, &planner) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(last_error(f.lib.get()) == "antumbra_planner_create: desc->reserved must be 0");
    d.reserved = 0;
    d.struct_size = 4;
    CHECK(antumbra_planner_create(f.lib.get(), &d, &planner) == ANTUMBRA_ERROR_STRUCT_SIZE);
    CHECK_THAT(last_error(f.lib.get()), Catch::Contains("antumbra_planner_create: desc"));
    CHECK(create_planner(f.lib.get(), "/nonexistent/calibration.json", &planner) == ANTUMBRA_ERROR_NOT_FOUND);
    CHECK(last_error(f.lib.get()) == "antumbra_planner_create: calibration cannot open '/nonexistent/calibration.json'");
    const std::string truncated = temp_file("truncated.json", R"({"format": "antumbra-calibration/1", "unsha)");
    CHECK(create_planner(f.lib.get(), truncated.c_str(), &planner) == ANTUMBRA_ERROR_OUT_OF_RANGE);
    CHECK(last_error(f.lib.get()) == "antumbra_planner_create: calibration '" + truncated + "' is not JSON (an object)");
    std::remove(truncated.c_str());
    const std::string other = temp_file("other.json", R"({"format": "antumbra-results/1"})");
    CHECK(create_planner(f.lib.get(), other.c_str(), &planner) == ANTUMBRA_ERROR_OUT_OF_RANGE);
    CHECK(last_error(f.lib.get()) ==
          "antumbra_planner_create: calibration '" + other + "': format is not \"antumbra-calibration/1\"");
    std::remove(other.c_str());
    CHECK(planner == nullptr);
    CHECK(f.egl.gl().GetError() == GL_NO_ERROR);
}

TEST_CASE("bad policies, frames and light lists are refused by antumbra_plan with what was wrong",
          "[bad-input][planner]") {
    BoxScene f;
    antumbra_planner* planner = nullptr;
    REQUIRE(create_planner(f.lib.get(), nullptr, &planner) == ANTUMBRA_OK);
    const antumbra_frame_desc frame = f.gbuffer.frame(f.camera);
    antumbra_scene* scene = f.registered->get();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    struct Case {
        const char* what;
        antumbra_plan_policy policy;
        antumbra_status status;
        const char* message;
    };
    auto with = [](auto change) {
        antumbra_plan_policy p = exact_policy();
        change(p);
        return p;
    };
    const Case cases[] = {
        {"kind 7", with([](antumbra_plan_policy& p) { p.kind = 7; }), ANTUMBRA_ERROR_INVALID_ARGUMENT,
         "antumbra_plan: policy->kind 7 is not an ANTUMBRA_POLICY_* value"},
        {"unknown flag", with([](antumbra_plan_policy& p) { p.flags = 1u << 20; }), ANTUMBRA_ERROR_INVALID_ARGUMENT,
         "antumbra_plan: unknown bits in policy->flags"},
        {"reserved", with([](antumbra_plan_policy& p) { p.reserved = 3; }), ANTUMBRA_ERROR_INVALID_ARGUMENT,
         "antumbra_plan: policy->reserved must be 0"},
        {"budget 0", with([](antumbra_plan_policy& p) { p.kind = ANTUMBRA_POLICY_BUDGET_MS; }),
         ANTUMBRA_ERROR_INVALID_ARGUMENT, "antumbra_plan: the budget_ms policy needs budget_ms > 0"},
        {"NaN target", with([nan](antumbra_plan_policy& p) { p.kind = ANTUMBRA_POLICY_MAX_ERROR; p.max_mae = nan; }),
         ANTUMBRA_ERROR_INVALID_ARGUMENT, "antumbra_plan: policy targets must be finite and >= 0"},
        {"negative target", with([](antumbra_plan_policy& p) { p.max_misclassified = -0.1; }),
         ANTUMBRA_ERROR_INVALID_ARGUMENT, "antumbra_plan: policy targets must be finite and >= 0"},
        {"struct_size", with([](antumbra_plan_policy& p) { p.struct_size = 2; }), ANTUMBRA_ERROR_STRUCT_SIZE,
         "antumbra_plan: policy"},
    };
    for (const Case& c : cases) {
        INFO(c.what);
        HostWatch watch(f);
        CHECK(antumbra_plan(planner, scene, nullptr, 0, &frame, &c.policy) == c.status);
        CHECK_THAT(last_error(f.lib.get()), Catch::StartsWith(c.message));
        CHECK(watch.changes().empty());
    }
    const antumbra_plan_policy policy = exact_policy();
    CHECK(antumbra_plan(planner, scene, nullptr, 0, &frame, nullptr) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(last_error(f.lib.get()) == "antumbra_plan: policy is NULL");
    CHECK(antumbra_plan(nullptr, scene, nullptr, 0, &frame, &policy) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(std::string(antumbra_get_error_message(nullptr)) == "antumbra_plan: planner is NULL");
    CHECK(antumbra_plan(planner, scene, nullptr, 2, &frame, &policy) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(last_error(f.lib.get()) == "antumbra_plan: lights is NULL with count > 0");
    const antumbra_light missing{0xBAD};
    CHECK(antumbra_plan(planner, scene, &missing, 1, &frame, &policy) == ANTUMBRA_ERROR_INVALID_HANDLE);
    CHECK_THAT(last_error(f.lib.get()), Catch::StartsWith("antumbra_plan: lights[0]"));
    antumbra_frame_desc nan_view = frame;
    nan_view.view[5] = nan;
    CHECK(antumbra_plan(planner, scene, nullptr, 0, &nan_view, &policy) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(last_error(f.lib.get()) == "antumbra_plan: frame->view or projection holds NaN or Inf");
    // A refused plan is no plan: nothing to get or execute.
    CHECK(antumbra_plan_entry_count(planner) == 0);
    antumbra_planner_destroy(planner);
}

TEST_CASE("plan entries and executions with bad input write nothing and say why", "[bad-input][planner]") {
    BoxScene f;
    antumbra_planner* planner = nullptr;
    REQUIRE(create_planner(f.lib.get(), nullptr, &planner) == ANTUMBRA_OK);
    const antumbra_frame_desc frame = f.gbuffer.frame(f.camera);
    antumbra_scene* scene = f.registered->get();
    const uint32_t outputs[2] = {f.gbuffer.visibility(), f.gbuffer.visibility()};
    {
        HostWatch watch(f);
        CHECK(antumbra_plan_execute(planner, scene, &frame, outputs, 0) == ANTUMBRA_ERROR_INVALID_STATE);
        CHECK(last_error(f.lib.get()) == "antumbra_plan_execute: nothing planned yet (call antumbra_plan first)");
        CHECK(watch.changes().empty());
    }
    const antumbra_plan_policy policy = exact_policy();
    const antumbra_light first = f.registered->lights()[0];
    REQUIRE(antumbra_plan(planner, scene, &first, 1, &frame, &policy) == ANTUMBRA_OK);
    REQUIRE(antumbra_plan_entry_count(planner) == 1);
    antumbra_plan_entry entry{};
    entry.struct_size = sizeof entry;
    CHECK(antumbra_plan_get_entry(planner, 1, &entry) == ANTUMBRA_ERROR_OUT_OF_RANGE);
    CHECK(last_error(f.lib.get()) == "antumbra_plan_get_entry: index 1 is beyond the plan's 1 entries");
    entry.struct_size = 8;
    CHECK(antumbra_plan_get_entry(planner, 0, &entry) == ANTUMBRA_ERROR_STRUCT_SIZE);
    CHECK(antumbra_plan_get_entry(planner, 0, nullptr) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(last_error(f.lib.get()) == "antumbra_plan_get_entry: out_entry is NULL");

    BoxScene other;  // another scene of another library: not the one planned
    struct Case {
        const char* what;
        antumbra_scene* scene;
        const uint32_t* outputs;
        uint32_t stats_flags;
        antumbra_status status;
        const char* message;
    };
    const Case cases[] = {
        {"NULL outputs", scene, nullptr, 0, ANTUMBRA_ERROR_INVALID_ARGUMENT,
         "antumbra_plan_execute: scene, frame and output_textures must not be NULL"},
        {"another scene", other.registered->get(), outputs, 0, ANTUMBRA_ERROR_INVALID_STATE,
         "antumbra_plan_execute: the scene is not the one the plan was made for"},
        {"unknown stats bits", scene, outputs, 1u << 9, ANTUMBRA_ERROR_INVALID_ARGUMENT,
         "antumbra_plan_execute: unknown bits in stats_flags"},
    };
    for (const Case& c : cases) {
        INFO(c.what);
        HostWatch watch(f);
        CHECK(antumbra_plan_execute(planner, c.scene, &frame, c.outputs, c.stats_flags) == c.status);
        CHECK(last_error(f.lib.get()) == c.message);
        CHECK(watch.changes().empty());
    }
    {  // an output that is not a texture: the technique's own validation, nothing written
        INFO("output 987654 is not a texture");
        HostWatch watch(f);
        const uint32_t bad[1] = {987654};
        CHECK(antumbra_plan_execute(planner, scene, &frame, bad, 0) == ANTUMBRA_ERROR_MISSING_TARGET);
        CHECK_THAT(last_error(f.lib.get()), Catch::Contains("987654"));
        CHECK(watch.changes().empty());
    }
    // The same plan with good input runs and writes the mask.
    HostWatch watch(f);
    CHECK(antumbra_plan_execute(planner, scene, &frame, outputs, 0) == ANTUMBRA_OK);
    CHECK(watch.changes() == std::vector<std::string>{"the output texture was written"});
    antumbra_planner_destroy(planner);
}
