#include "host/scene.hpp"

#include <cmath>
#include <cstring>
#include <map>
#include <tuple>

namespace antumbra::host {

namespace {
constexpr double kPi = 3.14159265358979323846;

void push_vertex(Mesh& m, const glm::dvec3& p, const glm::dvec3& n) {
    m.positions.insert(m.positions.end(), {float(p.x), float(p.y), float(p.z)});
    m.normals.insert(m.normals.end(), {float(n.x), float(n.y), float(n.z)});
}

antumbra_light_desc blank_light(antumbra_light_type type) {
    antumbra_light_desc d{};
    d.struct_size = sizeof d;
    d.type = type;
    return d;
}

void set3(double out[3], const glm::dvec3& v) {
    out[0] = v.x;
    out[1] = v.y;
    out[2] = v.z;
}
}  // namespace

void Bounds::add(const glm::dvec3& p) {
    if (empty()) {
        min = max = p;
    } else {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
}

Bounds Scene::bounds() const {
    Bounds b;
    for (const Instance& inst : instances) {
        if (inst.flags & ANTUMBRA_INSTANCE_HIDDEN) continue;
        const Mesh& m = meshes[inst.mesh];
        for (size_t v = 0; v + 2 < m.positions.size(); v += 3)
            b.add(glm::dvec3(inst.model * glm::dvec4(m.positions[v], m.positions[v + 1], m.positions[v + 2], 1.0)));
    }
    return b;
}

size_t Scene::triangle_count() const {
    size_t n = 0;
    for (const Instance& inst : instances) n += meshes[inst.mesh].triangle_count();
    return n;
}

uint32_t Scene::add_mesh(Mesh mesh) {
    if (mesh.normals.size() != mesh.positions.size()) compute_normals(mesh);
    meshes.push_back(std::move(mesh));
    return static_cast<uint32_t>(meshes.size() - 1);
}

void Scene::add_instance(uint32_t mesh, const glm::dmat4& model, glm::vec3 color, std::string label, uint32_t flags) {
    Instance inst;
    inst.mesh = mesh;
    inst.model = model;
    inst.color = color;
    inst.name = label.empty() ? meshes[mesh].name : std::move(label);
    inst.flags = flags;
    instances.push_back(std::move(inst));
}

void Scene::translate(const glm::dvec3& offset) {
    for (Instance& inst : instances) inst.model[3] += glm::dvec4(offset, 0.0);
    for (antumbra_light_desc& l : lights)
        for (int k = 0; k < 3; ++k) l.position[k] += offset[k];
}

void stand_on_ground(Scene& scene) {
    const Bounds b = scene.bounds();
    if (b.empty()) return;
    const glm::dvec3 c = b.center();
    scene.translate(glm::dvec3(-c.x, -b.min.y, -c.z));
    const double diagonal = glm::length(b.max - b.min);
    const uint32_t plane = scene.add_mesh(make_plane(1.5 * diagonal, 8));
    scene.add_instance(plane, glm::dmat4(1.0), glm::vec3(0.75f, 0.74f, 0.7f), "ground");
}

void compute_normals(Mesh& mesh) {
    const size_t nv = mesh.positions.size() / 3;
    // Weld by exact position, so a seam of split vertices gets one shared normal.
    std::map<std::tuple<float, float, float>, uint32_t> first;
    std::vector<uint32_t> weld(nv);
    for (size_t v = 0; v < nv; ++v)
        weld[v] = first.emplace(std::make_tuple(mesh.positions[3 * v], mesh.positions[3 * v + 1],
                                                mesh.positions[3 * v + 2]),
                                static_cast<uint32_t>(v))
                      .first->second;
    std::vector<glm::dvec3> acc(nv, glm::dvec3(0.0));
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
        if (i0 >= nv || i1 >= nv || i2 >= nv) continue;  // a bad index is the registration's to refuse
        auto p = [&](uint32_t i) {
            return glm::dvec3(mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]);
        };
        const glm::dvec3 n = glm::cross(p(i1) - p(i0), p(i2) - p(i0));  // length = 2 * area
        acc[weld[i0]] += n;
        acc[weld[i1]] += n;
        acc[weld[i2]] += n;
    }
    mesh.normals.assign(nv * 3, 0.0f);
    for (size_t v = 0; v < nv; ++v) {
        glm::dvec3 n = acc[weld[v]];
        const double len = glm::length(n);
        n = len > 0.0 ? n / len : glm::dvec3(0.0, 1.0, 0.0);
        mesh.normals[3 * v] = float(n.x);
        mesh.normals[3 * v + 1] = float(n.y);
        mesh.normals[3 * v + 2] = float(n.z);
    }
}

Mesh make_plane(double half_size, int subdivisions) {
    Mesh m;
    m.name = "plane";
    const int n = subdivisions < 1 ? 1 : subdivisions;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
            push_vertex(m, glm::dvec3(-half_size + 2.0 * half_size * i / n, 0.0, -half_size + 2.0 * half_size * j / n),
                        glm::dvec3(0, 1, 0));
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            const uint32_t a = uint32_t(j * (n + 1) + i), b = a + 1, c = a + uint32_t(n + 1), d = c + 1;
            m.indices.insert(m.indices.end(), {a, c, b, b, c, d});  // counter-clockwise seen from +y
        }
    }
    return m;
}

