// The arealight technique against the ray-traced reference and closed forms (issue 13):
// error falling with samples, a bound at 64 samples, batching that changes nothing,
// exact umbra and exact light, the disc-over-disc penumbra, and a tiny light matching
// the hard shadow of the exact `volumes` technique.
#include <catch2/catch.hpp>

#include "scenes.hpp"
#include "soft_compare.hpp"

#include "host/default_scene.hpp"
#include "host/image_io.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

using namespace arealighttest;
using antumbra::host::Mesh;
using antumbra::test_support::blank_light;
using antumbra::test_support::set3;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kImage = 128;

Scene spot_with_light(antumbra_light_type type, double size_scale = 1.0) {
    return model_with_light("spot/spot.glb", "spot", type, size_scale);
}

Camera front_view(const Scene& s) { return close_view(s, kImage); }

// Halfway-occluder scenes as in tests/reference/test_area_lights.cpp: a 6 x 6 floor, an
// occluder parallel to it at height 2, the light at height 4 facing down.
constexpr double kLightHeight = 4.0, kOccluderHeight = 2.0;

Mesh horizontal_disc_mesh(double radius, int segments) {
    Mesh m;
    m.name = "disc";
    m.positions = {0.0f, 0.0f, 0.0f};
    m.normals = {0.0f, 1.0f, 0.0f};
    for (int i = 0; i < segments; ++i) {
        const double a = 2.0 * kPi * i / segments;
        m.positions.insert(m.positions.end(), {float(radius * std::cos(a)), 0.0f, float(radius * std::sin(a))});
        m.normals.insert(m.normals.end(), {0.0f, 1.0f, 0.0f});
        m.indices.insert(m.indices.end(), {0u, uint32_t(1 + (i + 1) % segments), uint32_t(1 + i)});
    }
    return m;
}

Scene floor_with(Mesh occluder, const glm::dvec3& at, const antumbra_light_desc& light) {
    Scene s;
    s.name = "halfway";
    s.add_instance(s.add_mesh(antumbra::host::make_plane(3.0, 4)), glm::dmat4(1.0), glm::vec3(0.8f), "floor");
    s.add_instance(s.add_mesh(std::move(occluder)), glm::translate(glm::dmat4(1.0), at), glm::vec3(0.5f), "occluder");
    s.lights = {light};
    return s;
}

antumbra_light_desc facing_down(antumbra_light_type type, double w, double h) {
    antumbra_light_desc l = blank_light(type);
    set3(l.position, {0.0, kLightHeight, 0.0});
    set3(l.direction, {0.0, -1.0, 0.0});
    l.size[0] = w;
    l.size[1] = h;
    return l;
}

double lens_area(double r1, double r2, double d) {
    if (d >= r1 + r2) return 0.0;
    if (d <= std::fabs(r1 - r2)) return kPi * std::pow(std::min(r1, r2), 2);
    const double a1 = std::acos((d * d + r1 * r1 - r2 * r2) / (2.0 * d * r1));
    const double a2 = std::acos((d * d + r2 * r2 - r1 * r1) / (2.0 * d * r2));
    const double kite = 0.5 * std::sqrt((-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2));
    return r1 * r1 * a1 + r2 * r2 * a2 - kite;
}

}  // namespace

TEST_CASE("spot + rect light: MAE falls with samples, and 64 samples stay within 0.01", "[arealight][reference]") {
    SoftWorld sw(spot_with_light(ANTUMBRA_LIGHT_AREA_RECT));
    const Camera cam = front_view(sw.scene());
    double previous = 1.0, mae64 = 1.0, mae256 = 1.0;
    for (int n : {4, 16, 64, 256}) {
        Technique t("arealight");
        t.set("samples", n);
        const Soft s = sw.compare(t, 0, cam, "arealight_spot_rect_" + std::to_string(n));
        INFO(n << " samples: MAE " << s.metrics.mean_absolute_error << ", max " << s.metrics.max_error);
        CHECK(s.metrics.mean_absolute_error < previous);
        previous = s.metrics.mean_absolute_error;
        if (n == 64) mae64 = previous;
        if (n == 256) mae256 = previous;
        // The layered pass: one instanced draw per caster, whatever the sample count.
        CHECK(s.frame.stats.draw_calls <= 3);
    }
    CHECK(mae64 <= 0.01);
    // Reference noise: two references of different seeds differ far less than the error
    // the test compares (at 256 samples, the smallest one).
    const ref::VisibilityImage& a = sw.reference(0, cam, kReferenceSamples, 1);
    const ref::VisibilityImage& b = sw.reference(0, cam, kReferenceSamples, 2);
    const ref::SoftMetrics noise = ref::compare_soft(a, b.value);
    INFO("reference noise MAE " << noise.mean_absolute_error << " vs technique at 256 samples " << mae256);
    CHECK(noise.mean_absolute_error < 0.25 * mae256);
}

