#include "host/gltf_loader.hpp"

#include <tiny_gltf.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <cstring>
#include <map>
#include <stdexcept>

namespace antumbra::host {

namespace {

// Reads accessor `index` as `components` floats per element.
// glTF requires count >= 1; an empty accessor would make a mesh of no triangles that a
// consumer reading index_count 0 as "non-indexed" registers differently, so it is refused.
void require_elements(const tinygltf::Accessor& acc, int index) {
    if (acc.count == 0) throw std::runtime_error("accessor " + std::to_string(index) + " has count 0 (glTF needs >= 1)");
    if (acc.sparse.isSparse) throw std::runtime_error("accessor " + std::to_string(index) + " is sparse (not supported)");
}

// Where an accessor's elements start in its buffer, checked to lie inside its buffer view
// and buffer with arithmetic that cannot wrap (counts and offsets come from the file).
size_t checked_start(const tinygltf::Model& model, const tinygltf::Accessor& acc, int index, size_t stride,
                     size_t element_bytes) {
    const tinygltf::BufferView& view = model.bufferViews.at(size_t(acc.bufferView));
    const tinygltf::Buffer& buf = model.buffers.at(size_t(view.buffer));
    const size_t size = buf.data.size();
    const std::string what = "accessor " + std::to_string(index);
    if (view.byteOffset > size || view.byteLength > size - view.byteOffset)
        throw std::runtime_error(what + ": its buffer view runs past its buffer");
    const size_t end = view.byteOffset + view.byteLength;
    if (acc.byteOffset > view.byteLength) throw std::runtime_error(what + " starts past its buffer view");
    const size_t start = view.byteOffset + acc.byteOffset;
    if (element_bytes > end - start || (acc.count - 1) > (end - start - element_bytes) / stride)
        throw std::runtime_error(what + " runs past its buffer view");
    return start;
}

std::vector<float> read_floats(const tinygltf::Model& model, int index, int components) {
    const tinygltf::Accessor& acc = model.accessors.at(size_t(index));
    require_elements(acc, index);
    if (acc.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
        throw std::runtime_error("accessor " + std::to_string(index) + " is not float");
    if (tinygltf::GetNumComponentsInType(uint32_t(acc.type)) != components)
        throw std::runtime_error("accessor " + std::to_string(index) + " does not have " + std::to_string(components) +
                                 " components");
    const tinygltf::BufferView& view = model.bufferViews.at(size_t(acc.bufferView));
    const tinygltf::Buffer& buf = model.buffers.at(size_t(view.buffer));
    const size_t stride = view.byteStride ? view.byteStride : size_t(components) * 4;
    const size_t start = checked_start(model, acc, index, stride, size_t(components) * 4);
    std::vector<float> out(acc.count * size_t(components));
    for (size_t i = 0; i < acc.count; ++i)
        std::memcpy(&out[i * size_t(components)], &buf.data[start + i * stride], size_t(components) * 4);
    return out;
}

std::vector<uint32_t> read_indices(const tinygltf::Model& model, int index) {
    const tinygltf::Accessor& acc = model.accessors.at(size_t(index));
    require_elements(acc, index);
    if (acc.type != TINYGLTF_TYPE_SCALAR)
        throw std::runtime_error("index accessor " + std::to_string(index) + " is not SCALAR");
    const tinygltf::BufferView& view = model.bufferViews.at(size_t(acc.bufferView));
    const tinygltf::Buffer& buf = model.buffers.at(size_t(view.buffer));
    const size_t size = acc.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT     ? 4
                        : acc.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                        : acc.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE  ? 1
                                                                                      : 0;
    if (size == 0) throw std::runtime_error("index accessor " + std::to_string(index) + " has no unsigned integer type");
    const size_t stride = view.byteStride ? view.byteStride : size;
    const size_t start = checked_start(model, acc, index, stride, size);
    std::vector<uint32_t> out(acc.count);
    for (size_t i = 0; i < acc.count; ++i) {
        const unsigned char* p = &buf.data[start + i * stride];
        if (size == 4) std::memcpy(&out[i], p, 4);
        else if (size == 2) { uint16_t v; std::memcpy(&v, p, 2); out[i] = v; }
        else out[i] = *p;
    }
    return out;
}

glm::dmat4 node_matrix(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());
    glm::dmat4 m(1.0);
    if (node.translation.size() == 3)
        m = glm::translate(m, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
    if (node.rotation.size() == 4)
        m *= glm::mat4_cast(glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]));
    if (node.scale.size() == 3) m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
    return m;
}

struct Loader {
    const tinygltf::Model& model;
    Scene& scene;
    std::map<std::pair<int, int>, uint32_t> primitive_mesh;  // (mesh, primitive) -> host mesh
    std::map<int, int> material_index;                       // glTF material -> Scene::materials
    std::map<int, int> texture_index;                        // glTF image -> Scene::textures

