// Acne and peter panning of the shadowmap plugin's default bias, against exact shadows of
// boxes and quads on a ground plane:
//  - acne: with light grazing the plane at 60, 75 and 85 degrees from its normal, no
//    pixel farther than 3 texels from every true shadow is shadowed;
//  - peter panning: a thin board or card standing on the plane; every ground pixel in its
//    true shadow more than 2 texels (measured in the map's plane) from its footprint, and
//    not within 2 texels of the shadow's outer edges, is shadowed.
// Each check is also run once with a bias it must catch (too small, too large).
#include <catch2/catch.hpp>

#include "analytic.hpp"
#include "harness.hpp"

#include "host/scene.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

using namespace shadowtest;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The light's direction for an angle from the plane's normal (+y) and an azimuth.
glm::dvec3 grazing_direction(double degrees_from_normal, double azimuth_degrees) {
    const double e = (90.0 - degrees_from_normal) * kPi / 180.0, a = azimuth_degrees * kPi / 180.0;
    return -glm::dvec3(std::cos(e) * std::cos(a), std::sin(e), std::cos(e) * std::sin(a));
}

struct BoxOnPlane {
    Scene scene;
    antumbra::shadow::Box box;
};

BoxOnPlane box_on_plane(const glm::dvec3& half, const antumbra_light_desc& light) {
    BoxOnPlane s;
    const uint32_t plane = s.scene.add_mesh(antumbra::host::make_plane(3.0, 8));
    s.scene.add_instance(plane, glm::dmat4(1.0), glm::vec3(0.8f), "ground");
    const uint32_t box = s.scene.add_mesh(antumbra::host::make_box(half));
    const glm::dvec3 centre(0.2, half.y, -0.1);
    s.scene.add_instance(box, glm::translate(glm::dmat4(1.0), centre), glm::vec3(0.7f), "box");
    s.box.min = centre - half;
    s.box.max = centre + half;
    s.scene.lights.push_back(light);
    return s;
}

struct AcneCount {
    size_t checked = 0, shadowed = 0, darkened = 0;
    double texel = 0;
};

// Ground pixels more than 3 texels from every true shadow: how many the technique shadows
// (< 0.5) or darkens (< 0.98).
AcneCount measure_acne(Technique& t, double angle, double azimuth) {
    const glm::dvec3 dir = grazing_direction(angle, azimuth);
    BoxOnPlane s = box_on_plane(glm::dvec3(0.25, 0.3, 0.2), directional_light(dir));
    World world(s.scene);
    const Camera cam = look_camera({1.5, 4.5, 3.5}, {0, 0, 0}, 192);
    const Frame f = render(world, t, world.light(), cam);
    save_mask("acne_" + std::to_string(int(angle)) + "_" + std::to_string(int(azimuth)), f);
    const auto fit = directional_fit(world, dir, cam, settings_of(t));
    AcneCount c;
    c.texel = std::max(fit.texel_x, fit.texel_y);
    Occluders occ;
    occ.boxes.push_back(s.box);
    const Occluders far_from_edges = occ.grown(3.0 * c.texel);
    for (size_t i = 0; i < f.visibility.size(); ++i) {
        if (f.instance[i] != 0) continue;  // ground pixels only
        if (blocked(far_from_edges, f.world[i], s.scene.lights[0])) continue;
        ++c.checked;
        c.shadowed += f.visibility[i] < 0.5f;
        c.darkened += f.visibility[i] < 0.98f;
    }
    return c;
}

struct PanningCount {
    size_t checked = 0, lit = 0;
    double worst_gap = 0, texel = 0;
};

// A thin caster standing on the ground, facing +z: a board (a closed box 0.04 thick) or a
// card (an open quad, cast from both sides). Thin casters are where a bias shows: along
// rays from the ground near a thick box, the box's own thickness lies between the light's
// first surface and the ground.
enum class Caster { board, card };