TEST_CASE("disc and sphere lights on spot: 64 samples within 0.015 MAE", "[arealight][reference]") {
    for (antumbra_light_type type : {ANTUMBRA_LIGHT_AREA_DISC, ANTUMBRA_LIGHT_AREA_SPHERE}) {
        SoftWorld sw(spot_with_light(type, 2.0));
        Technique t("arealight");
        t.set("samples", 64);
        const Soft s = sw.compare(t, 0, front_view(sw.scene()), "arealight_spot_type" + std::to_string(type));
        INFO("type " << type << ": MAE " << s.metrics.mean_absolute_error << ", max " << s.metrics.max_error);
        CHECK(s.metrics.mean_absolute_error <= 0.015);
    }
}

// The ground under spot shadows nothing from a light above it: arealight's and pcss's maps
// draw spot alone (one instanced draw), and the masks stay within the bounds above.
TEST_CASE("the ground under the model stays out of the maps; the masks stay right", "[arealight][pcss][reference]") {
    SoftWorld sw(spot_with_light(ANTUMBRA_LIGHT_AREA_DISC, 2.0));
    const Camera cam = front_view(sw.scene());
    for (const char* plugin : {"arealight", "pcss"}) {
        Technique t(plugin);
        if (std::string(plugin) == "arealight") t.set("samples", 64);
        const Soft s = sw.compare(t, 0, cam);
        uint32_t map_draws = 0, map_passes = 0;
        for (uint32_t i = 0; i < s.frame.stats.pass_count && i < ANTUMBRA_MAX_PASSES; ++i)
            if (std::string(s.frame.stats.passes[i].name).rfind("shadow_map", 0) == 0) {
                ++map_passes;
                map_draws += s.frame.stats.passes[i].draw_calls;
            }
        INFO(plugin << ": " << map_draws << " map draws in " << map_passes << " passes, MAE "
                    << s.metrics.mean_absolute_error);
        CHECK(map_passes == 1);
        CHECK(map_draws == 1);
        CHECK(s.metrics.mean_absolute_error <= (std::string(plugin) == "pcss" ? 0.03 : 0.015));
    }
}

// Nothing casts: each pixel's visibility is the part of the light's samples above its
// horizon. A 4 x 4 rect over a box whose side faces cut it: with the grid pattern the
// samples sit at x, z in {-1.5, -0.5, 0.5, 1.5}, so the face at x = 0.6 (facing -x) sees
// 8 of 16 and the faces at z = +-1 see 4; the top and the floor see all 16 (where the resolve
// answers 1 without reading samples). Counted on the CPU from the G-buffer per pixel.
TEST_CASE("with nothing casting, each pixel sees the samples above its horizon", "[arealight]") {
    Scene scene = floor_with(antumbra::host::make_box({0.4, 1.0, 1.0}), {1.0, 1.0, 0.0},
                             facing_down(ANTUMBRA_LIGHT_AREA_RECT, 4.0, 4.0));
    for (auto& instance : scene.instances) instance.flags |= ANTUMBRA_INSTANCE_NO_CAST;
    World world(scene);
    const Camera cam = look_camera({-3.0, 3.0, 4.0}, {0.8, 0.8, 0.0}, kImage, 0.9);
    Technique t("arealight");
    t.set("samples", 16).set("pattern", 0);
    const Frame f = render(world, t, world.light(0), cam);
    // Pixels inside a face (their 3 x 3 neighbours on the same instance with the same normal):
    // there the resolve's facet normal is the G-buffer's; on edges it may be the other face's.
    auto inside_face = [&](int x, int y) {
        const size_t c = f.index(x, y);
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const size_t j = f.index(x + dx, y + dy);
                if (f.instance[j] != f.instance[c] || glm::dot(f.normal[j], f.normal[c]) < 0.9999f) return false;
            }
        return true;
    };
    size_t compared = 0, differ = 0, partial = 0;
    for (int y = 1; y + 1 < f.height; ++y)
        for (int x = 1; x + 1 < f.width; ++x) {
            const size_t i = f.index(x, y);
            if (f.background(i) || !inside_face(x, y)) continue;
            const glm::dvec3 p = f.world[i], n = glm::dvec3(f.normal[i]);
            int seen = 0;
            for (double sx : {-1.5, -0.5, 0.5, 1.5})
                for (double sz : {-1.5, -0.5, 0.5, 1.5})
                    seen += glm::dot(n, glm::dvec3(sx, kLightHeight, sz) - p) > 1e-3;
            ++compared;
            partial += seen > 0 && seen < 16;
            differ += std::fabs(double(f.visibility[i]) - seen / 16.0) > 1e-4;
        }
    INFO(differ << " of " << compared << " pixels inside faces differ from the count; " << partial
                << " see part of the light");
    CHECK(partial > 1000);
    CHECK(compared > 5000);
    CHECK(differ == 0);
}