Mesh make_box(const glm::dvec3& h) {
    Mesh m;
    m.name = "box";
    const glm::dvec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const glm::dvec3& n : normals) {
        // Two axes spanning the face with u x v = n.
        const glm::dvec3 u = std::fabs(n.y) > 0.5 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
        const glm::dvec3 v = glm::cross(n, u);
        const uint32_t base = uint32_t(m.positions.size() / 3);
        const glm::dvec3 corners[4] = {n - u - v, n + u - v, n + u + v, n - u + v};
        for (const glm::dvec3& c : corners) push_vertex(m, c * h, n);
        // u x (n x u) = n for perpendicular unit u, n: the corners run counter-clockwise.
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    return m;
}

Mesh make_uv_sphere(double radius, int rings, int segments) {
    Mesh m;
    m.name = "sphere";
    for (int r = 0; r <= rings; ++r) {
        const double theta = kPi * r / rings;
        for (int s = 0; s <= segments; ++s) {
            const double phi = 2.0 * kPi * s / segments;
            const glm::dvec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
            push_vertex(m, n * radius, n);
        }
    }
    for (int r = 0; r < rings; ++r) {
        for (int s = 0; s < segments; ++s) {
            const uint32_t a = uint32_t(r * (segments + 1) + s), b = a + 1, c = a + uint32_t(segments + 1), d = c + 1;
            if (r != 0) m.indices.insert(m.indices.end(), {a, b, c});
            if (r != rings - 1) m.indices.insert(m.indices.end(), {b, d, c});
        }
    }
    return m;
}

Mesh make_sphere_with_triangles(double radius, size_t triangles) {
    // A UV sphere has 2 * segments * (rings - 1) triangles; with segments = 2 * rings that is
    // about 4 rings^2.
    int rings = int(std::sqrt(double(triangles) / 4.0));
    if (rings < 3) rings = 3;
    Mesh m = make_uv_sphere(radius, rings, 2 * rings);
    m.name = "sphere_" + std::to_string(m.triangle_count());
    return m;
}

antumbra_light_desc directional_light_for(const Bounds&) {
    antumbra_light_desc d = blank_light(ANTUMBRA_LIGHT_DIRECTIONAL);
    set3(d.direction, glm::normalize(glm::dvec3(-0.45, -1.0, -0.3)));
    return d;
}

antumbra_light_desc point_light_for(const Bounds& b) {
    antumbra_light_desc d = blank_light(ANTUMBRA_LIGHT_POINT);
    const glm::dvec3 c = b.center();
    const double r = b.radius();
    set3(d.position, c + glm::dvec3(0.35 * r, 0.9 * r, 0.25 * r));
    return d;
}

antumbra_light_desc spot_light_for(const Bounds& b) {
    antumbra_light_desc d = blank_light(ANTUMBRA_LIGHT_SPOT);
    const glm::dvec3 c = b.center();
    const double r = b.radius();
    const glm::dvec3 p = c + glm::dvec3(0.5 * r, 1.2 * r, 0.4 * r);
    set3(d.position, p);
    set3(d.direction, glm::normalize(c - p));
    d.spot_angle = 0.6;
    return d;
}

antumbra_light_desc area_light_for(const Bounds& b, antumbra_light_type type) {
    antumbra_light_desc d = blank_light(type);
    const glm::dvec3 c = b.center();
    const double r = b.radius();
    const glm::dvec3 p = c + glm::dvec3(0.3 * r, 1.1 * r, 0.2 * r);
    set3(d.position, p);
    set3(d.direction, glm::normalize(c - p));
    d.size[0] = 0.25 * r;
    d.size[1] = 0.25 * r;
    return d;
}

antumbra_light_type light_type_from_name(const std::string& n) {
    if (n == "directional") return ANTUMBRA_LIGHT_DIRECTIONAL;
    if (n == "spot") return ANTUMBRA_LIGHT_SPOT;
    if (n == "point") return ANTUMBRA_LIGHT_POINT;
    if (n == "rect" || n == "area") return ANTUMBRA_LIGHT_AREA_RECT;
    if (n == "disc") return ANTUMBRA_LIGHT_AREA_DISC;
    if (n == "sphere") return ANTUMBRA_LIGHT_AREA_SPHERE;
    return ANTUMBRA_LIGHT_NONE;
}

const char* light_type_name(antumbra_light_type t) {
    switch (t) {
    case ANTUMBRA_LIGHT_DIRECTIONAL: return "directional";
    case ANTUMBRA_LIGHT_SPOT: return "spot";
    case ANTUMBRA_LIGHT_POINT: return "point";
    case ANTUMBRA_LIGHT_AREA_RECT: return "rect";
    case ANTUMBRA_LIGHT_AREA_DISC: return "disc";
    case ANTUMBRA_LIGHT_AREA_SPHERE: return "sphere";
    default: return "none";
    }
}

}  // namespace antumbra::host
