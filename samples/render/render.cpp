// antumbra-render: renders a scene with each technique found and writes, per technique,
// the visibility mask and the shaded image as PNGs. The smallest complete host program.
//
//   antumbra-render [--scene FILE.glb] [--technique NAME]... [--light TYPE]
//                   [--resolution WxH] [--out DIR]
#include "host/antumbra_bridge.hpp"
#include "host/camera.hpp"
#include "host/default_scene.hpp"
#include "host/egl_context.hpp"
#include "host/gbuffer.hpp"
#include "host/gltf_loader.hpp"
#include "host/image_io.hpp"
#include "host/shading.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

using namespace antumbra::host;

int main(int argc, char** argv) {
    std::string scene_file, out_dir = "out/render", light_name;
    std::vector<std::string> techniques;
    int width = 640, height = 480;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "%s needs a value\n", a.c_str());
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--scene") scene_file = next();
        else if (a == "--technique") techniques.push_back(next());
        else if (a == "--light") light_name = next();
        else if (a == "--out") out_dir = next();
        else if (a == "--resolution") {
            if (std::sscanf(next().c_str(), "%dx%d", &width, &height) != 2 || width <= 0 || height <= 0) {
                std::fprintf(stderr, "--resolution takes WxH, e.g. 640x480\n");
                return 2;
            }
        } else {
            std::fprintf(stderr, "usage: antumbra-render [--scene FILE.glb] [--technique NAME]... "
                                 "[--light directional|spot|point|rect|disc|sphere] [--resolution WxH] [--out DIR]\n");
            return a == "--help" ? 0 : 2;
        }
    }
    try {
        EglContext egl;
        const GladGLContext& gl = egl.gl();
        Scene scene;
        if (scene_file.empty()) scene = default_scene();
        else load_gltf(scene_file, scene);
        if (scene.triangle_count() == 0)
            throw std::runtime_error("scene '" + scene_file + "' has no triangles to render");
        const Bounds bounds = scene.bounds();
        if (!light_name.empty()) {
            const antumbra_light_type t = light_type_from_name(light_name);
            if (t == ANTUMBRA_LIGHT_NONE) throw std::runtime_error("unknown light type '" + light_name + "'");
            scene.lights.clear();
            scene.lights.push_back(t == ANTUMBRA_LIGHT_DIRECTIONAL ? directional_light_for(bounds)
                                   : t == ANTUMBRA_LIGHT_POINT     ? point_light_for(bounds)
                                   : t == ANTUMBRA_LIGHT_SPOT      ? spot_light_for(bounds)
                                                                   : area_light_for(bounds, t));
        }
        if (scene.lights.empty()) scene.lights.push_back(directional_light_for(bounds));

        Library lib;
        lib.scan_plugins();
        lib.require_plugins(techniques);
        RegisteredScene registered(lib.get(), scene);
        SceneRenderer renderer(gl, scene);
        GBuffer gbuffer(gl, width, height);
        Shader shader(gl);
        const Camera camera = standard_views(bounds, width, height).front();
        renderer.draw_gbuffer(gbuffer, camera);
        std::filesystem::create_directories(out_dir);

        std::printf("renderer: %s\nscene: %s, %zu triangles, light %s\n", egl.renderer().c_str(), scene.name.c_str(),
                    scene.triangle_count(), light_type_name(scene.lights[0].type));
        for (antumbra_plugin* p : lib.plugins()) {
            antumbra_technique_info info{};
            info.struct_size = sizeof info;
            check(antumbra_plugin_get_info(p, &info), lib.get(), "antumbra_plugin_get_info");
            if (!techniques.empty() && std::find(techniques.begin(), techniques.end(), info.name) == techniques.end())
                continue;
            const bool ao = info.output == ANTUMBRA_OUTPUT_AMBIENT_OCCLUSION;
            if (!ao && !(info.light_types & ANTUMBRA_LIGHT_BIT(scene.lights[0].type))) {
                std::printf("  %-12s skipped: does not handle %s lights\n", info.name, light_type_name(scene.lights[0].type));
                continue;
            }
            antumbra_technique* tech = nullptr;
            check(antumbra_technique_create(lib.get(), p, &tech), lib.get(), "antumbra_technique_create");
            antumbra_frame_desc frame = gbuffer.frame(camera);
            const antumbra_light light = ao ? antumbra_light{0} : registered.lights()[0];
            const antumbra_status st = antumbra_technique_render(tech, registered.get(), light, &frame, nullptr);
            if (st != ANTUMBRA_OK) {
                std::printf("  %-12s failed: %s: %s\n", info.name, antumbra_status_name(st), antumbra_get_error_message(lib.get()));
                antumbra_technique_destroy(tech);
                continue;
            }
            shader.shade(gbuffer, camera, scene.lights[0], ao ? 0 : gbuffer.visibility(), ao ? gbuffer.visibility() : 0);
            const std::string base = out_dir + "/" + info.name;
            write_png_gray(base + "_mask.png", width, height, read_red_float(gl, gbuffer.visibility(), width, height));
            write_png(base + ".png", width, height, 4, read_rgba8(gl, gbuffer.color(), width, height).data());
            std::printf("  %-12s wrote %s.png and %s_mask.png\n", info.name, base.c_str(), base.c_str());
            antumbra_technique_destroy(tech);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "antumbra-render: %s\n", e.what());
        return 1;
    }
    return 0;
}