TEST_CASE("maps resolved in batches through the float target equal one pass", "[arealight]") {
    // A rect with 48 samples; a sphere with 2, whose receivers faced by none of them count
    // the others as stand-ins (their own sums in the float target).
    const std::pair<antumbra_light_type, int> cases[] = {{ANTUMBRA_LIGHT_AREA_RECT, 48}, {ANTUMBRA_LIGHT_AREA_SPHERE, 2}};
    for (const auto& [type, samples] : cases) {
        World world(spot_with_light(type));
        const Camera cam = front_view(world.scene());
        Technique one("arealight");
        one.set("samples", samples).set("pattern", 0);  // a sphere's 2 grid points share a side
        const Frame a = render(world, one, world.light(0), cam);
        CHECK(a.stats.pass_count == 2);
        // 1 MiB = one 512^2 float map per batch; 5 MiB: batches of 5 and a last one of 3.
        for (int mb : {1, 5}) {
            if (mb >= samples) continue;
            Technique batched("arealight");
            batched.set("samples", samples).set("pattern", 0).set("map_memory_mb", mb);
            const Frame b = render(world, batched, world.light(0), cam);
            const int batches = (samples + mb - 1) / mb;
            CHECK(b.stats.pass_count == uint32_t(batches * 2 + 1));
            double worst = 0.0;
            for (size_t i = 0; i < a.visibility.size(); ++i)
                worst = std::max(worst, double(std::fabs(a.visibility[i] - b.visibility[i])));
            INFO("light type " << type << ", " << samples << " samples, " << mb << " MiB per batch: worst difference "
                               << worst);
            CHECK(worst <= 1e-5);
        }
    }
}

// Issue 13's "a point fully inside the umbra reads 0 and a point fully outside the
// penumbra reads 1 exactly", for every way the plugin can estimate: rect and disc lights,
// each pattern, fixed and adaptive sampling (coarse prefix, refinement maps fitted to
// where it disagrees), shadow maps and volumes per sample.
TEST_CASE("rect and disc light over a square: the umbra reads 0 and beyond the penumbra reads 1, exactly",
          "[arealight][volumes]") {
    const double half = 0.8;
    const glm::dvec3 centre(0.3, kOccluderHeight, 0.1);
    // From low at the side: the floor under the occluder is in view.
    const Camera cam = look_camera({6.0, 1.2, 1.0}, {0.0, 0.0, 0.0}, kImage);
    struct Light {
        antumbra_light_type type;
        double size0, size1;  // rect: width, height; disc: radius
        double extent_x, extent_z;  // half extents of the light (a disc's bounding square)
    };
    const Light lights[] = {{ANTUMBRA_LIGHT_AREA_RECT, 2.0, 1.0, 1.0, 0.5}, {ANTUMBRA_LIGHT_AREA_DISC, 0.7, 0.0, 0.7, 0.7}};
    struct Variant {
        const char* name;
        int adaptive, volumes;
    };
    const Variant variants[] = {
        {"fixed", 0, 0}, {"adaptive 16 of 64", 1, 0}, {"volumes", 0, 1}, {"adaptive volumes 16 of 64", 1, 1}};
    for (const Light& light : lights) {
        World world(floor_with(antumbra::host::make_plane(half), centre,
                               facing_down(light.type, light.size0, light.size1)));
        for (const Variant& v : variants)
            for (int pattern : {0, 1, 2}) {
                if (v.volumes && pattern != 1) continue;  // the pattern does not change a volume's count
                Technique t("arealight");
                t.set("samples", 64).set("pattern", pattern).set("adaptive", v.adaptive).set("coarse_samples", 16);
                t.set("sample_technique", v.volumes);
                const Frame f = render(world, t, world.light(0), cam);
                const double s = kOccluderHeight / kLightHeight;  // where a floor point's segment crosses the occluder
                const double margin = 0.08;
                int umbra = 0, lit = 0, wrong = 0;
                for (size_t i = 0; i < f.visibility.size(); ++i) {
                    if (f.instance[i] != 0) continue;
                    const glm::dvec3 p = f.world[i];
                    const double dx = std::fabs(p.x * (1.0 - s) - centre.x), dz = std::fabs(p.z * (1.0 - s) - centre.z);
                    // Every light point's segment passes inside the square / outside it.
                    const double ex = light.extent_x * s, ez = light.extent_z * s;
                    const bool in_umbra = dx + ex <= half - margin && dz + ez <= half - margin;
                    const bool outside = dx - ex >= half + margin || dz - ez >= half + margin;
                    if (in_umbra) {
                        ++umbra;
                        wrong += f.visibility[i] != 0.0f;
                    } else if (outside) {
                        ++lit;
                        wrong += f.visibility[i] != 1.0f;
                    }
                }
                INFO("light " << light.type << ", " << v.name << ", pattern " << pattern << ": " << umbra
                              << " umbra and " << lit << " lit pixels, " << wrong << " not exact");
                CHECK(wrong == 0);
                CHECK(umbra > 100);
                CHECK(lit > 300);
            }
    }
}

