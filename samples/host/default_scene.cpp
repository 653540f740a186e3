#include "host/default_scene.hpp"

#include "host/gltf_loader.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace antumbra::host {

std::string asset_dir() {
    if (const char* env = std::getenv("ANTUMBRA_ASSET_DIR"); env && *env) return env;
    std::error_code ec;
    if (std::filesystem::is_directory(ANTUMBRA_SOURCE_ASSET_DIR, ec)) return ANTUMBRA_SOURCE_ASSET_DIR;
    return ANTUMBRA_INSTALL_ASSET_DIR;
}

std::string asset_path(const std::string& relative) {
    const std::string p = asset_dir() + "/" + relative;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec))
        throw std::runtime_error("asset not found: '" + p + "' (set ANTUMBRA_ASSET_DIR to the models folder)");
    return p;
}

Scene default_scene() {
    Scene scene;
    scene.name = "default";
    const uint32_t plane = scene.add_mesh(make_plane(2.6, 8));
    scene.add_instance(plane, glm::dmat4(1.0), glm::vec3(0.75f, 0.74f, 0.7f), "ground");

    Scene cow;
    load_gltf(asset_path("spot/spot.glb"), cow);
    const uint32_t cow_mesh = scene.add_mesh(cow.meshes.at(0));
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), glm::dvec3(-0.9, 0.7368, 0.1));
    m = glm::rotate(m, 2.4, glm::dvec3(0, 1, 0));  // facing the front view
    scene.add_instance(cow_mesh, m, glm::vec3(0.85f, 0.55f, 0.45f), "spot");

    Scene torus;
    load_gltf(asset_path("simple/torus.glb"), torus);
    const uint32_t torus_mesh = scene.add_mesh(torus.meshes.at(0));
    glm::dmat4 t = glm::translate(glm::dmat4(1.0), glm::dvec3(1.25, 1.0, -0.3));
    t = glm::rotate(t, 1.0, glm::dvec3(0.3, 0, 1));
    t = glm::scale(t, glm::dvec3(0.7));
    scene.add_instance(torus_mesh, t, glm::vec3(0.45f, 0.6f, 0.85f), "torus");

    scene.lights.push_back(directional_light_for(scene.bounds()));
    return scene;
}

}  // namespace antumbra::host
