// The near-light hard case (issue 17): a point light 1e-4 to 1 above a large receiving
// plane. Every receiver beyond a few heights from the light's foot is lit at grazing
// incidence, where the plane's stored distance changes by many times itself across one
// cube texel; at the default settings cubemap must stay within its 0.3 % bound, and the
// exact volumes technique must not draw false-shadow lines.
#include <catch2/catch.hpp>

#include "accuracy.hpp"
#include "scenes.hpp"

#include "host/camera.hpp"
#include "host/default_scene.hpp"
#include "host/gltf_loader.hpp"
#include "reference/metrics.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace shadowtest;

namespace {

constexpr int kImage = 160;

struct Totals {
    uint64_t compared = 0, misclassified = 0, edges = 0, off_edges = 0, shadowed = 0, false_shadow = 0;
};

Totals measure_views(ReferenceWorld& rw, Technique& t, const std::string& name) {
    Totals total;
    int v = 0;
    for (const Camera& cam : antumbra::host::standard_views(rw.scene().bounds(), kImage, kImage)) {
        const Accuracy a = rw.measure(t, 0, cam, name + "_v" + std::to_string(v++));
        total.compared += a.hard.compared;
        total.misclassified += a.hard.misclassified;
        total.edges += a.edge_pixels;
        total.off_edges += a.misclassified_off_edges;
        total.shadowed += a.hard.reference_shadowed;
        total.false_shadow += a.hard.false_shadow;
    }
    return total;
}

// Where the light hangs: over the ground beside the model (0.6 of the model's width from its
// centre), or beyond the ground's edge (0.6 of the scene's width, which the ground fills:
// 0.2 of its half-width outside it, so all of it is seen at grazing angles and its edge
// nearest the light faces the light).
enum class Placement { over_ground, beyond_edge };

// Every case is held to cubemap's 0.3 % bound. Near the receiver's horizon the cube alone
// cannot meet it (the horizon on a texel-row boundary, and wedge-shaped gaps under a model
// thinner than a texel in elevation: docs/reliability.md); the horizon band
// (lib/shadow/horizon_band.hpp) resamples that band of directions with rows near h / R.
constexpr double kBound = 0.003;

// The model on the ground and a point light `height` above the ground, placed as `placement` says.
Scene near_light_scene(const char* asset, Placement placement, double height) {
    Scene scene = model_on_ground(asset, "near");
    glm::dvec3 light;
    if (placement == Placement::beyond_edge) {
        const antumbra::host::Bounds b = scene.bounds();
        light = glm::dvec3(b.center().x + 0.6 * (b.max.x - b.min.x), height, b.center().z + 0.2 * (b.max.z - b.min.z));
    } else {
        Scene alone;  // the model's own extent (model_on_ground centres it on the origin)
        antumbra::host::load_gltf(antumbra::host::asset_path(asset), alone);
        const antumbra::host::Bounds m = alone.bounds();
        light = glm::dvec3(0.6 * (m.max.x - m.min.x), height, 0.2 * (m.max.z - m.min.z));
    }
    scene.lights = {point_light(light)};
    return scene;
}

// The whole scene turned by `turn` about the origin: instances and lights, so the ground is
// a receiver aligned with no axis and the light keeps its height above it.
void turn_scene(Scene& scene, const glm::dmat4& turn) {
    for (auto& inst : scene.instances) inst.model = turn * inst.model;
    for (antumbra_light_desc& l : scene.lights) {
        const glm::dvec3 p = glm::dvec3(turn * glm::dvec4(l.position[0], l.position[1], l.position[2], 1.0));
        for (int a = 0; a < 3; ++a) l.position[a] = p[a];
    }
}

// Dots: compared pixels of the ground that the reference lights and the technique shadows,
// with no compared pixel the reference shadows within 2 pixels, so they lie on no shadow
// edge and in no lit sliver inside a shadow (where a mask may differ by a pixel: the
// teapot's shadow at 1e-4 has such slivers one or two pixels wide). With volumes they are where side quads
// that should cancel did not, or where one ties with the ground in depth.
uint64_t count_dots(const Comparison& c, int ground) {
    namespace ref = antumbra::reference;
    const Frame& f = c.frame;
    const ref::RasterSurfaces raster = raster_surfaces(f);
    auto compared = [&](int x, int y) {
        return x >= 0 && y >= 0 && x < f.width && y < f.height &&
               ref::compared_as(c.reference, &raster, f.index(x, y)) == ref::ComparedAs::compared;
    };
    uint64_t dots = 0;
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) {
            const size_t i = f.index(x, y);
            if (!compared(x, y) || f.instance[i] != ground) continue;
            if (c.reference.value[i] < 0.5f || f.visibility[i] >= 0.5f) continue;
            bool on_shadow_edge = false;
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx)
                    if (compared(x + dx, y + dy) && c.reference.value[f.index(x + dx, y + dy)] < 0.5f)
                        on_shadow_edge = true;
            dots += !on_shadow_edge;
        }
    return dots;
}