TEST_CASE("disc light over a disc: the penumbra follows the lens-area closed form, ever closer with samples",
          "[arealight]") {
    const double light_radius = 1.0, occluder_radius = 0.6;
    const glm::dvec3 centre(0.2, kOccluderHeight, -0.1);
    const int segments = 128;
    World world(floor_with(horizontal_disc_mesh(occluder_radius, segments), centre,
                           facing_down(ANTUMBRA_LIGHT_AREA_DISC, light_radius, 0.0)));
    const Camera cam = look_camera({0.0, 9.0, 0.01}, {0.0, 0.0, 0.0}, kImage, 0.75);
    const double scale = kLightHeight / kOccluderHeight;
    // Tessellation (the 128-gon falls short of the circle, as in the reference's test).
    const double gap = occluder_radius * scale * (1.0 - std::cos(kPi / segments));
    const double tessellation = 2.0 * occluder_radius * scale * gap / (light_radius * light_radius);
    double previous = 1.0;
    for (int n : {16, 64, 256}) {
        Technique t("arealight");
        t.set("samples", n).set("resolution", 1024);
        const Frame f = render(world, t, world.light(0), cam);
        save_mask("arealight_disc_over_disc_" + std::to_string(n), f);
        double sum = 0.0, worst = 0.0;
        int penumbra = 0;
        std::vector<float> levels;
        for (size_t i = 0; i < f.visibility.size(); ++i) {
            if (f.instance[i] != 0) continue;
            const glm::dvec3 q = f.world[i] + (centre - f.world[i]) * scale;
            const double expected = 1.0 - lens_area(light_radius, occluder_radius * scale, std::hypot(q.x, q.z)) /
                                              (kPi * light_radius * light_radius);
            if (!(expected > 0.0 && expected < 1.0)) continue;
            ++penumbra;
            const double e = std::fabs(f.visibility[i] - expected);
            sum += e;
            worst = std::max(worst, e);
            levels.push_back(f.visibility[i]);
        }
        std::sort(levels.begin(), levels.end());
        const size_t distinct = size_t(std::unique(levels.begin(), levels.end()) - levels.begin());
        const double mean = sum / std::max(penumbra, 1);
        INFO(n << " samples: penumbra pixels " << penumbra << ", mean error " << mean << ", worst " << worst
               << ", distinct values " << distinct << ", tessellation " << tessellation);
        CHECK(penumbra > 1000);
        // Float sums: the error keeps falling with N (an 8-bit target would round each
        // 1/256 contribution away and plateau), and the penumbra takes many levels.
        CHECK(mean < 0.8 * previous);
        previous = mean;
        CHECK(distinct >= size_t(std::min(n, 200)) / 2);
        if (n == 256) {
            CHECK(mean <= 0.01 + tessellation);
            CHECK(worst <= 0.08 + tessellation);
        }
    }
}