    // The glTF image behind texture `index` as RGBA8 (tinygltf decoded it), or -1.
    int texture_for(int index) {
        if (index < 0 || size_t(index) >= model.textures.size()) return -1;
        const int source = model.textures[size_t(index)].source;
        if (source < 0 || size_t(source) >= model.images.size()) return -1;
        if (auto it = texture_index.find(source); it != texture_index.end()) return it->second;
        const tinygltf::Image& img = model.images[size_t(source)];
        int id = -1;
        if (img.width > 0 && img.height > 0 && img.bits == 8 && img.component >= 1 && img.component <= 4 &&
            img.image.size() >= size_t(img.width) * size_t(img.height) * size_t(img.component)) {
            TextureImage t;
            t.name = img.name.empty() ? img.uri : img.name;
            t.width = img.width;
            t.height = img.height;
            const size_t n = size_t(img.width) * size_t(img.height);
            t.rgba.resize(n * 4);
            for (size_t i = 0; i < n; ++i) {
                const unsigned char* p = &img.image[i * size_t(img.component)];
                const bool grey = img.component < 3;
                t.rgba[4 * i + 0] = p[0];
                t.rgba[4 * i + 1] = grey ? p[0] : p[1];
                t.rgba[4 * i + 2] = grey ? p[0] : p[2];
                t.rgba[4 * i + 3] = img.component == 4 ? p[3] : img.component == 2 ? p[1] : 255;
            }
            scene.textures.push_back(std::move(t));
            id = int(scene.textures.size() - 1);
        }
        texture_index[source] = id;
        return id;
    }

    int material_for(int index) {
        if (index < 0 || size_t(index) >= model.materials.size()) return -1;
        if (auto it = material_index.find(index); it != material_index.end()) return it->second;
        const tinygltf::Material& gm = model.materials[size_t(index)];
        const tinygltf::PbrMetallicRoughness& pbr = gm.pbrMetallicRoughness;
        Material m;
        m.name = gm.name;
        if (pbr.baseColorFactor.size() == 4)
            m.base_color = glm::vec4(float(pbr.baseColorFactor[0]), float(pbr.baseColorFactor[1]),
                                     float(pbr.baseColorFactor[2]), float(pbr.baseColorFactor[3]));
        m.base_color_texture = texture_for(pbr.baseColorTexture.index);
        m.metallic = float(pbr.metallicFactor);
        m.roughness = float(pbr.roughnessFactor);
        scene.materials.push_back(std::move(m));
        const int id = int(scene.materials.size() - 1);
        material_index[index] = id;
        return id;
    }

