// The ABI tests' one fixture: a test plugin loaded and one technique made from it, a scene
// of one box under a directional light (lights()[0]) and a point light (lights()[1]), and a
// 16 x 16 G-buffer with a camera on it. Tests derive from it for what only they need.
#pragma once

#include "gl_fixture.hpp"
#include "host/antumbra_bridge.hpp"
#include "host/gbuffer.hpp"
#include "host/image_io.hpp"

#include <catch2/catch.hpp>

#include <memory>
#include <string>

struct OneBoxFixture {
    // `plugin_path` is a plugin file (e.g. test_plugin_dir() + "/probe.so").
    explicit OneBoxFixture(const std::string& plugin_path) {
        using namespace antumbra::host;
        check(antumbra_plugin_load(lib.get(), plugin_path.c_str(), &plugin), lib.get(), "load " + plugin_path);
        check(antumbra_technique_create(lib.get(), plugin, &tech), lib.get(), "create from " + plugin_path);
        scene.name = "one box";
        scene.add_instance(scene.add_mesh(make_box(glm::dvec3(0.5))), glm::dmat4(1.0), glm::vec3(1.0f));
        scene.lights.push_back(directional_light_for(scene.bounds()));
        scene.lights.push_back(point_light_for(scene.bounds()));
        registered = std::make_unique<RegisteredScene>(lib.get(), scene);
        camera = orbit_camera(scene.bounds(), 0.3, 0.3, gbuffer.width(), gbuffer.height());
    }
    ~OneBoxFixture() { antumbra_technique_destroy(tech); }
    OneBoxFixture(const OneBoxFixture&) = delete;
    OneBoxFixture& operator=(const OneBoxFixture&) = delete;

    uint32_t id(const char* name) const {
        uint32_t i = 0;
        REQUIRE(antumbra_plugin_find_param(plugin, name, &i) == ANTUMBRA_OK);
        return i;
    }
    // Renders `light` into the G-buffer's output.
    antumbra_status render(antumbra_light light, antumbra_stats* stats = nullptr) {
        antumbra_frame_desc f = gbuffer.frame(camera);
        return antumbra_technique_render(tech, registered->get(), light, &f, stats);
    }

    antumbra::host::EglContext& egl = test_gl();
    antumbra::host::Library lib{0, antumbra::host::kLogSilent};
    antumbra_plugin* plugin = nullptr;
    antumbra_technique* tech = nullptr;
    antumbra::host::Scene scene;
    std::unique_ptr<antumbra::host::RegisteredScene> registered;
    antumbra::host::GBuffer gbuffer{egl.gl(), 16, 16};
    antumbra::host::Camera camera;  // on the box (made once the box is in the scene)
};
