// Accuracy against the ray-traced reference (lib/reference): the misclassified fraction
// of compared pixels (docs/accuracy.md: silhouette and back-facing pixels counted apart).
//
// Bounds (justified in docs/shadowmap.md, "Accuracy"): the error falls as resolution
// grows, and at the default resolution it stays below 0.3 % of compared pixels and below
// 15 % of the reference's shadow-edge pixels, with almost nothing wrong off those edges.
#include <catch2/catch.hpp>

#include "accuracy.hpp"
#include "analytic.hpp"
#include "scenes.hpp"

#include "host/default_scene.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

using namespace shadowtest;

namespace {

constexpr int kImage = 160;

struct Totals {
    uint64_t compared = 0, misclassified = 0, edges = 0, off_edges = 0, shadowed = 0;
    void add(const Accuracy& a) {
        compared += a.hard.compared;
        misclassified += a.hard.misclassified;
        edges += a.edge_pixels;
        off_edges += a.misclassified_off_edges;
        shadowed += a.hard.reference_shadowed;
    }
    double fraction() const { return compared ? double(misclassified) / double(compared) : 1.0; }
};

// Every standard view of the scene (front, side, high, close), one light, one setting.
Totals over_views(ReferenceWorld& rw, const std::string& plugin, size_t light, int resolution,
                  const std::string& name) {
    Technique t(plugin);
    t.set("resolution", resolution);
    Totals total;
    int v = 0;
    for (const Camera& cam : antumbra::host::standard_views(rw.scene().bounds(), kImage, kImage))
        total.add(rw.measure(t, light, cam, name + "_" + std::to_string(resolution) + "_v" + std::to_string(v++)));
    return total;
}

Scene with_spot(Scene s) {
    s.lights.resize(1);
    s.lights.push_back(antumbra::host::spot_light_for(s.bounds()));
    return s;
}

void check_falls_and_bound(ReferenceWorld& rw, const std::string& plugin, size_t light, const std::string& name,
                           std::vector<int> resolutions, int default_resolution) {
    INFO(name << ", light " << light);
    double previous = 2.0;
    for (int res : resolutions) {
        const Totals t = over_views(rw, plugin, light, res, name);
        INFO("resolution " << res << ": " << t.misclassified << " of " << t.compared << " misclassified ("
                           << 100.0 * t.fraction() << " %), " << t.edges << " edge pixels, " << t.off_edges
                           << " wrong off edges");
        REQUIRE(t.shadowed > 300);
        CHECK(t.fraction() < previous);
        previous = t.fraction();
    }
    const Totals t = over_views(rw, plugin, light, default_resolution, name);
    INFO("default resolution " << default_resolution << ": " << t.misclassified << " of " << t.compared << " ("
                               << 100.0 * t.fraction() << " %), " << t.edges << " edge pixels, " << t.off_edges
                               << " wrong off edges");
    CHECK(t.fraction() < 0.003);
    CHECK(double(t.misclassified) <= 0.15 * double(t.edges));
    CHECK(double(t.off_edges) <= 2e-4 * double(t.compared));
}

}  // namespace

TEST_CASE("shadowmap error falls from 256 to 1024 to 4096 and is small at 2048: default scene",
          "[accuracy][shadowmap]") {
    ReferenceWorld rw(with_spot(antumbra::host::default_scene()));
    for (size_t light : {size_t(0), size_t(1)})
        check_falls_and_bound(rw, "shadowmap", light, "default", {256, 1024, 4096}, 2048);
}

TEST_CASE("shadowmap error falls from 256 to 1024 to 4096 and is small at 2048: spot", "[accuracy][shadowmap]") {
    ReferenceWorld rw(model_on_ground("spot/spot.glb", "spot"));
    for (size_t light : {size_t(0), size_t(1)})
        check_falls_and_bound(rw, "shadowmap", light, "spot", {256, 1024, 4096}, 2048);
}

TEST_CASE("shadowmap error falls from 256 to 1024 to 4096 and is small at 2048: bunny", "[accuracy][shadowmap]") {
    ReferenceWorld rw(model_on_ground("bunny_closed_144k/bunny_closed_144k.glb", "bunny"));
    for (size_t light : {size_t(0), size_t(1)})
        check_falls_and_bound(rw, "shadowmap", light, "bunny", {256, 1024, 4096}, 2048);
}

