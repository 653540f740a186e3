// The split resolve of arealight and pcss (plugin/screen_split.hpp): the sort pass writes
// what each resolve decides before reading its maps (the background, a light seen whole
// out of every caster's reach, the back of a rect or disc, beyond the range) and the
// resolve runs only on the other pixels. The mask must be the unsplit one bit for bit
// (screen_split 0): arealight fixed, and adaptive (not split: its classify pass runs
// whole, and the parameter must not change it either), pcss, for rect, disc and sphere
// lights, with and without range and host normals; the host's GL state is unchanged.
#include "harness.hpp"
#include "scenes.hpp"

#include <catch2/catch.hpp>

#include <cstring>
#include <string>

using namespace shadowtest;

namespace {

Scene spot_under(antumbra_light_type type, double range) {
    Scene s = model_on_ground("spot/spot.glb", "spot");
    antumbra_light_desc light = antumbra::host::area_light_for(s.bounds(), type);
    light.size[0] *= 2.0;
    light.size[1] *= 2.0;
    light.range = range;
    s.lights = {light};
    return s;
}

uint32_t resolve_draws(const Frame& f) {
    uint32_t n = 0;
    for (uint32_t p = 0; p < f.stats.pass_count && p < ANTUMBRA_MAX_PASSES; ++p) {
        const std::string name = f.stats.passes[p].name;
        if (name == "resolve" || name == "classify") n += f.stats.passes[p].draw_calls;
    }
    return n;
}

}  // namespace

TEST_CASE("arealight and pcss split resolves write the unsplit masks bit for bit", "[screen_split]") {
    struct Config {
        const char* plugin;
        int samples;
        int adaptive;
    };
    const Config configs[] = {{"arealight", 16, 0}, {"arealight", 64, 1}, {"pcss", 0, 0}};
    int split_draws_seen = 0;
    for (antumbra_light_type type : {ANTUMBRA_LIGHT_AREA_RECT, ANTUMBRA_LIGHT_AREA_DISC, ANTUMBRA_LIGHT_AREA_SPHERE}) {
        for (double range : {0.0, 2.5}) {
            World world(spot_under(type, range));
            const Camera camera = antumbra::host::standard_views(world.scene().bounds(), 96, 96).front();
            for (const Config& c : configs) {
                for (bool normals : {true, false}) {
                    INFO(c.plugin << " samples " << c.samples << " adaptive " << c.adaptive << ", light type " << type
                                  << ", range " << range << (normals ? "" : ", no host normals"));
                    Technique split(c.plugin), whole(c.plugin);
                    for (Technique* t : {&split, &whole}) {
                        t->set("resolution", 256);
                        if (c.samples) t->set("samples", c.samples).set("adaptive", c.adaptive);
                    }
                    whole.set("screen_split", 0);
                    RenderOptions options;
                    options.check_state = true;
                    options.with_normals = normals;
                    const Frame a = render(world, split, world.light(0), camera, options);
                    const Frame b = render(world, whole, world.light(0), camera, options);
                    REQUIRE(a.visibility.size() == b.visibility.size());
                    size_t differ = 0;
                    for (size_t i = 0; i < a.visibility.size(); ++i)
                        differ += std::memcmp(&a.visibility[i], &b.visibility[i], sizeof(float)) != 0;
                    CHECK(differ == 0);
                    CHECK(a.state_changes.empty());
                    if (resolve_draws(a) == resolve_draws(b) + 1) ++split_draws_seen;
                }
            }
        }
    }
    // The test means something: the split ran (one sort draw more) wherever it applies,
    // arealight fixed and pcss (24 renders; pcss without a map is not split).
    CHECK(split_draws_seen >= 20);
}
