// frame_growth_host PLUGIN_DIR OUT_FILE: renders every plugin of PLUGIN_DIR for every
// light type it declares on a small scene, and writes the masks to OUT_FILE.
//
// It is built twice: against the public headers, and (ANTUMBRA_SIMULATED_FUTURE) against
// a copy of antumbra.h whose antumbra_frame_desc has grown by fields a future library
// version might add, linked to a library built from the same sources against that copy.
// The plugins are the same files in both runs, unchanged; frame_growth.cmake compares the
// two outputs byte for byte. That is the promise of interface 2: a host struct may grow
// without a compiled plugin reading a different layout (plugins see antumbra_plugin_frame).
#include "host/antumbra_bridge.hpp"
#include "host/camera.hpp"
#include "host/egl_context.hpp"
#include "host/gbuffer.hpp"
#include "host/image_io.hpp"
#include "host/scene.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>

using namespace antumbra::host;

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: frame_growth_host PLUGIN_DIR OUT_FILE\n");
        return 2;
    }
    try {
        EglContext egl(true);
        Library lib(0, ANTUMBRA_LOG_ERROR);
        lib.scan_plugins(argv[1]);
        Scene scene;
        scene.name = "box on a plane";
        scene.add_instance(scene.add_mesh(make_plane(3.0)), glm::dmat4(1.0), glm::vec3(1.0f));
        scene.add_instance(scene.add_mesh(make_box(glm::dvec3(0.5))),
                           glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, 0.6, 0.0)), glm::vec3(1.0f));
        scene.lights.push_back(directional_light_for(scene.bounds()));
        scene.lights.push_back(spot_light_for(scene.bounds()));
        scene.lights.push_back(point_light_for(scene.bounds()));
        RegisteredScene registered(lib.get(), scene);
        const int size = 48;
        GBuffer gbuffer(egl.gl(), size, size);
        const Camera camera = orbit_camera(scene.bounds(), 0.6, 0.5, size, size);
        SceneRenderer renderer(egl.gl(), scene);
        renderer.draw_gbuffer(gbuffer, camera);

        antumbra_frame_desc frame = gbuffer.frame(camera);
#ifdef ANTUMBRA_SIMULATED_FUTURE
        // What a future host would fill in; this library knows the size and ignores them.
        frame.future_exposure = 2.5;
        for (uint32_t& f : frame.future_flags) f = 0xA5A5A5A5u;
#endif
        std::ofstream out(argv[2], std::ios::binary);
        std::cout << "sizeof(antumbra_frame_desc) = " << sizeof(antumbra_frame_desc) << "\n";
        int rendered = 0;
        for (antumbra_plugin* plugin : lib.plugins()) {
            antumbra_technique_info info{};
            info.struct_size = sizeof info;
            check(antumbra_plugin_get_info(plugin, &info), lib.get(), "info");
            antumbra_technique* technique = nullptr;
            check(antumbra_technique_create(lib.get(), plugin, &technique), lib.get(), info.name);
            for (size_t i = 0; i < scene.lights.size(); ++i) {
                if (!(info.light_types & ANTUMBRA_LIGHT_BIT(scene.lights[i].type))) continue;
                antumbra_stats stats{};
                stats.struct_size = sizeof stats;
                check(antumbra_technique_render(technique, registered.get(), registered.lights()[i], &frame, &stats),
                      lib.get(), std::string("render ") + info.name);
                const std::vector<float> mask = read_red_float(egl.gl(), gbuffer.visibility(), size, size);
                out << info.name << " " << light_type_name(scene.lights[i].type) << " passes " << stats.pass_count
                    << " draws " << stats.draw_calls << "\n";
                out.write(reinterpret_cast<const char*>(mask.data()), std::streamsize(mask.size() * sizeof(float)));
                std::cout << info.name << " " << light_type_name(scene.lights[i].type) << "\n";
                ++rendered;
            }
            antumbra_technique_destroy(technique);
        }
        std::cout << rendered << " masks\n";
        return rendered > 0 ? 0 : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "frame_growth_host: %s\n", e.what());
        return 1;
    }
}