// The ground of `scene` (its last instance) re-tessellated: 24 x 24 cells with jittered
// interior vertices and alternating diagonals, so its shared edges run in every direction and
// its triangles are irregular (the default ground is a regular 8 x 8 grid).
void make_ground_irregular(Scene& scene) {
    antumbra::host::Mesh& ground = scene.meshes.at(scene.instances.back().mesh);
    float half = 0.0f;
    for (size_t i = 0; i < ground.positions.size(); i += 3) half = std::max(half, ground.positions[i]);
    constexpr int n = 24;
    const double cell = 2.0 * half / n;
    antumbra::host::Mesh m = antumbra::host::make_plane(half, n);
    for (int j = 1; j < n; ++j)
        for (int i = 1; i < n; ++i) {
            const size_t v = 3 * size_t(j * (n + 1) + i);
            // A fixed pseudo-random offset within +-0.35 of a cell per axis.
            const double u = std::fmod(std::sin(12.9898 * i + 78.233 * j) * 43758.5453, 1.0);
            const double w = std::fmod(std::sin(39.3468 * i + 11.135 * j) * 24634.6345, 1.0);
            m.positions[v] += float(0.35 * cell * u);
            m.positions[v + 2] += float(0.35 * cell * w);
        }
    m.indices.clear();
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const uint32_t a = uint32_t(j * (n + 1) + i), b = a + 1, c = a + uint32_t(n + 1), d = c + 1;
            if ((i + j) % 2 == 0)
                m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
            else
                m.indices.insert(m.indices.end(), {a, c, d, a, d, b});  // the other diagonal, still facing +y
        }
    m.name = ground.name;
    ground = m;
}

}  // namespace

TEST_CASE("near light: a point light 1e-4 to 1 above a large receiver, cubemap at its defaults and volumes",
          "[accuracy][cubemap][volumes][near-light]") {
    struct Model {
        const char* asset;
        const char* name;
    };
    for (const Placement placement : {Placement::over_ground, Placement::beyond_edge})
    for (const Model& model : {Model{"spot/spot.glb", "spot"}, Model{"simple/teapot.glb", "teapot"},
                               Model{"bunny_closed_144k/bunny_closed_144k.glb", "bunny"}}) {
        for (double height : {1e-4, 1e-3, 1e-2, 0.1, 1.0}) {
            Scene scene = near_light_scene(model.asset, placement, height);
            ReferenceWorld rw(scene);
            const char* where = placement == Placement::over_ground ? "over" : "beyond";
            char name[64];
            std::snprintf(name, sizeof name, "near_%s_%s_%g", where, model.name, height);
            Technique cube("cubemap");
            const Totals c = measure_views(rw, cube, std::string(name) + "_cube");
            Technique volumes("volumes");
            const Totals v = measure_views(rw, volumes, std::string(name) + "_volumes");
            INFO(model.name << ", light " << height << " above the ground, " << where << ": cubemap "
                            << c.misclassified << " of " << c.compared << " ("
                            << 100.0 * double(c.misclassified) / double(c.compared) << " %, " << c.false_shadow
                            << " falsely shadowed, " << c.off_edges << " off " << c.edges << " edge pixels); volumes "
                            << v.misclassified << " (" << v.false_shadow << " falsely shadowed, " << v.off_edges
                            << " off edges)");
            REQUIRE(c.shadowed > 100);
            CHECK(double(c.misclassified) < kBound * double(c.compared));
            // Volumes (silhouettes, the default) are exact up to depth ties. At 1e-4 beyond the
            // edge, the side quad of the ground's own edge nearest the light lies within
            // 1e-4 / 0.8 rad below the ground, closer than depth can resolve, and leaves dotted
            // lines near that edge (docs/reliability.md); elsewhere almost nothing.
            if (height >= 1e-3 || placement == Placement::over_ground)
                CHECK(v.off_edges <= 4e-4 * double(v.compared));
            else
                CHECK(v.false_shadow <= 1.5e-3 * double(v.compared));
        }
    }
}