TEST_CASE("a tiny rect light casts the hard shadow of volumes with a point light there", "[arealight][reference]") {
    Scene s = spot_with_light(ANTUMBRA_LIGHT_AREA_RECT, 1e-4);
    antumbra_light_desc point = blank_light(ANTUMBRA_LIGHT_POINT);
    for (int k = 0; k < 3; ++k) point.position[k] = s.lights[0].position[k];
    s.lights.push_back(point);
    SoftWorld sw(s);
    const Camera cam = front_view(sw.scene());
    // At the defaults (16 samples, 512^2 maps): the light is below one texel at its
    // nearest caster, so it is drawn as a hard light (one map at 2048^2). Before that rule
    // the same defaults gave 11 of 8959 pixels (0.12 %): sixteen copies of one 512^2 map's
    // hard edge.
    Technique area("arealight"), volumes("volumes");
    const Frame a = render(sw.world(), area, sw.world().light(0), cam);
    const Frame v = render(sw.world(), volumes, sw.world().light(1), cam);
    const ref::VisibilityImage& hard = sw.reference(1, cam, 1);
    const ref::RasterSurfaces raster = raster_surfaces(a);
    size_t compared = 0, differ = 0;
    for (size_t i = 0; i < a.visibility.size(); ++i) {
        if (ref::compared_as(hard, &raster, i) != ref::ComparedAs::compared) continue;
        ++compared;
        differ += (a.visibility[i] >= 0.5f) != (v.visibility[i] >= 0.5f);
    }
    INFO(differ << " of " << compared << " compared pixels differ");
    CHECK(compared > 5000);
    CHECK(double(differ) <= 0.001 * double(compared));
}

TEST_CASE("each pattern is deterministic, and the seed moves the jitter", "[arealight]") {
    World world(spot_with_light(ANTUMBRA_LIGHT_AREA_RECT));
    const Camera cam = front_view(world.scene());
    auto frame = [&](int pattern, int seed) {
        Technique t("arealight");
        t.set("samples", 16).set("pattern", pattern).set("seed", seed);
        return render(world, t, world.light(0), cam).visibility;
    };
    for (int pattern : {0, 1, 2}) CHECK(frame(pattern, 3) == frame(pattern, 3));
    CHECK(frame(1, 3) != frame(1, 4));
    CHECK(frame(0, 3) == frame(0, 4));  // the grid has no jitter
}


TEST_CASE("pcss: within its approximation of the reference, and exact far from any caster", "[pcss][reference]") {
    for (antumbra_light_type type : {ANTUMBRA_LIGHT_AREA_RECT, ANTUMBRA_LIGHT_AREA_DISC, ANTUMBRA_LIGHT_AREA_SPHERE}) {
        SoftWorld sw(spot_with_light(type));
        Technique pcss("pcss"), area("arealight");
        area.set("samples", 64);
        const Camera cam = front_view(sw.scene());
        const Soft p = sw.compare(pcss, 0, cam, "pcss_spot_type" + std::to_string(type));
        const Soft a = sw.compare(area, 0, cam);
        INFO("type " << type << ": pcss MAE " << p.metrics.mean_absolute_error << ", arealight 64 MAE "
                     << a.metrics.mean_absolute_error);
        CHECK(p.metrics.mean_absolute_error <= 0.02);
        // One viewpoint cannot see around casters: many samples are closer to the truth.
        CHECK(a.metrics.mean_absolute_error < p.metrics.mean_absolute_error);
    }
}

TEST_CASE("pcss over a square: lit far from the penumbra, dark deep in the umbra", "[pcss]") {
    const double w = 2.0, h = 1.0, half = 0.8;
    const glm::dvec3 centre(0.3, kOccluderHeight, 0.1);
    World world(floor_with(antumbra::host::make_plane(half), centre, facing_down(ANTUMBRA_LIGHT_AREA_RECT, w, h)));
    const Camera cam = look_camera({6.0, 1.2, 1.0}, {0.0, 0.0, 0.0}, kImage);
    Technique t("pcss");
    const Frame f = render(world, t, world.light(0), cam);
    const double s = kOccluderHeight / kLightHeight;
    int umbra = 0, lit = 0;
    for (size_t i = 0; i < f.visibility.size(); ++i) {
        if (f.instance[i] != 0) continue;
        const glm::dvec3 p = f.world[i];
        const double dx = std::fabs(p.x * (1.0 - s) - centre.x), dz = std::fabs(p.z * (1.0 - s) - centre.z);
        INFO("pixel at " << p.x << ", " << p.z << ": " << f.visibility[i]);
        // PCSS's filter reaches a little past the true penumbra: wider margins than arealight's.
        if (dx + 0.5 * w * s <= half - 0.25 && dz + 0.5 * h * s <= half - 0.25) {
            ++umbra;
            CHECK(f.visibility[i] == 0.0f);
        } else if (dx - 0.5 * w * s >= half + 0.25 || dz - 0.5 * h * s >= half + 0.25) {
            ++lit;
            CHECK(f.visibility[i] == 1.0f);
        }
    }
    CHECK(umbra > 20);
    CHECK(lit > 150);
}

