// What the reliability tests share: the one GL context of the test binary, a library with
// the build's plugins, a scene of one box on a plane, and a small G-buffer of it.
#pragma once

#include "gl_fixture.hpp"
#include "host/antumbra_bridge.hpp"
#include "host/gbuffer.hpp"
#include "host/image_io.hpp"
#include "host/scene.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <unistd.h>

#include <memory>
#include <string>

namespace reliability {

using namespace antumbra::host;

inline std::string last_error(const antumbra_context* ctx) { return antumbra_get_error_message(ctx); }

struct BoxScene {
    BoxScene() {
        scene.name = "box on a plane";
        scene.add_instance(scene.add_mesh(make_box(glm::dvec3(0.5))), glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0.5, 0)),
                           glm::vec3(1.0f));
        scene.add_instance(scene.add_mesh(make_plane(3.0, 1)), glm::dmat4(1.0), glm::vec3(1.0f));
        scene.lights.push_back(directional_light_for(scene.bounds()));
        scene.lights.push_back(point_light_for(scene.bounds()));
        lib.scan_plugins(build_plugin_dir().c_str());
        registered = std::make_unique<RegisteredScene>(lib.get(), scene);
        camera = orbit_camera(scene.bounds(), 0.6, 0.5, kSize, kSize);
        renderer = std::make_unique<SceneRenderer>(egl.gl(), scene);
        renderer->draw_gbuffer(gbuffer, camera);
    }
    antumbra_technique* make(const char* name) {
        antumbra_technique* t = nullptr;
        check(antumbra_technique_create(lib.get(), lib.plugin(name), &t), lib.get(), name);
        return t;
    }
    std::vector<float> mask() const { return read_red_float(egl.gl(), gbuffer.visibility(), kSize, kSize); }

    static constexpr int kSize = 64;
    EglContext& egl = test_gl();
    Library lib{0, kLogSilent};
    Scene scene;
    std::unique_ptr<RegisteredScene> registered;
    std::unique_ptr<SceneRenderer> renderer;
    GBuffer gbuffer{egl.gl(), kSize, kSize};
    Camera camera;  // set once the scene exists
};

}  // namespace reliability
