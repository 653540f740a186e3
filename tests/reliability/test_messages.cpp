// Messages that say what was wrong (issue 17), each asserted word for word.
#include <catch2/catch.hpp>

#include "fixture.hpp"

#include <filesystem>

using namespace reliability;
namespace fs = std::filesystem;

TEST_CASE("a NULL first argument leaves its own message, not the previous one", "[messages]") {
    test_gl();
    Library lib{0, kLogSilent};
    antumbra_context_desc bad{};
    antumbra_context* ctx = nullptr;
    REQUIRE(antumbra_context_create(&bad, &ctx) == ANTUMBRA_ERROR_STRUCT_SIZE);  // an unrelated earlier failure
    antumbra_mesh_desc d{};
    d.struct_size = sizeof d;
    antumbra_mesh m{};
    CHECK(antumbra_mesh_create(nullptr, &d, &m) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(last_error(nullptr) == "antumbra_mesh_create: scene is NULL");
    CHECK(antumbra_plugin_scan(nullptr, nullptr, nullptr) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(last_error(nullptr) == "antumbra_plugin_scan: context is NULL");
    CHECK(antumbra_technique_render(nullptr, nullptr, antumbra_light{0}, nullptr, nullptr) ==
          ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(last_error(nullptr) == "antumbra_technique_render: technique is NULL");
    double v = 0;
    CHECK(antumbra_technique_get_param(nullptr, 1, &v) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(last_error(nullptr) == "antumbra_technique_get_param: technique is NULL");
}

TEST_CASE("a render with a scene of another context tells both contexts", "[messages]") {
    BoxScene f;
    Library other{0, kLogSilent};
    antumbra_scene* foreign = nullptr;
    REQUIRE(antumbra_scene_create(other.get(), &foreign) == ANTUMBRA_OK);
    antumbra_technique* t = f.make("none");
    antumbra_frame_desc frame = f.gbuffer.frame(f.camera);
    CHECK(antumbra_technique_render(t, foreign, f.registered->lights()[0], &frame, nullptr) ==
          ANTUMBRA_ERROR_INVALID_STATE);
    const std::string expected =
        "antumbra_technique_render: the scene belongs to another antumbra context than the technique";
    CHECK(last_error(f.lib.get()) == expected);
    CHECK(last_error(other.get()) == expected);
    antumbra_technique_destroy(t);
    antumbra_scene_destroy(foreign);
}

TEST_CASE("a light type a technique does not handle is named, with the ones it does", "[messages]") {
    BoxScene f;
    antumbra_technique* t = f.make("shadowmap");
    antumbra_frame_desc frame = f.gbuffer.frame(f.camera);
    CHECK(antumbra_technique_render(t, f.registered->get(), f.registered->lights()[1], &frame, nullptr) ==
          ANTUMBRA_ERROR_UNSUPPORTED);
    CHECK(last_error(f.lib.get()) == "antumbra_technique_render: technique 'shadowmap' does not handle light type "
                                     "'point' (it handles: directional, spot)");
    antumbra_light_desc none = f.scene.lights[0];
    none.type = ANTUMBRA_LIGHT_NONE;
    antumbra_light l{};
    CHECK(antumbra_light_create(f.registered->get(), &none, &l) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(last_error(f.lib.get()) == "antumbra_light_create: type 0 (ANTUMBRA_LIGHT_NONE) is not a light");
    none.type = 42;
    CHECK(antumbra_light_create(f.registered->get(), &none, &l) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(last_error(f.lib.get()) == "antumbra_light_create: type 42 is not an ANTUMBRA_LIGHT_* type");
    antumbra_technique_destroy(t);
}

TEST_CASE("plugin paths that cannot be used say why", "[messages]") {
    test_gl();
    Library lib{0, kLogSilent};
    const fs::path dir = fs::temp_directory_path() / ("antumbra-reliability-links-" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::create_symlink(dir / "b.so", dir / "a.so");
    fs::create_symlink(dir / "a.so", dir / "b.so");
    const std::string loop = (dir / "a.so").string();
    antumbra_plugin* p = nullptr;
    CHECK(antumbra_plugin_load(lib.get(), loop.c_str(), &p) == ANTUMBRA_ERROR_NOT_FOUND);
    CHECK(last_error(lib.get()) ==
          "antumbra_plugin_load: cannot reach plugin file '" + loop + "': Too many levels of symbolic links");
    const std::string missing = (dir / "missing.so").string();
    CHECK(antumbra_plugin_load(lib.get(), missing.c_str(), &p) == ANTUMBRA_ERROR_NOT_FOUND);
    CHECK(last_error(lib.get()) == "antumbra_plugin_load: no plugin file at '" + missing + "'");
    CHECK(antumbra_plugin_load(lib.get(), dir.c_str(), &p) == ANTUMBRA_ERROR_NOT_FOUND);
    CHECK(last_error(lib.get()) == "antumbra_plugin_load: '" + dir.string() + "' is not a regular file");

    setenv("ANTUMBRA_PLUGIN_PATH", ":::", 1);
    CHECK(antumbra_plugin_scan(lib.get(), nullptr, nullptr) == ANTUMBRA_ERROR_NOT_FOUND);
    CHECK(last_error(lib.get()) == "antumbra_plugin_scan: ANTUMBRA_PLUGIN_PATH (':::') names no folder");
    unsetenv("ANTUMBRA_PLUGIN_PATH");
    fs::remove_all(dir);
}

// Issue 17: a counting technique granted fewer stencil bits than the casters may stack
// returned a silently wrong mask. The header documents a warning; this is it, once per
// grant and scene, and none when the grant is enough.
TEST_CASE("too few stencil bits for a counting technique are warned about, with the grant that is enough",
          "[messages]") {
    BoxScene f;
    antumbra_technique* volumes = f.make("volumes");
    const antumbra_light light = f.registered->lights()[1];  // the point light
    auto warnings = [&] {
        std::vector<std::string> found;
        for (const std::string& m : f.lib.log())
            if (m.find("too few for this scene") != std::string::npos) found.push_back(m);
        return found;
    };
    auto render = [&](uint32_t stencil_mask) {
        antumbra_frame_desc frame = f.gbuffer.frame(f.camera, stencil_mask);
        REQUIRE(antumbra_technique_render(volumes, f.registered->get(), light, &frame, nullptr) == ANTUMBRA_OK);
    };
    f.lib.clear_log();
    render(0xFF);
    CHECK(warnings().empty());
    render(0x01);
    render(0x01);  // the same grant and scene: not repeated every frame
    const std::vector<std::string> one_bit = warnings();
    REQUIRE(one_bit.size() == 1);
    // The box is closed with the light outside (one light-facing crossing), the plane open
    // (one more): a count of 2 wraps to 0 in one bit.
    CHECK(one_bit[0] ==
          "antumbra_technique_render: technique 'volumes' counts in 1 stencil bit (frame->stencil_mask 0x1), too "
          "few for this scene: its casters may stack 2 deep along a light ray, and a count that reaches 2 reads as "
          "lit; grant at least 2 bits (0x3)");
    render(0x03);
    CHECK(warnings().size() == 1);  // two bits are enough: nothing more
    antumbra_technique_destroy(volumes);
}