    uint32_t mesh_for(int mesh_index, int prim_index) {
        auto key = std::make_pair(mesh_index, prim_index);
        if (auto it = primitive_mesh.find(key); it != primitive_mesh.end()) return it->second;
        const tinygltf::Mesh& gm = model.meshes.at(size_t(mesh_index));
        const tinygltf::Primitive& prim = gm.primitives.at(size_t(prim_index));
        Mesh m;
        m.name = gm.name.empty() ? "mesh" + std::to_string(mesh_index) : gm.name;
        if (gm.primitives.size() > 1) m.name += "." + std::to_string(prim_index);
        auto pos = prim.attributes.find("POSITION");
        if (pos == prim.attributes.end()) throw std::runtime_error("primitive without POSITION in mesh '" + m.name + "'");
        m.positions = read_floats(model, pos->second, 3);
        const size_t vertex_count = m.positions.size() / 3;
        if (auto nrm = prim.attributes.find("NORMAL"); nrm != prim.attributes.end()) {
            m.normals = read_floats(model, nrm->second, 3);
            if (m.normals.size() != m.positions.size())
                throw std::runtime_error("mesh '" + m.name + "': NORMAL has " + std::to_string(m.normals.size() / 3) +
                                         " elements, POSITION " + std::to_string(vertex_count));
        }
        if (auto uv = prim.attributes.find("TEXCOORD_0"); uv != prim.attributes.end() &&
            model.accessors.at(size_t(uv->second)).componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
            m.uvs = read_floats(model, uv->second, 2);
        if (!m.uvs.empty() && m.uvs.size() / 2 != vertex_count)
            throw std::runtime_error("mesh '" + m.name + "': TEXCOORD_0 has " + std::to_string(m.uvs.size() / 2) +
                                     " elements, POSITION " + std::to_string(vertex_count));
        if (prim.indices >= 0) {
            m.indices = read_indices(model, prim.indices);
            for (size_t i = 0; i < m.indices.size(); ++i)
                if (m.indices[i] >= vertex_count)
                    throw std::runtime_error("mesh '" + m.name + "': index " + std::to_string(i) + " is " +
                                             std::to_string(m.indices[i]) + ", POSITION has " +
                                             std::to_string(vertex_count) + " vertices");
        } else {
            m.indices.resize(vertex_count);
            for (size_t i = 0; i < m.indices.size(); ++i) m.indices[i] = uint32_t(i);
        }
        if (m.indices.size() % 3 != 0)
            throw std::runtime_error("mesh '" + m.name + "': " + std::to_string(m.indices.size()) +
                                     " vertex indices do not make whole triangles");
        const uint32_t id = scene.add_mesh(std::move(m));  // computes normals when absent
        primitive_mesh[key] = id;
        return id;
    }

    // glTF nodes form disjoint trees: a node reached twice is its own ancestor (a cycle,
    // which would recurse until the stack overflows) or has two parents (which can make
    // the walk exponential); both are refused.
    std::vector<char> state = std::vector<char>(model.nodes.size(), 0);  // 0 new, 1 on the path, 2 done

    void visit(int node_index, const glm::dmat4& parent) {
        const tinygltf::Node& node = model.nodes.at(size_t(node_index));
        char& seen = state[size_t(node_index)];
        if (seen == 1) throw std::runtime_error("node " + std::to_string(node_index) + " is its own ancestor (a cycle)");
        if (seen == 2) throw std::runtime_error("node " + std::to_string(node_index) + " has more than one parent");
        seen = 1;
        const glm::dmat4 world = parent * node_matrix(node);
        if (node.mesh >= 0) {
            const tinygltf::Mesh& gm = model.meshes.at(size_t(node.mesh));
            for (size_t p = 0; p < gm.primitives.size(); ++p) {
                const int mode = gm.primitives[p].mode;
                if (mode != -1 && mode != TINYGLTF_MODE_TRIANGLES) continue;  // lines, points, strips: not casters
                const uint32_t mesh = mesh_for(node.mesh, int(p));
                scene.add_instance(mesh, world, glm::vec3(0.8f), node.name.empty() ? scene.meshes[mesh].name : node.name);
                scene.instances.back().material = material_for(gm.primitives[p].material);
            }
        }
        if (auto ext = node.extensions.find("KHR_lights_punctual"); ext != node.extensions.end()) {
            const tinygltf::Value& v = ext->second.Get("light");
            if (v.IsInt()) add_light(v.Get<int>(), world);
        }
        for (int child : node.children) visit(child, world);
        seen = 2;
    }

    void add_light(int index, const glm::dmat4& world) {
        if (index < 0 || size_t(index) >= model.lights.size()) return;
        const tinygltf::Light& gl = model.lights[size_t(index)];
        antumbra_light_desc d{};
        d.struct_size = sizeof d;
        // glTF lights shine along the node's local -Z.
        const glm::dvec3 dir = glm::normalize(glm::dvec3(world * glm::dvec4(0, 0, -1, 0)));
        const glm::dvec3 pos(world[3]);
        for (int k = 0; k < 3; ++k) {
            d.position[k] = pos[k];
            d.direction[k] = dir[k];
        }
        d.range = gl.range > 0.0 ? gl.range : 0.0;
        if (gl.type == "directional") {
            d.type = ANTUMBRA_LIGHT_DIRECTIONAL;
        } else if (gl.type == "spot") {
            d.type = ANTUMBRA_LIGHT_SPOT;
            d.spot_angle = gl.spot.outerConeAngle > 0.0 ? gl.spot.outerConeAngle : 0.7853981633974483;
        } else if (gl.type == "point") {
            d.type = ANTUMBRA_LIGHT_POINT;
        } else {
            return;
        }
        Scene::LightEmission e;
        if (gl.color.size() == 3) e.color = glm::vec3(float(gl.color[0]), float(gl.color[1]), float(gl.color[2]));
        e.intensity = gl.intensity;
        // Keep emission index for index with the lights (earlier lights may have none).
        scene.light_emission.resize(scene.lights.size());
        scene.lights.push_back(d);
        scene.light_emission.push_back(e);
    }
};

}  // namespace

namespace {

// The in-memory path (the fuzz target's) neither decodes nor checks images: image decoding
// is stb_image's, not ours to fuzz. Files keep their textures (the viewer shows them).
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
    return true;
}

// The scene of a parsed model; `path` names it in messages and gives the scene its name.
void build_scene(const tinygltf::Model& model, const std::string& path, Scene& scene) {
    try {
        Loader loader{model, scene, {}, {}, {}};
        const int si = model.defaultScene >= 0 ? model.defaultScene : 0;
        if (model.scenes.empty()) {
            // No scene: every node that is no node's child is a root.
            std::vector<char> is_child(model.nodes.size(), 0);
            for (const tinygltf::Node& n : model.nodes)
                for (int c : n.children)
                    if (c >= 0 && size_t(c) < is_child.size()) is_child[size_t(c)] = 1;
            for (size_t n = 0; n < model.nodes.size(); ++n)
                if (!is_child[n]) loader.visit(int(n), glm::dmat4(1.0));
        } else {
            for (int n : model.scenes.at(size_t(si)).nodes) loader.visit(n, glm::dmat4(1.0));
        }
    } catch (const std::out_of_range&) {
        throw std::runtime_error("glTF '" + path + "' refers to a missing accessor, view, node or mesh");
    } catch (const std::runtime_error& e) {
        throw std::runtime_error("glTF '" + path + "': " + e.what());
    } catch (const std::bad_alloc&) {
        throw std::runtime_error("glTF '" + path + "': out of memory (an accessor count too large?)");
    }
    if (scene.name.empty()) {
        const size_t slash = path.find_last_of('/');
        std::string base = path.substr(slash == std::string::npos ? 0 : slash + 1);
        scene.name = base.substr(0, base.find_last_of('.'));
    }
}

}  // namespace

