// A diagnostic, not a test: it asserts nothing and is hidden from every run. For the
// near-light cases of test_near_light.cpp (and bunny), it breaks cubemap's wrong pixels down
// into falsely shadowed and missed, ground or model, by the light's elevation over the
// receiver (in texels at the default 1024) and by ground distance over light height, which is
// how docs/reliability.md's analysis was made. Run:
//   antumbra-shadow-accuracy-tests "[near-light-breakdown]"
// NL_TECH (technique, default cubemap), NL_RES (resolution), NL_PARAM (name=value,...), NL_MODEL (substring of the
// asset), NL_TILT (the scene turned off every axis), NL_H (one height), NL_ALL (every ground pixel by distance), NL_DUMP (some wrong
// pixels with position, distance, elevation, value).
#include <catch2/catch.hpp>

#include "accuracy.hpp"
#include "scenes.hpp"

#include "host/camera.hpp"
#include "host/default_scene.hpp"
#include "host/gltf_loader.hpp"
#include "reference/metrics.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>

using namespace shadowtest;
namespace ref = antumbra::reference;

TEST_CASE("near light breakdown (diagnostic)", "[.][near-light-breakdown]") {
    const char* only = std::getenv("NL_TECH");
    const std::string tech = only ? only : "cubemap";
    for (const char* asset : {"spot/spot.glb", "simple/teapot.glb", "bunny_closed_144k/bunny_closed_144k.glb"}) {
        if (std::getenv("NL_MODEL") && !std::strstr(asset, std::getenv("NL_MODEL"))) continue;
        for (double height : {1e-4, 1e-3, 1e-2, 0.1, 1.0}) {
            if (std::getenv("NL_H") && std::atof(std::getenv("NL_H")) != height) continue;
            Scene scene = model_on_ground(asset, "near");
            const antumbra::host::Bounds b = scene.bounds();
            glm::dvec3 light(b.center().x + 0.6 * (b.max.x - b.min.x), height, b.center().z + 0.2 * (b.max.z - b.min.z));
            if (std::getenv("NL_OVER")) {  // beside the model, over the ground (its bounds, not the scene's)
                Scene alone;
                antumbra::host::load_gltf(antumbra::host::asset_path(asset), alone);
                const antumbra::host::Bounds m = alone.bounds();
                light = glm::dvec3(0.6 * (m.max.x - m.min.x), height, 0.2 * (m.max.z - m.min.z));
            }
            scene.lights = {point_light(light)};
            if (std::getenv("NL_TILT")) {  // the whole scene turned off every axis (test_near_light.cpp's turn)
                const glm::dmat4 turn = glm::rotate(glm::dmat4(1.0), glm::radians(27.0), glm::normalize(glm::dvec3(1.0, 0.4, 0.7)));
                for (auto& inst : scene.instances) inst.model = turn * inst.model;
                light = glm::dvec3(turn * glm::dvec4(light, 1.0));
                scene.lights = {point_light(light)};
            }
            const int ground = int(scene.instances.size()) - 1;
            ReferenceWorld rw(scene);
            Technique t(tech);
            if (const char* r = std::getenv("NL_RES")) t.set("resolution", std::atof(r));
            if (const char* kv = std::getenv("NL_PARAM")) {  // name=value[,name=value...]
                std::string rest(kv);
                while (!rest.empty()) {
                    const std::string one = rest.substr(0, rest.find(','));
                    rest = rest.find(',') == std::string::npos ? "" : rest.substr(rest.find(',') + 1);
                    t.set(one.substr(0, one.find('=')), std::atof(one.substr(one.find('=') + 1).c_str()));
                }
            }
            size_t compared = 0, wrong = 0;
            // key: (false?1:0, ground?1:0, log2 bucket of elevation angle in texels)
            std::map<std::tuple<int, int, int>, int> hist;
            std::map<std::tuple<int, int, int>, int> hist_r;
            std::map<std::pair<int, int>, int> all_ground;
            int v = 0;
            int dumped = 0;
            const double texel = 2.0 / 1024.0;
            for (const Camera& cam : antumbra::host::standard_views(rw.scene().bounds(), 160, 160)) {
                Comparison c = rw.compare(t, 0, cam, std::string("nla_") + std::to_string(v++));
                const Frame& f = c.frame;
                const ref::RasterSurfaces raster = raster_surfaces(f);
                for (size_t i = 0; i < f.visibility.size(); ++i) {
                    if (ref::compared_as(c.reference, &raster, i) != ref::ComparedAs::compared) continue;
                    ++compared;
                    const bool lit = c.reference.value[i] >= 0.5f;
                    const bool tlit = f.visibility[i] >= 0.5f;
                    if (f.instance[i] == ground) {
                        const double rr = glm::length(glm::dvec2(f.world[i].x - light.x, f.world[i].z - light.z));
                        all_ground[{int(std::floor(rr * 2.0)), lit ? 1 : 0}]++;
                    }
                    if (lit == tlit) continue;
                    ++wrong;
                    const glm::dvec3 p = f.world[i];
                    const glm::dvec3 to = light - p;
                    const double dist = glm::length(to);
                    const double elev = std::asin(std::fabs(glm::dot(glm::normalize(glm::dvec3(f.normal[i])), to / dist)));
                    const int eb = int(std::floor(std::log2(std::max(elev / texel, 1e-3))));
                    const double rh = glm::length(glm::dvec2(p.x - light.x, p.z - light.z)) / height;
                    const int rb = int(std::floor(std::log10(std::max(rh, 1e-3))));
                    hist[{lit ? 1 : 0, f.instance[i] == ground, eb}]++;
                    if (std::getenv("NL_DUMP") && dumped < 40 && (i * 7919) % 5 == 0) {
                        ++dumped;
                        const glm::dvec3 q = p - light;
                        std::printf("      %s px %zu p (%.3f %.5f %.3f) rel (%.3f %.5f %.3f) R %.3f elev %.2f tx vis %.3f ref %.3f\n",
                                    lit ? "F" : "M", i, p.x, p.y, p.z, q.x, q.y, q.z, dist, elev / texel, f.visibility[i], c.reference.value[i]);
                    }
                    hist_r[{lit ? 1 : 0, f.instance[i] == ground, rb}]++;
                }
            }
            std::printf("%s h=%g: %zu of %zu wrong (%.3f %%)\n", asset, height, wrong, compared, 100.0 * wrong / compared);
            if (std::getenv("NL_DUMP")) {
                const antumbra::host::Bounds all = rw.scene().bounds();
                std::printf("   scene x %.3f..%.3f z %.3f..%.3f (the ground's 8 x 8 grid), light (%.3f %g %.3f)\n", all.min.x,
                            all.max.x, all.min.z, all.max.z, light.x, light.y, light.z);
            }
            if (std::getenv("NL_ALL"))
                for (auto& [k, n] : all_ground) std::printf("   ground r %.1f-%.1f %s: %d\n", k.first * 0.5, k.first * 0.5 + 0.5, k.second ? "lit" : "shadowed", n);
            for (auto& [k, n] : hist)
                std::printf("   %s %s elev 2^%d texels: %d\n", std::get<0>(k) ? "FALSE-SHADOW" : "MISSED      ",
                            std::get<1>(k) ? "ground" : "model ", std::get<2>(k), n);
            for (auto& [k, n] : hist_r)
                std::printf("   %s %s r/h 1e%d: %d\n", std::get<0>(k) ? "FALSE-SHADOW" : "MISSED      ",
                            std::get<1>(k) ? "ground" : "model ", std::get<2>(k), n);
        }
    }
}