// The per-triangle volumes' dotted lines (issue 17). Every interior edge of the ground carries
// two opposite side quads, one from each triangle on it, and with a light just above the
// ground both lie within depth precision of the ground over their whole length, so any
// difference in how the two are clipped or set up shows as a +-1 count: a dot of false shadow
// on the ground far from any shadow edge (304 to 1,083 of about 59,000 compared pixels at 1e-4
// beyond the edge when the reversed quad swapped two corners). Built from one canonical corner
// order they are the same primitive and cancel exactly. Over the ground no boundary edge faces
// the light, so there must be no dot at all. Beyond the edge, the ground's own boundary edge
// nearest the light has a single side quad just under the whole ground, a depth tie no
// construction removes (docs/reliability.md): both constructions are held to the bound the
// first test holds silhouettes to there. Over the ground the case is also run on an
// irregular re-tessellation of the ground, so the check is not tied to one grid.
TEST_CASE("near light: per-triangle and silhouette volumes leave no dotted lines on a tessellated receiver",
          "[accuracy][volumes][near-light][dots]") {
    for (const Placement placement : {Placement::over_ground, Placement::beyond_edge})
    for (const bool irregular : {false, true})
    for (const char* asset : {"spot/spot.glb", "simple/teapot.glb", "bunny_closed_144k/bunny_closed_144k.glb"})
    for (double height : {1e-4, 1e-3, 1e-2}) {
        if (irregular && placement != Placement::over_ground) continue;
        Scene scene = near_light_scene(asset, placement, height);
        if (irregular) make_ground_irregular(scene);
        const int ground = int(scene.instances.size()) - 1;
        ReferenceWorld rw(scene);
        for (int construction : {0, 1}) {
            Technique volumes("volumes");
            volumes.set("construction", construction);
            uint64_t dots = 0, compared = 0;
            for (const Camera& cam : antumbra::host::standard_views(rw.scene().bounds(), kImage, kImage)) {
                const Comparison c = rw.compare(volumes, 0, cam);
                dots += count_dots(c, ground);
                compared += c.accuracy.hard.compared;
            }
            INFO(asset << ", light " << height << (placement == Placement::over_ground ? " over the ground" : " beyond the edge")
                       << (irregular ? " (irregular ground)" : "") << ", " << (construction == 0 ? "per-triangle" : "silhouette") << ": " << dots << " dots of "
                       << compared << " compared pixels");
            if (placement == Placement::over_ground)
                CHECK(dots == 0);
            else
                CHECK(double(dots) <= 1.5e-3 * double(compared));
        }
    }
}

// The class beyond the scenes above: a shipped model they do not use (the torus, lying on the
// ground: a wedge-shaped gap runs all round under its tube, the shape that defeats the cube
// alone), and the teapot's scene turned so the ground is aligned with no axis (the band is
// built around the receiver's own normal, found from its triangles, not around y). Cubemap
// at its defaults, held to the same bound.
TEST_CASE("near light: an unseen model and a tilted receiver, cubemap at its defaults",
          "[accuracy][cubemap][near-light][near-light-unseen]") {
    struct Case {
        const char* asset;
        const char* name;
        bool tilted;
    };
    // About the axis (1, 0.4, 0.7) by 27 degrees: no face of the cube is parallel to the ground.
    const glm::dmat4 turn = glm::rotate(glm::dmat4(1.0), glm::radians(27.0), glm::normalize(glm::dvec3(1.0, 0.4, 0.7)));
    for (const Case& k : {Case{"simple/torus.glb", "torus", false}, Case{"simple/suzanne.glb", "suzanne", false},
                          Case{"simple/teapot.glb", "teapot", true},
                          Case{"bunny_closed_144k/bunny_closed_144k.glb", "bunny", true}})
        for (double height : {1e-4, 1e-3, 1e-2}) {
            Scene scene = near_light_scene(k.asset, Placement::over_ground, height);
            if (k.tilted) turn_scene(scene, turn);
            ReferenceWorld rw(scene);
            char name[64];
            std::snprintf(name, sizeof name, "near_%s%s_%g", k.name, k.tilted ? "_tilted" : "", height);
            Technique cube("cubemap");
            const Totals c = measure_views(rw, cube, std::string(name) + "_cube");
            INFO(k.name << (k.tilted ? " on a tilted ground" : "") << ", light " << height << " above it: cubemap "
                        << c.misclassified << " of " << c.compared << " ("
                        << 100.0 * double(c.misclassified) / double(c.compared) << " %, " << c.false_shadow
                        << " falsely shadowed)");
            REQUIRE(c.shadowed > 100);
            CHECK(double(c.misclassified) < kBound * double(c.compared));
        }
}