// Ground pixels in the caster's true shadow, more than 2 texels (in the map's plane) from
// its footprint and 2 texels inside the shadow's outer edges: how many the technique lights.
PanningCount measure_panning(Technique& t, double angle, Caster caster) {
    const glm::dvec3 dir = grazing_direction(angle, 70.0);  // towards -z mostly
    Scene scene;
    const uint32_t plane = scene.add_mesh(antumbra::host::make_plane(3.0, 8));
    scene.add_instance(plane, glm::dmat4(1.0), glm::vec3(0.8f), "ground");
    const double half_thick = caster == Caster::board ? 0.02 : 0.0;
    antumbra::shadow::Box box;
    box.min = glm::dvec3(-0.35, 0.0, 0.1 - half_thick);
    box.max = glm::dvec3(0.35, 0.6, 0.1 + half_thick);
    if (caster == Caster::board) {
        const uint32_t m = scene.add_mesh(antumbra::host::make_box(glm::dvec3(0.35, 0.3, half_thick)));
        scene.add_instance(m, glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, 0.3, 0.1)), glm::vec3(0.7f), "board");
    } else {
        // make_plane is y = 0 facing +y: turn it upright to face +z, 0.7 wide and 0.6 tall.
        glm::dmat4 m = glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, 0.3, 0.1));
        m = glm::rotate(m, kPi / 2, glm::dvec3(1, 0, 0));
        m = glm::scale(m, glm::dvec3(0.35 / 0.3, 1.0, 1.0));
        scene.add_instance(scene.add_mesh(antumbra::host::make_plane(0.3, 2)), m, glm::vec3(0.7f), "card");
    }
    scene.lights.push_back(directional_light(dir));
    World world(scene);
    const Camera cam = look_camera({0.9, 2.0, -1.7}, {0.0, 0.0, -0.5}, 224);
    const Frame f = render(world, t, world.light(), cam);
    save_mask(std::string("peter_panning_") + (caster == Caster::board ? "board_" : "card_") +
                  std::to_string(int(angle)), f);
    const auto fit = directional_fit(world, dir, cam, settings_of(t));
    PanningCount c;
    c.texel = std::max(fit.texel_x, fit.texel_y);
    // The footprint in the map's plane: distances there are in map texels.
    const glm::dmat3 rot = antumbra::shadow::light_rotation(dir);
    std::vector<glm::dvec2> footprint;
    for (const glm::dvec3& q : {glm::dvec3(box.min.x, 0, box.min.z), glm::dvec3(box.max.x, 0, box.min.z),
                                glm::dvec3(box.max.x, 0, box.max.z), glm::dvec3(box.min.x, 0, box.max.z)})
        footprint.push_back(glm::dvec2(rot * q));
    // Away from the shadow's outer edges: the ray meets the caster shrunk by 2 texels at
    // its sides and top (its bottom stays on the ground, where contact is tested).
    Occluders inner;
    antumbra::shadow::Box b = box;
    b.min.x += 2.0 * c.texel;
    b.max.x -= 2.0 * c.texel;
    b.max.y -= 2.0 * c.texel;
    inner.boxes.push_back(b);
    for (size_t i = 0; i < f.visibility.size(); ++i) {
        if (f.instance[i] != 0) continue;
        const glm::dvec3& p = f.world[i];
        if (!blocked(inner, p, scene.lights[0])) continue;
        const double gap = distance_to_convex(glm::dvec2(rot * p), footprint) / c.texel;
        if (gap <= 2.0) continue;
        ++c.checked;
        if (f.visibility[i] >= 0.5f) {
            ++c.lit;
            c.worst_gap = std::max(c.worst_gap, gap);
        }
    }
    return c;
}

}  // namespace

TEST_CASE("default bias: no acne on a plane lit at grazing angles", "[shadowmap][bias]") {
    for (double angle : {60.0, 75.0, 85.0}) {
        for (double azimuth : {20.0, 65.0}) {
            INFO("light " << angle << " degrees from the normal, azimuth " << azimuth);
            Technique t("shadowmap");
            const AcneCount c = measure_acne(t, angle, azimuth);
            INFO("texel " << c.texel << ", checked " << c.checked << ", shadowed " << c.shadowed << ", darkened "
                          << c.darkened);
            REQUIRE(c.checked > 10000);
            CHECK(c.shadowed == 0);
            CHECK(c.darkened <= c.checked / 1000);
        }
    }
}

TEST_CASE("the acne check sees acne when the bias is too small", "[shadowmap][bias]") {
    Technique t("shadowmap");
    t.set("bias_mode", 0).set("constant_bias", 0.0).set("filter", 0);  // constant mode, nothing added
    const AcneCount c = measure_acne(t, 75.0, 20.0);
    INFO("checked " << c.checked << ", shadowed " << c.shadowed);
    CHECK(c.shadowed > c.checked / 20);
}

TEST_CASE("default bias: shadows stay attached to a caster touching the receiver", "[shadowmap][bias]") {
    for (Caster caster : {Caster::board, Caster::card}) {
        for (double angle : {45.0, 70.0}) {
            INFO((caster == Caster::board ? "board" : "card") << ", light " << angle << " degrees from the normal");
            Technique t("shadowmap");
            const PanningCount c = measure_panning(t, angle, caster);
            INFO("texel " << c.texel << ", checked " << c.checked << ", lit " << c.lit << ", lit up to "
                          << c.worst_gap << " texels from the caster");
            REQUIRE(c.checked > 1000);
            CHECK(c.lit == 0);
        }
    }
}

TEST_CASE("the peter-panning check sees a detached shadow when the bias is too large", "[shadowmap][bias]") {
    Technique t("shadowmap");
    t.set("bias_mode", 0).set("constant_bias", 12.0);
    const PanningCount c = measure_panning(t, 45.0, Caster::card);
    INFO("checked " << c.checked << ", lit " << c.lit << ", up to " << c.worst_gap << " texels");
    CHECK(c.lit > 30);
    CHECK(c.worst_gap > 4.0);
}
