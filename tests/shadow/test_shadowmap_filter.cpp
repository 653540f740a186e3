// Filtered shadow edges: across the straight shadow edge of a wall, every PCF kernel goes
// from 1 to 0 monotonically through fractional values, wider for larger kernels; Poisson
// is fractional and monotone after smoothing its per-pixel rotation noise; nothing is NaN.
#include <catch2/catch.hpp>

#include "harness.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

using namespace shadowtest;

namespace {

// A wall along z at x = 0, 1 tall, lit at 45 degrees from +x: its top edge throws a straight
// shadow edge on the ground at x = -1.05 (shadow for x > -1.05). The camera looks straight
// down at the edge with screen x along world x.
struct WallEdge {
    Scene scene;
    Camera camera;
    WallEdge() {
        const uint32_t plane = scene.add_mesh(antumbra::host::make_plane(3.0, 4));
        scene.add_instance(plane, glm::dmat4(1.0), glm::vec3(0.8f), "ground");
        const uint32_t wall = scene.add_mesh(antumbra::host::make_box(glm::dvec3(0.05, 0.5, 2.0)));
        scene.add_instance(wall, glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, 0.5, 0.0)), glm::vec3(0.7f), "wall");
        scene.lights.push_back(directional_light({-1.0, -1.0, 0.0}));
        camera = look_camera({-1.05, 1.2, 0.0}, {-1.05, 0.0, 0.0}, 128, 0.8, 0.05, 10.0, {0, 0, -1});
    }
};

struct EdgeProfile {
    size_t nan = 0, out_of_range = 0, rises = 0, rows = 0;
    double max_rise = 0.0;
    double fractional_per_row = 0.0;  // pixels strictly between 0.02 and 0.98, per row
    bool ends_lit_and_shadowed = true;
};

// Walks each row left to right (towards the wall: lit -> shadowed), after averaging
// `smooth` neighbouring pixels, and counts where the value goes up.
EdgeProfile profile(const Frame& f, int smooth) {
    EdgeProfile p;
    size_t fractional = 0;
    for (int y = 8; y < f.height - 8; ++y) {
        ++p.rows;
        std::vector<double> row;
        for (int x = 0; x < f.width; ++x) {
            const float v = f.visibility[f.index(x, y)];
            p.nan += std::isnan(v);
            p.out_of_range += !(v >= 0.0f && v <= 1.0f);
            fractional += v > 0.02f && v < 0.98f;
            row.push_back(v);
        }
        std::vector<double> s;
        for (int x = 0; x + smooth <= f.width; ++x) {
            double sum = 0;
            for (int k = 0; k < smooth; ++k) sum += row[size_t(x + k)];
            s.push_back(sum / smooth);
        }
        for (size_t x = 1; x < s.size(); ++x) {
            const double rise = s[x] - s[x - 1];
            if (rise > 1e-4) ++p.rises;
            p.max_rise = std::max(p.max_rise, rise);
        }
        if (!(row.front() > 0.999 && row.back() < 0.001)) p.ends_lit_and_shadowed = false;
    }
    p.fractional_per_row = double(fractional) / double(p.rows);
    return p;
}

}  // namespace

TEST_CASE("PCF kernels are fractional and monotone across a shadow edge, wider for larger kernels",
          "[shadowmap][filter]") {
    WallEdge w;
    World world(w.scene);
    double previous_width = 0.0;
    const char* names[] = {"none", "pcf3", "pcf5", "pcf7", "pcf9", "pcf13"};
    for (int filter = 0; filter <= 5; ++filter) {
        INFO("filter " << names[filter]);
        Technique t("shadowmap");
        t.set("filter", filter).set("resolution", 128);
        const Frame f = render(world, t, world.light(), w.camera);
        save_mask(std::string("edge_") + names[filter], f);
        const EdgeProfile p = profile(f, 1);
        INFO("rises " << p.rises << " (largest " << p.max_rise << "), fractional pixels per row "
                      << p.fractional_per_row);
        CHECK(p.nan == 0);
        CHECK(p.out_of_range == 0);
        CHECK(p.ends_lit_and_shadowed);
        CHECK(p.rises == 0);
        CHECK(p.fractional_per_row >= 1.0);
        CHECK(p.fractional_per_row > previous_width);
        previous_width = p.fractional_per_row;
    }
}

TEST_CASE("the Poisson disc is fractional across a shadow edge and monotone once its noise is averaged",
          "[shadowmap][filter]") {
    WallEdge w;
    World world(w.scene);
    Technique t("shadowmap");
    t.set("filter", 6).set("resolution", 128).set("filter_radius", 3.0).set("poisson_samples", 24);
    const Frame f = render(world, t, world.light(), w.camera);
    save_mask("edge_poisson", f);
    const EdgeProfile raw = profile(f, 1), smooth = profile(f, 9);
    INFO("raw rises " << raw.rises << ", smoothed rises " << smooth.rises << " (largest " << smooth.max_rise
                      << "), fractional per row " << raw.fractional_per_row);
    CHECK(raw.nan == 0);
    CHECK(raw.out_of_range == 0);
    CHECK(raw.ends_lit_and_shadowed);
    CHECK(raw.fractional_per_row >= 3.0);
    CHECK(smooth.max_rise < 0.05);
}
