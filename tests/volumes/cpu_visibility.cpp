#include "cpu_visibility.hpp"

#include "host/image_io.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

using antumbra::host::Camera;
using antumbra::host::Scene;

namespace volumes_test {

namespace {

struct Triangle {
    glm::dvec3 a, b, c;
    bool faces_light;  // as the plugin decides it: in object space, i.e. world winding times sign(det M)
};

struct Caster {
    std::vector<Triangle> triangles;
    bool all_faces = false;
    glm::dvec3 lo{1e300}, hi{-1e300};
};

// Closed = every welded edge of the triangles with area is run once each way (the library's
// definition).
bool is_closed(const antumbra::host::Mesh& m) {
    std::map<std::tuple<float, float, float>, uint32_t> first;
    std::vector<uint32_t> weld(m.positions.size() / 3);
    for (size_t v = 0; v < weld.size(); ++v)
        weld[v] = first.emplace(std::make_tuple(m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]),
                                uint32_t(v))
                      .first->second;
    std::map<std::pair<uint32_t, uint32_t>, int> runs;  // directed edge -> times
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        const uint32_t v[3] = {weld[m.indices[t]], weld[m.indices[t + 1]], weld[m.indices[t + 2]]};
        auto at = [&](uint32_t i) { return glm::dvec3(m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]); };
        const glm::dvec3 area = glm::cross(at(v[1]) - at(v[0]), at(v[2]) - at(v[0]));
        if (area == glm::dvec3(0.0)) continue;  // zero area (repeated or collinear): not part of the surface
        for (int e = 0; e < 3; ++e) ++runs[{v[e], v[(e + 1) % 3]}];
    }
    if (runs.empty()) return false;
    for (const auto& [edge, n] : runs) {
        const auto back = runs.find({edge.second, edge.first});
        if (n != 1 || back == runs.end() || back->second != 1) return false;
    }
    return true;
}

glm::dvec3 light_position(const antumbra_light_desc& l) { return {l.position[0], l.position[1], l.position[2]}; }
glm::dvec3 light_direction(const antumbra_light_desc& l) {
    return glm::normalize(glm::dvec3(l.direction[0], l.direction[1], l.direction[2]));
}

// Möller-Trumbore on the segment o + t d, t in (t_min, t_max). 0 = miss, 1 = hit, 2 = within
// edge_tol (barycentric) of an edge or too close to an end to call.
int crosses(const Triangle& tri, const glm::dvec3& o, const glm::dvec3& d, double t_min, double t_max,
            double edge_tol = 1e-7) {
    const glm::dvec3 e1 = tri.b - tri.a, e2 = tri.c - tri.a;
    const glm::dvec3 p = glm::cross(d, e2);
    const double det = glm::dot(e1, p);
    if (std::fabs(det) < 1e-300) return 0;
    const double inv = 1.0 / det;
    const glm::dvec3 s = o - tri.a;
    const double u = glm::dot(s, p) * inv;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(d, q) * inv;
    const double t = glm::dot(e2, q) * inv;
    const double w = 1.0 - u - v;
    if (u < -edge_tol || v < -edge_tol || w < -edge_tol) return 0;
    if (t <= t_min * 0.5 || t >= t_max * (1.0 + 1e-9)) return 0;
    if (u < edge_tol || v < edge_tol || w < edge_tol || t < t_min || t > t_max * (1.0 - 1e-9)) return 2;
    return 1;
}

}  // namespace