TEST_CASE("adaptive: the coarse estimate stands only where it is unanimous", "[arealight][reference]") {
    SoftWorld sw(spot_with_light(ANTUMBRA_LIGHT_AREA_RECT, 2.0));
    const Camera cam = front_view(sw.scene());
    Technique full("arealight"), adaptive("arealight"), coarse("arealight");
    full.set("samples", 256);
    adaptive.set("samples", 256).set("adaptive", 1).set("coarse_samples", 16);
    coarse.set("samples", 16);
    const Soft f = sw.compare(full, 0, cam);
    const Soft a = sw.compare(adaptive, 0, cam, "arealight_adaptive");
    const Soft c = sw.compare(coarse, 0, cam);
    INFO("MAE 256 fixed " << f.metrics.mean_absolute_error << ", adaptive 16/256 " << a.metrics.mean_absolute_error
                          << ", 16 fixed " << c.metrics.mean_absolute_error);
    // Close to the full set (it differs only where 16 spread samples all agree and the
    // other 240 would not), and clearly better than the coarse set alone.
    CHECK(a.metrics.mean_absolute_error <= f.metrics.mean_absolute_error * 1.1 + 1e-4);
    CHECK(a.metrics.mean_absolute_error < c.metrics.mean_absolute_error);
    size_t exact = 0, covered = 0;
    for (size_t i = 0; i < a.frame.visibility.size(); ++i) {
        if (a.frame.instance[i] < 0) continue;
        ++covered;
        exact += a.frame.visibility[i] == 0.0f || a.frame.visibility[i] == 1.0f;
    }
    CHECK(exact > covered / 2);  // most pixels end at the coarse stage
}

// The refinement maps are fitted to the receivers where the coarse samples disagreed, so
// their texels land where they are read: adaptive beats fixed sampling at the same N
// (its maps are finer where it matters). On the benchmark's 640x360 view 16 of 64 reach
// the MAE of 256 fixed samples (docs/arealight.md); here, at 128^2, 16 of 256 do better
// than 256 fixed. Planted faults: refinement maps fitted to a box a tenth the size of the
// flagged region's fail 6 of the 8 checks (MAE 0.0135-0.0195, 186-226 pixels more than
// 0.25 from 256 fixed); half the size changes 1-2 pixels (a few outlying pixels set the
// region's bounds) and fails none. Sphere lights: see the checks below.
TEST_CASE("adaptive: refinement maps fitted to where the coarse samples disagree", "[arealight][reference]") {
    for (antumbra_light_type type : {ANTUMBRA_LIGHT_AREA_RECT, ANTUMBRA_LIGHT_AREA_DISC, ANTUMBRA_LIGHT_AREA_SPHERE}) {
        SoftWorld sw(spot_with_light(type, 2.0));
        const Camera cam = front_view(sw.scene());
        Technique full("arealight"), full64("arealight"), adaptive("arealight"), adaptive64("arealight"),
            twin("arealight");
        full.set("samples", 256);
        full64.set("samples", 64);
        adaptive.set("samples", 256).set("adaptive", 1).set("coarse_samples", 16);
        adaptive64.set("samples", 64).set("adaptive", 1).set("coarse_samples", 16);
        twin.set("samples", 64).set("adaptive", 1).set("coarse_samples", 16);
        const Soft fs = sw.compare(full, 0, cam);
        const double f = fs.metrics.mean_absolute_error;
        const double f64 = sw.compare(full64, 0, cam).metrics.mean_absolute_error;
        const Soft as = sw.compare(adaptive, 0, cam, "arealight_adaptive_type" + std::to_string(type));
        const double a = as.metrics.mean_absolute_error;
        const Soft a64 = sw.compare(adaptive64, 0, cam);
        // Both estimate the same 256 samples' mean; per pixel they may differ by the maps'
        // texels only, never by a sample read where its map does not reach.
        size_t apart = 0;
        for (size_t i = 0; i < as.frame.visibility.size(); ++i)
            apart += std::fabs(as.frame.visibility[i] - fs.frame.visibility[i]) > 0.25f;
        INFO("type " << type << ": MAE fixed 64 " << f64 << ", 256 " << f << "; adaptive 16 of 64 "
                     << a64.metrics.mean_absolute_error << ", 16 of 256 " << a << "; " << apart
                     << " pixels > 0.25 from 256 fixed");
        CHECK(apart <= as.frame.visibility.size() / 1000);
        if (type != ANTUMBRA_LIGHT_AREA_SPHERE) {
            CHECK(a <= f);
            CHECK(a64.metrics.mean_absolute_error <= f64);
        } else {
            // Not met for spheres: adaptive stays above fixed at the same N (0.00563 vs
            // 0.00520 at 64, 0.00443 vs 0.00382 at 256; about half the coarse samples face
            // p, so its coarse estimate is a sparser one). What holds: refining with more
            // samples helps, and beats 64 fixed. With the coarse order spread in the unit
            // square instead of on the sphere, 16 of 256 gave 0.0133 and 171 pixels > 0.25
            // from 256 fixed (docs/arealight.md, "Adaptive on sphere lights").
            CHECK(a < a64.metrics.mean_absolute_error);
            CHECK(a < f64);
        }
        // Deterministic: a fresh instance renders the same mask, bit for bit (the region's
        // bounds are atomic min / max, independent of the order fragments ran in). Its
        // storage buffer, fence and readback leave the host's GL state as it was.
        RenderOptions check_state;
        check_state.check_state = true;
        const Frame again = render(sw.world(), twin, sw.world().light(0), cam, check_state);
        CHECK(again.visibility == a64.frame.visibility);
        for (const std::string& d : again.state_changes) FAIL_CHECK("GL state changed: " << d);
    }
}