TEST_CASE("spot light: the cone edge matches the reference, nothing leaks across it", "[accuracy][shadowmap]") {
    for (const char* asset : {"spot/spot.glb", "bunny_closed_144k/bunny_closed_144k.glb"}) {
        INFO(asset);
        Scene scene = model_on_ground(asset, "cone");
        // A narrower cone, so its edge crosses the ground in every view.
        scene.lights[1].spot_angle = 0.35;
        ReferenceWorld rw(scene);
        const antumbra_light_desc& spot = scene.lights[1];
        const glm::dvec3 pos(spot.position[0], spot.position[1], spot.position[2]);
        const glm::dvec3 axis(spot.direction[0], spot.direction[1], spot.direction[2]);
        Technique t("shadowmap");
        size_t near_edge = 0, wrong_near_edge = 0, outside = 0, leaks = 0;
        for (const Camera& cam : antumbra::host::standard_views(scene.bounds(), kImage, kImage)) {
            const Comparison c = rw.compare(t, 1, cam);
            const Frame& f = c.frame;
            const auto& ref = c.reference;
            // The reference's class decides; the angle only selects the band around the edge.
            for (size_t i = 0; i < f.visibility.size(); ++i) {
                if (f.background(i) || ref.pixel_class[i] != antumbra::reference::PixelClass::front_facing) continue;
                if (f.instance[i] != ref.instance[i] || uint32_t(f.primitive[i]) != ref.triangle[i]) continue;
                const double angle = std::acos(std::clamp(glm::dot(glm::normalize(f.world[i] - pos), axis), -1.0, 1.0));
                const bool technique_lit = f.visibility[i] >= 0.5f;
                // A margin of 2e-4 rad (a hundredth of a pixel here) for the depth-rounded
                // position this test computes the angle from.
                if (angle > spot.spot_angle + 2e-4) {
                    ++outside;
                    leaks += f.visibility[i] != 0.0f;
                }
                if (std::abs(angle - spot.spot_angle) < 0.02) {
                    ++near_edge;
                    wrong_near_edge += technique_lit != (ref.value[i] >= 0.5f);
                }
            }
        }
        INFO("outside the cone " << outside << " (lit " << leaks << "), near its edge " << near_edge << " (wrong "
                                 << wrong_near_edge << ")");
        REQUIRE(outside > 5000);
        REQUIRE(near_edge > 300);
        CHECK(leaks == 0);
        CHECK(wrong_near_edge <= near_edge / 200);
    }
}

TEST_CASE("cubemap error falls from 256 to 1024 to 2048 and is small at 1024: Cornell box with Spot inside",
          "[accuracy][cubemap]") {
    ReferenceWorld rw(cornell_box_with_model());
    // Looking in through the open side.
    std::vector<Camera> views = {look_camera({278, 273, -620}, {278, 260, 280}, kImage, 0.75, 10, 3000),
                                 look_camera({120, 420, -380}, {330, 120, 330}, kImage, 0.8, 10, 3000),
                                 look_camera({430, 150, -300}, {250, 200, 400}, kImage, 0.8, 10, 3000)};
    auto totals = [&](int res) {
        Technique t("cubemap");
        t.set("resolution", res);
        Totals total;
        int v = 0;
        for (const Camera& cam : views)
            total.add(rw.measure(t, 0, cam, "cornell_" + std::to_string(res) + "_v" + std::to_string(v++)));
        return total;
    };
    double previous = 2.0;
    for (int res : {256, 1024, 2048}) {
        const Totals t = totals(res);
        INFO("resolution " << res << ": " << t.misclassified << " of " << t.compared << " (" << 100.0 * t.fraction()
                           << " %), " << t.edges << " edge pixels, " << t.off_edges << " off edges");
        REQUIRE(t.shadowed > 1000);
        CHECK(t.fraction() < previous);
        previous = t.fraction();
        if (res == 1024) {
            CHECK(t.fraction() < 0.003);
            CHECK(double(t.misclassified) <= 0.15 * double(t.edges));
            CHECK(double(t.off_edges) <= 2e-4 * double(t.compared));
        }
    }
}

TEST_CASE("cubemap error falls from 256 to 1024 to 2048 and is small at 1024: models around a point light",
          "[accuracy][cubemap]") {
    ReferenceWorld rw(scattered_models());
    check_falls_and_bound(rw, "cubemap", 0, "scattered", {256, 1024, 2048}, 1024);
}

TEST_CASE("cubemap: a light 0.01 from the ground and a light inside a closed box agree with the reference",
          "[accuracy][cubemap]") {
    {
        Scene scene = model_on_ground("spot/spot.glb", "near");
        scene.lights = {point_light({0.9, 0.01, 0.4})};
        ReferenceWorld rw(scene);
        const Totals t = over_views(rw, "cubemap", 0, 1024, "near_ground");
        INFO("light 0.01 above the ground: " << t.misclassified << " of " << t.compared << ", " << t.edges
                                             << " edge pixels, " << t.off_edges << " off edges");
        REQUIRE(t.shadowed > 1000);
        // Shadows 0.01 above the ground are long and grazing: edges are 4 % of the pixels
        // (twice the other scenes), so the bound is the per-edge one.
        CHECK(double(t.misclassified) <= 0.15 * double(t.edges));
        CHECK(double(t.off_edges) <= 2e-4 * double(t.compared));
    }
    {
        Scene scene = model_on_ground("spot/spot.glb", "boxed");
        const uint32_t box = scene.add_mesh(antumbra::host::make_box(glm::dvec3(0.25)));
        scene.add_instance(box, glm::translate(glm::dmat4(1.0), glm::dvec3(1.2, 0.6, 0.9)), glm::vec3(0.7f), "box");
        scene.lights = {point_light({1.25, 0.62, 0.88})};
        ReferenceWorld rw(scene);
        Technique t("cubemap");
        Totals total;
        for (const Camera& cam : antumbra::host::standard_views(scene.bounds(), kImage, kImage)) {
            const Accuracy a = rw.measure(t, 0, cam, "boxed");
            total.add(a);
            // Everything outside the box is shadowed (or faces away from the light).
            CHECK(a.hard.reference_shadowed == a.hard.compared);
        }
        INFO("light inside a box: " << total.misclassified << " of " << total.compared);
        REQUIRE(total.compared > 10000);
        CHECK(total.misclassified == 0);
    }
}
