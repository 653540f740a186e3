#include "scenes.hpp"

#include "host/default_scene.hpp"
#include "host/gltf_loader.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace shadowtest {

using namespace antumbra::host;

namespace {
// Adds the first mesh of an asset, returning its index.
uint32_t add_asset(Scene& scene, const std::string& asset) {
    Scene file;
    load_gltf(asset_path(asset), file);
    return scene.add_mesh(file.meshes.at(0));
}

}  // namespace

Scene model_on_ground(const std::string& asset, const std::string& name) {
    Scene s;
    load_gltf(asset_path(asset), s);
    s.name = name;
    stand_on_ground(s);
    const Bounds all = s.bounds();
    s.lights = {directional_light_for(all), spot_light_for(all)};
    return s;
}

Scene cornell_box_with_model() {
    Scene s;
    s.name = "cornell_box";
    const uint32_t box = add_asset(s, "cornell_box/cornell_box.glb");
    s.add_instance(box, glm::dmat4(1.0), glm::vec3(0.8f), "cornell_box");
    const uint32_t cow = add_asset(s, "spot/spot.glb");
    // Spot is 1.7 tall with its feet at -0.737: scaled to 160 units, standing on the floor
    // in the box's open middle.
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), glm::dvec3(290.0, 0.737 * 95.0, 200.0));
    m = glm::rotate(m, 2.2, glm::dvec3(0, 1, 0));
    m = glm::scale(m, glm::dvec3(95.0));
    s.add_instance(cow, m, glm::vec3(0.85f, 0.55f, 0.45f), "spot");
    antumbra_light_desc l{};
    l.struct_size = sizeof l;
    l.type = ANTUMBRA_LIGHT_POINT;
    l.position[0] = 300.0;
    l.position[1] = 470.0;
    l.position[2] = 260.0;
    s.lights.push_back(l);
    return s;
}

Scene scattered_models() {
    Scene s;
    s.name = "scattered";
    const uint32_t plane = s.add_mesh(make_plane(6.0, 8));
    s.add_instance(plane, glm::dmat4(1.0), glm::vec3(0.75f), "ground");
    const uint32_t cow = add_asset(s, "spot/spot.glb");
    const uint32_t torus = add_asset(s, "simple/torus.glb");
    const uint32_t teapot = add_asset(s, "simple/teapot.glb");
    const uint32_t sphere = s.add_mesh(make_uv_sphere(0.5, 24, 48));
    auto place = [&](uint32_t mesh, const glm::dvec3& at, double angle, double scale, const char* name) {
        glm::dmat4 m = glm::translate(glm::dmat4(1.0), at);
        m = glm::rotate(m, angle, glm::dvec3(0, 1, 0));
        s.add_instance(mesh, glm::scale(m, glm::dvec3(scale)), glm::vec3(0.7f), name);
    };
    place(cow, {2.0, 0.737, 0.5}, 0.4, 1.0, "spot");
    place(cow, {-1.6, 0.737, -1.9}, 2.5, 1.0, "spot 2");
    place(torus, {-2.2, 0.8, 1.6}, 0.3, 0.8, "torus");
    place(teapot, {0.3, 0.0, -2.6}, 1.2, 0.35, "teapot");
    place(sphere, {1.1, 1.4, -1.2}, 0.0, 1.0, "sphere");
    place(sphere, {-0.6, 0.5, 2.3}, 0.0, 1.0, "sphere 2");
    antumbra_light_desc l{};
    l.struct_size = sizeof l;
    l.type = ANTUMBRA_LIGHT_POINT;
    l.position[0] = 0.1;
    l.position[1] = 1.2;
    l.position[2] = 0.2;
    s.lights.push_back(l);
    return s;
}

}  // namespace shadowtest