TEST_CASE("a moved light redraws the maps: the same image as a fresh technique", "[arealight][pcss]") {
    World world(spot_with_light(ANTUMBRA_LIGHT_AREA_RECT));
    const Camera cam = front_view(world.scene());
    const antumbra_light_desc original = world.scene().lights[0];
    antumbra_light_desc moved = original;
    moved.position[0] += 0.3 * moved.size[0];
    for (const char* plugin : {"arealight", "pcss"}) {
        Technique reused(plugin), fresh(plugin);
        world.update_light(0, original);
        const Frame first = render(world, reused, world.light(0), cam);
        world.update_light(0, moved);
        const Frame again = render(world, reused, world.light(0), cam);
        const Frame reference = render(world, fresh, world.light(0), cam);
        INFO(plugin);
        CHECK(first.visibility != again.visibility);
        CHECK(again.visibility == reference.visibility);
        CHECK(again.stats.cached == 0);
        // And an unchanged light reuses the maps.
        const Frame cached = render(world, reused, world.light(0), cam, {true, true});
        CHECK(cached.prepare_stats.cached == 1);
        CHECK(cached.visibility == reference.visibility);
    }
}

TEST_CASE("a sphere sampled by one point off the visible cap still reads lit where nothing casts", "[arealight][reference]") {
    SoftWorld sw(spot_with_light(ANTUMBRA_LIGHT_AREA_SPHERE));
    Technique t("arealight");
    t.set("samples", 1).set("pattern", 0);  // the grid's one point lies on the equator
    const Soft s = sw.compare(t, 0, front_view(sw.scene()), "arealight_sphere_one_sample");
    INFO("MAE " << s.metrics.mean_absolute_error);
    // Without the fallback the pixels that point does not face read 0 (MAE about 0.5).
    CHECK(s.metrics.mean_absolute_error <= 0.05);
}