std::vector<PixelTruth> cpu_visibility(const Scene& scene, const Camera& camera, const antumbra_light_desc& light,
                                       const Frame& frame) {
    const bool directional = light.type == ANTUMBRA_LIGHT_DIRECTIONAL;
    const glm::dvec3 lp = light_position(light);
    const glm::dvec3 ld = light_direction(light);

    std::vector<Caster> casters;
    std::vector<Triangle> visible;  // every triangle the camera can see, casters or not
    std::vector<bool> mesh_closed;
    for (const auto& m : scene.meshes) mesh_closed.push_back(is_closed(m));
    for (const auto& inst : scene.instances) {
        Caster c;
        const auto& m = scene.meshes[inst.mesh];
        if (!(inst.flags & ANTUMBRA_INSTANCE_HIDDEN))
            for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
                auto at = [&](uint32_t v) {
                    return glm::dvec3(inst.model * glm::dvec4(m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2], 1.0));
                };
                visible.push_back({at(m.indices[t]), at(m.indices[t + 1]), at(m.indices[t + 2]), false});
            }
        if (inst.flags & (ANTUMBRA_INSTANCE_NO_CAST | ANTUMBRA_INSTANCE_HIDDEN)) {
            casters.push_back(c);
            continue;
        }
        const double det_sign = glm::determinant(glm::dmat3(inst.model)) < 0 ? -1.0 : 1.0;
        auto world = [&](uint32_t v) {
            return glm::dvec3(inst.model * glm::dvec4(m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2], 1.0));
        };
        for (size_t v = 0; v < m.positions.size() / 3; ++v) {
            c.lo = glm::min(c.lo, world(uint32_t(v)));
            c.hi = glm::max(c.hi, world(uint32_t(v)));
        }
        for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
            Triangle tri{world(m.indices[t]), world(m.indices[t + 1]), world(m.indices[t + 2]), false};
            const glm::dvec3 n = glm::cross(tri.b - tri.a, tri.c - tri.a);
            if (glm::length(n) == 0.0) continue;
            const glm::dvec3 to_light = directional ? -ld : lp - tri.a;
            tri.faces_light = det_sign * glm::dot(n, to_light) > 0.0;
            c.triangles.push_back(tri);
        }
        const bool light_inside = !directional && glm::all(glm::greaterThanEqual(lp, c.lo)) &&
                                  glm::all(glm::lessThanEqual(lp, c.hi));
        c.all_faces = !mesh_closed[inst.mesh] || light_inside;
        casters.push_back(std::move(c));
    }

    const bool reversed = camera.depth_range == ANTUMBRA_DEPTH_ZERO_TO_ONE;
    const glm::dmat4 clip_to_world = glm::inverse(camera.projection * camera.view);
    const glm::dvec3 eye = camera.position();
    const double scene_scale = std::max(scene.bounds().radius(), 1e-3) + glm::length(scene.bounds().center());

    std::vector<PixelTruth> out(size_t(frame.width) * size_t(frame.height));
    for (int y = 0; y < frame.height; ++y) {
        for (int x = 0; x < frame.width; ++x) {
            const size_t i = size_t(y) * size_t(frame.width) + size_t(x);
            PixelTruth& px = out[i];
            const int inst = frame.instance[i];
            if (inst < 0) continue;
            // The surface the rasterizer put here, hit by the pixel-centre ray.
            const auto& m = scene.meshes[scene.instances[size_t(inst)].mesh];
            const glm::dmat4& model = scene.instances[size_t(inst)].model;
            const size_t t = size_t(frame.primitive[i]);
            auto world = [&](uint32_t v) {
                return glm::dvec3(model * glm::dvec4(m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2], 1.0));
            };
            const glm::dvec3 a = world(m.indices[3 * t]), b = world(m.indices[3 * t + 1]), c = world(m.indices[3 * t + 2]);
            const double nx = (x + 0.5) / frame.width * 2.0 - 1.0, ny = (y + 0.5) / frame.height * 2.0 - 1.0;
            const glm::dvec4 h0 = clip_to_world * glm::dvec4(nx, ny, reversed ? 1.0 : -1.0, 1.0);
            const glm::dvec4 h1 = clip_to_world * glm::dvec4(nx, ny, 0.5, 1.0);
            const glm::dvec3 r0 = glm::dvec3(h0) / h0.w, r1 = glm::dvec3(h1) / h1.w;
            glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
            const double denom = glm::dot(n, r1 - r0);
            if (std::fabs(denom) < 1e-300) {
                px.kind = PixelTruth::kAmbiguous;
                continue;
            }
            const glm::dvec3 p = r0 + (r1 - r0) * (glm::dot(n, a - r0) / denom);
            // Where the pixel-centre ray misses the triangle the rasterizer put here (sub-pixel
            // snapping at a silhouette), or the rasterizer kept a surface that another one
            // hides within depth precision (a box standing on the ground), or the ray reaches
            // it only past another triangle's edge, the pixel is the reference's "silhouette".
            const glm::dvec3 m0 = glm::cross(b - a, p - a), m1 = glm::cross(c - b, p - b), m2 = glm::cross(a - c, p - c);
            const glm::dvec3 area = glm::cross(b - a, c - a);
            bool hidden = glm::dot(m0, area) < 0.0 || glm::dot(m1, area) < 0.0 || glm::dot(m2, area) < 0.0;
            for (size_t k = 0; k < visible.size() && !hidden; ++k)
                if (crosses(visible[k], r0, p - r0, 1e-9, 1.0 - 1e-7, 2e-3) != 0) {
                    hidden = true;
                    break;
                }
            if (hidden) {
                px.kind = PixelTruth::kAmbiguous;
                continue;
            }
            if (glm::dot(n, eye - p) < 0.0) n = -n;
            const glm::dvec3 to_light = directional ? -ld : lp - p;
            const double facing = glm::dot(n, glm::normalize(to_light));
            px.kind = facing > 1e-6 ? PixelTruth::kCompared : facing < -1e-6 ? PixelTruth::kBackFacing : PixelTruth::kAmbiguous;

            bool reaches = true;
            if (!directional && light.range > 0.0 && glm::length(to_light) > light.range) reaches = false;
            if (light.type == ANTUMBRA_LIGHT_SPOT) {
                const double cosine = glm::dot(glm::normalize(p - lp), ld);
                if (std::fabs(cosine - std::cos(light.spot_angle)) < 1e-6) px.kind = PixelTruth::kAmbiguous;
                if (cosine < std::cos(light.spot_angle)) reaches = false;
            }
            // The segment to the light (a long ray for directional lights), leaving the
            // surface itself out by a relative margin.
            const glm::dvec3 dir = directional ? -ld * (4.0 * scene_scale + glm::length(p)) : to_light;
            const double t_min = 1e-7;
            int count = 0;
            bool hit = false, unsure = false;
            for (const Caster& cs : casters) {
                for (const Triangle& tri : cs.triangles) {
                    const int r = crosses(tri, p, dir, t_min, 1.0);
                    if (r == 2) unsure = true;
                    if (r != 1) continue;
                    hit = true;
                    if (cs.all_faces || tri.faces_light) ++count;
                }
            }
            if (unsure) px.kind = PixelTruth::kAmbiguous;
            px.count = count;
            px.lit = reaches && (!hit || (light.flags & ANTUMBRA_LIGHT_NO_SHADOWS));
        }
    }
    return out;
}

