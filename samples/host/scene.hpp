// The host's own scene: what a glTF file or a procedural generator gives, before it is
// registered with antumbra (antumbra_bridge.hpp) or handed to the reference tracer.
#pragma once

#include <antumbra/antumbra.h>

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace antumbra::host {

struct Mesh {
    std::string name;
    std::vector<float> positions;  // xyz
    std::vector<float> normals;    // xyz per vertex, unit length
    std::vector<uint32_t> indices; // triangle list
    std::vector<float> uvs;        // TEXCOORD_0 per vertex (glTF), or empty
    size_t triangle_count() const { return indices.size() / 3; }
};

struct Instance {
    std::string name;
    uint32_t mesh = 0;
    glm::dmat4 model{1.0};
    uint32_t flags = 0;                 // ANTUMBRA_INSTANCE_*
    glm::vec3 color{0.8f, 0.8f, 0.8f};  // diffuse albedo for the host's shading
    int material = -1;                  // index into Scene::materials (glTF), -1 = none
};

// An RGBA8 image of a glTF material, rows top first as glTF stores them.
struct TextureImage {
    std::string name;
    int width = 0;
    int height = 0;
    std::vector<unsigned char> rgba;
};

// A glTF metallic-roughness material (what the viewer shades with; the headless host
// shades with Instance::color).
struct Material {
    std::string name;
    glm::vec4 base_color{1.0f};     // baseColorFactor, linear
    int base_color_texture = -1;    // index into Scene::textures, -1 = none (sampled with TEXCOORD_0)
    float metallic = 1.0f;          // metallicFactor
    float roughness = 1.0f;         // roughnessFactor
};

struct Bounds {
    glm::dvec3 min{0.0}, max{-1.0};
    bool empty() const { return min.x > max.x; }
    glm::dvec3 center() const { return (min + max) * 0.5; }
    double radius() const { return empty() ? 0.0 : glm::length(max - min) * 0.5; }
    void add(const glm::dvec3& p);
};

struct Scene {
    std::string name;
    std::vector<Mesh> meshes;
    std::vector<Instance> instances;
    std::vector<antumbra_light_desc> lights;  // from KHR_lights_punctual, or placed by the caller
    // glTF KHR_lights_punctual colour (linear) and intensity (candela or lux) of lights[i],
    // index for index; shorter than `lights` when the caller placed lights of its own.
    struct LightEmission {
        glm::vec3 color{1.0f};
        double intensity = 1.0;
    };
    std::vector<LightEmission> light_emission;
    std::vector<Material> materials;          // glTF materials, if any
    std::vector<TextureImage> textures;       // their base colour images

    Bounds bounds() const;
    size_t triangle_count() const;
    uint32_t add_mesh(Mesh mesh);
    void add_instance(uint32_t mesh, const glm::dmat4& model, glm::vec3 color, std::string name = {},
                      uint32_t flags = 0);
    // Moves every instance and light by `offset` (the large-coordinate hard case).
    void translate(const glm::dvec3& offset);
};

// Moves the scene (instances and lights) to rest on y = 0 centred over the origin and adds
// a ground plane under it, 3 times its diagonal wide: a receiver for the shadows of a model
// loaded on its own.
void stand_on_ground(Scene& scene);

// Smooth, area-weighted vertex normals, with vertices at the same position sharing a
// normal so split seams do not show as creases.
void compute_normals(Mesh& mesh);

// Procedural meshes (all closed except the plane), with normals.
Mesh make_plane(double half_size, int subdivisions = 1);  // y = 0, facing +y
Mesh make_box(const glm::dvec3& half_extent);
Mesh make_uv_sphere(double radius, int rings, int segments);
// A sphere of about `triangles` triangles (the --scaling benchmark's workload).
Mesh make_sphere_with_triangles(double radius, size_t triangles);

// Lights placed from the scene's bounds so that shadows fall inside the view.
antumbra_light_desc directional_light_for(const Bounds& b);
antumbra_light_desc point_light_for(const Bounds& b);
antumbra_light_desc spot_light_for(const Bounds& b);
antumbra_light_desc area_light_for(const Bounds& b, antumbra_light_type type);

// "directional", "spot", "point", "rect", "disc", "sphere" (or "area" = rect) -> type;
// ANTUMBRA_LIGHT_NONE when unknown.
antumbra_light_type light_type_from_name(const std::string& name);
const char* light_type_name(antumbra_light_type type);

}  // namespace antumbra::host