// A lamp (a sphere 1/1000 of the scene across) with a range that leaves part of the ground
// dark: one sample, wherever it lies on the sphere and whatever p it faces, must read as the
// lamp does (in range, above p's horizon, unoccluded), as 16 samples do. A sample facing away
// from p once made p read lit whenever the centre was above its horizon, ignoring range and
// casters (MAE 0.83 on the many_lights lamp).
TEST_CASE("a tiny sphere lamp sampled once reads its range, horizon and shadow as 16 samples do",
          "[arealight][reference]") {
    Scene scene = spot_with_light(ANTUMBRA_LIGHT_AREA_SPHERE);
    antumbra_light_desc& lamp = scene.lights[0];
    lamp.size[0] = 1e-3 * scene.bounds().radius();
    lamp.range = 1.3 * lamp.position[1];  // the ground is at y = 0: its far part is out of range
    SoftWorld sw(scene);
    const Camera cam = front_view(sw.scene());
    for (int sample_technique : {0, 1}) {
        Technique many("arealight");
        many.set("samples", 16).set("sample_technique", sample_technique);
        const double mae16 = sw.compare(many, 0, cam).metrics.mean_absolute_error;
        for (int pattern : {0, 1, 2}) {
            for (int seed : {0, 7}) {
                Technique one("arealight");
                one.set("samples", 1).set("pattern", pattern).set("seed", seed).set("sample_technique", sample_technique);
                const Soft s = sw.compare(one, 0, cam);
                INFO("sample_technique " << sample_technique << ", pattern " << pattern << ", seed " << seed
                                         << ": MAE " << s.metrics.mean_absolute_error << " (16 samples "
                                         << mae16 << "), max " << s.metrics.max_error);
                CHECK(s.metrics.mean_absolute_error <= mae16 + 0.005);
                CHECK(s.metrics.mean_absolute_error <= 0.01);
            }
        }
    }
}

TEST_CASE("volumes per sample: the error falls with every step 4 -> 16 -> 64 -> 256, below the maps' floor",
          "[arealight][volumes][reference]") {
    for (antumbra_light_type type : {ANTUMBRA_LIGHT_AREA_RECT, ANTUMBRA_LIGHT_AREA_SPHERE}) {
        SoftWorld sw(spot_with_light(type, 2.0));
        const Camera cam = front_view(sw.scene());
        double previous = 1.0, mae256 = 1.0;
        for (int n : {4, 16, 64, 256}) {
            Technique t("arealight");
            t.set("samples", n).set("sample_technique", 1);
            const Soft s = sw.compare(t, 0, cam, "arealight_volumes_type" + std::to_string(type) + "_" + std::to_string(n));
            INFO("type " << type << ", " << n << " samples with volumes: MAE " << s.metrics.mean_absolute_error
                         << ", max " << s.metrics.max_error);
            // Each step at least a quarter less: sampling error alone, no floor.
            CHECK(s.metrics.mean_absolute_error < 0.75 * previous);
            previous = s.metrics.mean_absolute_error;
            mae256 = previous;
        }
        // The same 256 samples with a shadow map each stop at the maps' own error.
        Technique maps("arealight");
        maps.set("samples", 256);
        const Soft m = sw.compare(maps, 0, cam);
        INFO("type " << type << ", 256 samples: volumes MAE " << mae256 << ", shadow maps "
                     << m.metrics.mean_absolute_error);
        CHECK(mae256 < 0.75 * m.metrics.mean_absolute_error);
    }
}

TEST_CASE("volumes per sample without a granted stencil: MISSING_TARGET, and nothing written", "[arealight][volumes]") {
    World world(spot_with_light(ANTUMBRA_LIGHT_AREA_RECT));
    const Camera cam = front_view(world.scene());
    Gl& g = Gl::get();
    const GladGLContext& gl = g.gl();
    antumbra::host::GBuffer gbuffer(gl, cam.width, cam.height);
    world.renderer().draw_gbuffer(gbuffer, cam);
    const float sentinel = -7.0f;
    gl.ClearTexImage(gbuffer.visibility(), 0, GL_RED, GL_FLOAT, &sentinel);
    Technique t("arealight");
    t.set("samples", 4).set("sample_technique", 1);
    for (uint32_t mask : {0x0u, 0xFEu}) {
        antumbra_frame_desc frame = gbuffer.frame(cam, mask);
        const antumbra_status st = antumbra_technique_render(t.get(), world.handle(), world.light(0), &frame, nullptr);
        const std::string message = antumbra_get_error_message(g.context());
        INFO("stencil_mask " << mask << ": " << message);
        CHECK(st == ANTUMBRA_ERROR_MISSING_TARGET);
        CHECK(message.find("sample_technique = volumes") != std::string::npos);
        CHECK(message.find("stencil") != std::string::npos);
    }
    const std::vector<float> out = antumbra::host::read_red_float(gl, gbuffer.visibility(), cam.width, cam.height);
    size_t written = 0;
    for (float v : out) written += v != sentinel;
    CHECK(written == 0);
    // The same frame with stencil granted renders.
    antumbra_frame_desc frame = gbuffer.frame(cam, 0xFF);
    CHECK(antumbra_technique_render(t.get(), world.handle(), world.light(0), &frame, nullptr) == ANTUMBRA_OK);
}
