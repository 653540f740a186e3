#include "scenes.hpp"

#include "host/default_scene.hpp"
#include "host/gltf_loader.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>

using namespace antumbra::host;

namespace volumes_test {

Scene blocks_scene() {
    Scene s;
    s.name = "blocks";
    const uint32_t ground = s.add_mesh(make_plane(3.0, 4));
    s.add_instance(ground, glm::dmat4(1.0), glm::vec3(0.8f), "ground");
    const uint32_t box = s.add_mesh(make_box(glm::dvec3(0.4, 0.5, 0.3)));
    s.add_instance(box, glm::translate(glm::dmat4(1.0), glm::dvec3(-0.7, 0.5, 0.1)), glm::vec3(0.7f), "box");
    const uint32_t sphere = s.add_mesh(make_uv_sphere(0.4, 12, 24));
    s.add_instance(sphere, glm::translate(glm::dmat4(1.0), glm::dvec3(0.6, 1.1, -0.2)), glm::vec3(0.7f), "sphere");
    s.lights.push_back(point_light({0.4, 3.2, 0.9}));
    return s;
}

Scene model_on_ground(const std::string& relative, antumbra_light_type light) {
    Scene model;
    load_gltf(asset_path(relative), model);
    const Bounds b = model.bounds();
    const double scale = 1.0 / std::max(b.radius(), 1e-6);
    // Centred over the origin, standing on y = 0.
    const glm::dvec3 c = b.center();
    glm::dmat4 place = glm::scale(glm::dmat4(1.0), glm::dvec3(scale));
    place = glm::translate(place, glm::dvec3(-c.x, -b.min.y, -c.z));

    Scene s;
    s.name = relative;
    const uint32_t ground = s.add_mesh(make_plane(2.5, 4));
    s.add_instance(ground, glm::dmat4(1.0), glm::vec3(0.8f), "ground");
    for (const Mesh& m : model.meshes) s.add_mesh(m);
    for (const Instance& inst : model.instances)
        s.add_instance(inst.mesh + 1, place * inst.model, inst.color, inst.name, inst.flags);
    // Lights from the side, low enough for long shadows across the ground and the model.
    s.lights.push_back(light == ANTUMBRA_LIGHT_DIRECTIONAL ? directional_light({0.75, -0.6, -0.3})
                       : light == ANTUMBRA_LIGHT_SPOT      ? spot_light({-1.7, 1.7, 0.6}, {0.4, 0.0, -0.2}, 0.75)
                                                           : point_light({-1.6, 1.5, 0.7}));
    return s;
}

Mesh box_with_degenerate_triangles(const glm::dvec3& h) {
    Mesh m = make_box(h);
    m.name = "box with degenerate triangles";
    const uint32_t n = uint32_t(m.positions.size() / 3);
    // A vertex exactly halfway along the first face's first edge (exact in float for these
    // extents), making a collinear triple with that edge's ends.
    for (int k = 0; k < 3; ++k) m.positions.push_back(0.5f * (m.positions[size_t(k)] + m.positions[3 + size_t(k)]));
    for (int k = 0; k < 3; ++k) m.normals.push_back(m.normals[size_t(k)]);
    m.indices.insert(m.indices.end(), {0u, 0u, 1u, 0u, n, 1u, 2u, 5u, 2u});
    return m;
}

Mesh box_with_one_face_flipped(const glm::dvec3& h) {
    Mesh m = make_box(h);
    m.name = "box with one face flipped";
    std::swap(m.indices[1], m.indices[2]);
    std::swap(m.indices[4], m.indices[5]);
    return m;
}

Mesh three_fins(double size) {
    Mesh m;
    m.name = "three fins";
    // The shared edge runs along y; each fin is a quad (two triangles) leaving it.
    const float s = float(size);
    auto vertex = [&](float x, float y, float z) {
        m.positions.insert(m.positions.end(), {x, y, z});
        m.normals.insert(m.normals.end(), {0.0f, 0.0f, 1.0f});
        return uint32_t(m.positions.size() / 3 - 1);
    };
    const uint32_t bottom = vertex(0, 0, 0), top = vertex(0, s, 0);
    const float dirs[3][2] = {{1.0f, 0.0f}, {-0.5f, 0.866f}, {-0.5f, -0.866f}};
    for (const auto& d : dirs) {
        const uint32_t b = vertex(d[0] * s, 0, d[1] * s), t = vertex(d[0] * s, s, d[1] * s);
        m.indices.insert(m.indices.end(), {bottom, b, t, bottom, t, top});
    }
    return m;
}

std::vector<NamedScene> exactness_models() {
    std::vector<NamedScene> out;
    out.push_back({"default scene", default_scene()});
    out.push_back({"spot", model_on_ground("spot/spot.glb", ANTUMBRA_LIGHT_SPOT)});
    out.push_back({"bunny", model_on_ground("bunny_closed_144k/bunny_closed_144k.glb", ANTUMBRA_LIGHT_POINT)});
    out.push_back({"cube_no_bottom", model_on_ground("simple/cube_no_bottom.glb", ANTUMBRA_LIGHT_POINT)});
    out.push_back({"teapot", model_on_ground("simple/teapot.glb", ANTUMBRA_LIGHT_DIRECTIONAL)});
    out.push_back({"plane_holes", model_on_ground("plane_holes/plane_holes.glb", ANTUMBRA_LIGHT_SPOT)});
    out.push_back({"suzanne", model_on_ground("simple/suzanne.glb", ANTUMBRA_LIGHT_DIRECTIONAL)});
    return out;
}

Camera framing_camera(const Scene& scene, int width, int height) {
    Bounds framed;
    for (size_t i = 1; i < scene.instances.size(); ++i) {
        const auto& inst = scene.instances[i];
        const auto& mesh = scene.meshes[inst.mesh];
        for (size_t v = 0; v + 2 < mesh.positions.size(); v += 3)
            framed.add(glm::dvec3(inst.model * glm::dvec4(mesh.positions[v], mesh.positions[v + 1], mesh.positions[v + 2], 1.0)));
    }
    return orbit_camera(framed, 0.5, 0.55, width, height, 1.4);
}

Camera front_view(const Scene& scene, int width, int height) {
    return standard_views(scene.bounds(), width, height).front();
}

}  // namespace volumes_test