namespace {

// The horizon-band passes a render issued (lib/shadow/horizon_band.hpp names them).
int band_passes(const antumbra_stats& stats) {
    int n = 0;
    for (uint32_t i = 0; i < std::min<uint32_t>(stats.pass_count, ANTUMBRA_MAX_PASSES); ++i)
        n += std::string(stats.passes[i].name).rfind("horizon_band_", 0) == 0;
    return n;
}

}  // namespace

// Only a light near a receiver pays for the band: its four passes and 4 x 1024 x 257 texels
// (depth32f) beside the cube's 6 x 1024^2; a light 1 above the same ground, none. The render
// that draws it leaves the host's GL state as it was (its texture unit, framebuffer,
// viewport and scissor state are inside the call's state scope).
TEST_CASE("near light: the horizon band is drawn only for a light near a receiver, and leaves the host's GL state",
          "[cubemap][near-light][horizon-band]") {
    constexpr uint64_t kCube = 6ull * 1024 * 1024 * 4, kBand = 4ull * 1024 * 257 * 4;
    const glm::dmat4 turn = glm::rotate(glm::dmat4(1.0), glm::radians(27.0), glm::normalize(glm::dvec3(1.0, 0.4, 0.7)));
    struct Case {
        double height;
        bool tilted;
        bool band;
    };
    for (const Case& k : {Case{1e-3, false, true}, Case{1e-3, true, true}, Case{1.0, false, false}}) {
        Scene scene = near_light_scene("simple/teapot.glb", Placement::over_ground, k.height);
        if (k.tilted) turn_scene(scene, turn);
        World world(scene);
        Technique cube("cubemap");
        RenderOptions options;
        options.check_state = true;
        const Camera cam = antumbra::host::standard_views(world.scene().bounds(), 128, 128).front();
        const Frame f = render(world, cube, world.light(0), cam, options);
        INFO("light " << k.height << (k.tilted ? " above a tilted ground" : " above the ground") << ": "
                      << band_passes(f.stats) << " band passes, " << f.stats.gpu_memory_bytes << " bytes");
        CHECK(band_passes(f.stats) == (k.band ? 4 : 0));
        // And the split resolve's depth buffer, 2 bytes a pixel of the 128x128 viewport.
        CHECK(f.stats.gpu_memory_bytes == kCube + (k.band ? kBand : 0) + 128ull * 128 * 2);
        for (const std::string& change : f.state_changes) FAIL_CHECK("GL state changed: " << change);
    }
}

// A batch (antumbra.light_batch/1) with lights near the ground and two far above it writes,
// per light, exactly its single render's mask: the batch's program has no band, so a light
// with one is resolved by the single render's program (over the whole viewport, or over
// its reach when it has a range), and the others by the batch's (with ranges: the light
// list reading the batch's cube-map array).
TEST_CASE("near light: a batch with horizon-band lights writes each light's single mask", "[cubemap][near-light][horizon-band][batch]") {
    Scene scene = near_light_scene("simple/teapot.glb", Placement::over_ground, 1e-3);
    const glm::dvec3 near(scene.lights[0].position[0], scene.lights[0].position[1], scene.lights[0].position[2]);
    // Unlimited ranges (the full-screen draw per 8), then ranges (the per-pixel light list
    // from the batch's cube-map array, the band lights beside it resolved alone).
    const double range = GENERATE(0.0, 8.0);
    INFO("range " << range);
    scene.lights = {point_light(near, range), point_light(near + glm::dvec3(0.0, 1.0, 0.0), range),
                    point_light(near + glm::dvec3(0.5, 1.5, 0.0), range),
                    point_light(glm::dvec3(-near.x, 1e-4, near.z), 6.0)};
    World world(scene);
    const Camera cam = antumbra::host::standard_views(world.scene().bounds(), 128, 128).front();
    Technique batched("cubemap"), single("cubemap");
    std::vector<antumbra_light> lights;
    std::vector<Frame> singles;
    for (size_t li = 0; li < scene.lights.size(); ++li) {
        lights.push_back(world.light(li));
        singles.push_back(render(world, single, world.light(li), cam));
    }
    CHECK(band_passes(singles[0].stats) == 4);
    CHECK(band_passes(singles[1].stats) == 0);
    CHECK(band_passes(singles[2].stats) == 0);
    CHECK(band_passes(singles[3].stats) == 4);
    const std::vector<size_t> differ = batch_differs_from_singles(world, batched, lights, cam, singles);
    for (size_t l = 0; l < lights.size(); ++l) {
        INFO("light " << l);
        CHECK(differ[l] == 0);
    }
}