Comparison compare(const std::vector<PixelTruth>& truth, const Frame& frame, uint32_t count_bits) {
    Comparison c;
    for (size_t i = 0; i < truth.size(); ++i) {
        if (truth[i].kind != PixelTruth::kCompared) continue;
        ++c.compared;
        const bool lit = frame.visibility[i] >= 0.5f;
        c.misclassified += lit != truth[i].lit;
        c.shadowed += !truth[i].lit;
        c.wrong_count += (uint32_t(frame.stencil[i]) & count_bits) != (uint32_t(truth[i].count) & count_bits);
    }
    return c;
}

void write_comparison_png(const std::string& path, const std::vector<PixelTruth>& truth, const Frame& frame) {
    const int w = frame.width, h = frame.height;
    std::vector<unsigned char> rgb(size_t(w) * 3 * size_t(h) * 3, 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const size_t i = size_t(y) * size_t(w) + size_t(x);
            const PixelTruth& t = truth[i];
            const unsigned char mask = frame.visibility[i] >= 0.5f ? 255 : 40;
            const unsigned char ref = t.kind == PixelTruth::kBackground ? 0 : t.lit ? 255 : 40;
            unsigned char diff[3] = {0, 0, 0};
            if (t.kind == PixelTruth::kCompared && (frame.visibility[i] >= 0.5f) != t.lit) {
                diff[0] = t.lit ? 255 : 0;  // red: false shadow, blue: missed shadow
                diff[2] = t.lit ? 0 : 255;
            } else if (t.kind == PixelTruth::kBackFacing) {
                diff[0] = diff[1] = diff[2] = 60;
            } else if (t.kind == PixelTruth::kAmbiguous) {
                diff[1] = 120;
            }
            unsigned char* row = &rgb[(size_t(y) * size_t(w) * 3) * 3];
            for (int k = 0; k < 3; ++k) {
                row[(size_t(x)) * 3 + size_t(k)] = mask;
                row[(size_t(x) + size_t(w)) * 3 + size_t(k)] = ref;
                row[(size_t(x) + 2 * size_t(w)) * 3 + size_t(k)] = diff[k];
            }
        }
    antumbra::host::write_png(path, w * 3, h, 3, rgb.data());
}

}  // namespace volumes_test