void load_gltf(const std::string& path, Scene& scene) {
    tinygltf::TinyGLTF gltf;
    tinygltf::Model model;
    std::string err, warn;
    const bool binary = path.size() >= 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
    const bool ok = binary ? gltf.LoadBinaryFromFile(&model, &err, &warn, path)
                           : gltf.LoadASCIIFromFile(&model, &err, &warn, path);
    if (!ok) throw std::runtime_error("cannot load glTF '" + path + "': " + (err.empty() ? "unknown error" : err));
    build_scene(model, path, scene);
}

void load_gltf_memory(const unsigned char* data, size_t size, const std::string& name, Scene& scene) {
    tinygltf::TinyGLTF gltf;
    tinygltf::Model model;
    std::string err, warn;
    // No base folder: a buffer or image URI naming a file is refused, not read.
    gltf.SetFsCallbacks({nullptr, nullptr, nullptr, nullptr, nullptr});
    gltf.SetImageLoader(skip_image, nullptr);
    const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    const bool ok = binary ? gltf.LoadBinaryFromMemory(&model, &err, &warn, data, unsigned(size), "")
                           : gltf.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(data),
                                                      unsigned(size), "");
    if (!ok) throw std::runtime_error("cannot load glTF '" + name + "': " + (err.empty() ? "unknown error" : err));
    build_scene(model, name, scene);
}

}  // namespace antumbra::host
