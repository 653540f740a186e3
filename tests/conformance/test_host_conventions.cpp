// The host-convention matrix: the same scene and light rendered under every host convention
// the ABI accepts (reversed-Z with an infinite far plane, each depth format, a viewport
// inside a larger target, normals in either encoding or none, the world far from the
// origin, and all of an engine's choices at once), each compared with the plugin's own
// render under the default convention. Any plugin, driven through the public ABI only.
// Set ANTUMBRA_CONVENTIONS_REPORT=1 to print every variant's figures.
#include <catch2/catch.hpp>

#include "convention_host.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace conformance;

namespace {

struct Difference {
    double misclassified = 0.0;  // fraction of pixels on the other side of 0.5
    double mae = 0.0;            // mean absolute difference
    size_t not_finite = 0, out_of_range = 0;
};

Difference compare(const std::vector<float>& variant, const std::vector<float>& reference) {
    Difference d;
    size_t flipped = 0;
    double sum = 0.0;
    for (size_t i = 0; i < variant.size(); ++i) {
        const float v = variant[i], r = reference[i];
        if (!std::isfinite(v)) {
            ++d.not_finite;
            continue;
        }
        d.out_of_range += !(v >= 0.0f && v <= 1.0f);
        flipped += (v >= 0.5f) != (r >= 0.5f);
        sum += std::fabs(double(v) - double(r));
    }
    d.misclassified = double(flipped) / double(variant.size());
    d.mae = sum / double(variant.size());
    return d;
}

// What a variant may differ by, and why (docs/reliability.md, "The host-convention matrix").
struct Tolerance {
    double misclassified;  // binary masks
    double mae;            // fractional visibility and AO
};

struct Variant {
    HostConvention convention;
    Tolerance tolerance;
    bool needs_normal_use = false;  // only for techniques that read host normals
};

// The world offset of the far-from-origin variants: 1e4-1e5 units on every axis, not round.
const glm::dvec3 kFarAway(73104.25, 11017.5, -58933.75);

// A world far from the origin: the library forms camera- and light-relative products in
// double, so precision is not what moves pixels. A directional map fitted to the view
// snaps its start to whole texels in world space, so the offset shifts the texel grid's
// phase against the scene: at the origin, moving everything by 0.0123 units changes
// shadowmap's directional mask as much as 1e5 units do (MAE 2.3e-4 with its default
// bias, 2.4e-3 with bias_mode constant, whose acne follows the grid). Spot and point maps
// (not snapped) come out identical.
const Tolerance kFarFromOrigin{0.001, 0.004};

// What a modern engine hands over at once.
HostConvention engine_convention() {
    HostConvention c;
    c.name = "an engine's choices together: reversed-Z, infinite far, D32F, offset viewport, far from origin";
    c.depth_range = ANTUMBRA_DEPTH_ZERO_TO_ONE;
    c.infinite_far = true;
    c.depth_format = GL_DEPTH_COMPONENT32F;
    c.viewport_x = 37;
    c.viewport_y = 21;
    c.world_offset = kFarAway;
    return c;
}

std::vector<Variant> variants() {
    // In pixels of the 160x120 view (1 pixel = 0.0052 %). Where the host hands over the same
    // numbers in another form (reversed-Z, 32-bit float or depth-only 24-bit depth, a
    // viewport elsewhere in the target, the unsigned normal encoding at 10 bits), only
    // pixels whose depth test is a tie may move: a few pixels and MAE 2e-4. The largest
    // seen was 1 pixel and MAE 5e-5; a plugin decoding unsigned normals as signed moves
    // 6-17 pixels and MAE 5e-4 to 8e-4 (docs/reliability.md). Positions rebuilt from 16-bit
    // depth, or normals rebuilt from depth, move pixels inside the technique's own bias
    // band (seen: 9 pixels, MAE 1e-3; 1 pixel, MAE 9e-5). A world far away: kFarFromOrigin.
    const Tolerance same{0.0003, 0.0002};
    const Tolerance rebuilt_normals{0.001, 0.0005};
    const Tolerance far_from_origin = kFarFromOrigin;
    const Tolerance coarse_depth{0.003, 0.004};
    std::vector<Variant> v;
    auto add = [&](HostConvention c, Tolerance t, bool normals = false) { v.push_back({std::move(c), t, normals}); };
    HostConvention c;
    c.name = "reversed-Z, ZERO_TO_ONE, infinite far plane";
    c.depth_range = ANTUMBRA_DEPTH_ZERO_TO_ONE;
    c.infinite_far = true;
    add(c, same);
    c = {};
    c.name = "GL_DEPTH32F_STENCIL8";
    c.depth_format = GL_DEPTH32F_STENCIL8;
    add(c, same);
    c.name = "GL_DEPTH_COMPONENT32F";
    c.depth_format = GL_DEPTH_COMPONENT32F;
    add(c, same);
    c.name = "GL_DEPTH_COMPONENT24";
    c.depth_format = GL_DEPTH_COMPONENT24;
    add(c, same);
    c.name = "GL_DEPTH_COMPONENT16";
    c.depth_format = GL_DEPTH_COMPONENT16;
    add(c, coarse_depth);
    c = {};
    c.name = "viewport at (37, 21) inside a 208x148 target";
    c.viewport_x = 37;
    c.viewport_y = 21;
    add(c, same);
    c = {};
    c.name = "normals ANTUMBRA_NORMALS_UNSIGNED in RGB10_A2";
    c.normals = NormalInput::kUnsigned;
    add(c, same, true);
    c.name = "no normals given";
    c.normals = NormalInput::kNone;
    add(c, rebuilt_normals, true);
    c = {};
    c.name = "scene, lights and camera moved by (73104, 11018, -58934)";
    c.world_offset = kFarAway;
    add(c, far_from_origin);
    add(engine_convention(), far_from_origin);
    return v;
}

}  // namespace

TEST_CASE("every host convention gives the default convention's output", "[conventions]") {
    Fixture& f = Fixture::get();
    ConventionHost& host = ConventionHost::get();
    const bool report = std::getenv("ANTUMBRA_CONVENTIONS_REPORT") != nullptr;
    const bool fractional = (f.info().flags & ANTUMBRA_TECHNIQUE_FRACTIONAL) != 0 || f.is_ao();
    const uint32_t normal_flags = ANTUMBRA_TECHNIQUE_USES_NORMALS | ANTUMBRA_TECHNIQUE_NEEDS_NORMALS;
    std::vector<antumbra_light_type> types = f.supported_light_types();
    if (f.is_ao()) types = {ANTUMBRA_LIGHT_NONE};
    for (antumbra_light_type type : types) {
        const char* light = type == ANTUMBRA_LIGHT_NONE ? "none" : antumbra::host::light_type_name(type);
        INFO("light " << light);
        const ConventionResult base = host.render(HostConvention{"default"}, type);
        INFO(base.message);
        REQUIRE(base.status == ANTUMBRA_OK);
        const Difference self = compare(base.mask, base.mask);
        CHECK(self.not_finite == 0);
        CHECK(self.out_of_range == 0);
        for (const Variant& v : variants()) {
            if (v.needs_normal_use && !(f.info().flags & normal_flags)) continue;
            if (v.convention.normals == NormalInput::kNone && (f.info().flags & ANTUMBRA_TECHNIQUE_NEEDS_NORMALS))
                continue;
            INFO("convention: " << v.convention.name);
            const ConventionResult r = host.render(v.convention, type);
            INFO(r.message);
            REQUIRE(r.status == ANTUMBRA_OK);
            for (const std::string& s : r.state_changes) FAIL_CHECK("GL state changed: " << s);
            for (const std::string& e : r.gl_errors) FAIL_CHECK("GL error: " << e);
            CHECK(r.written_outside == 0);
            const Difference d = compare(r.mask, base.mask);
            if (report)
                std::printf("conventions %s %s | %s: misclassified %.5f%% MAE %.6f\n", f.info().name, light,
                            v.convention.name.c_str(), d.misclassified * 100.0, d.mae);
            CHECK(d.not_finite == 0);
            CHECK(d.out_of_range == 0);
            if (fractional)
                CHECK(d.mae <= v.tolerance.mae);
            else
                CHECK(d.misclassified <= v.tolerance.misclassified);
        }
    }
}

TEST_CASE("under every setting, an engine's conventions give the default convention's output",
          "[conventions][params]") {
    // Every value of every BOOL and ENUM parameter the plugin declares (a filter, a
    // counting method, a sampling pattern may each read the host's targets their own way),
    // with the engine's conventions at once, against the same setting's default-convention
    // render.
    Fixture& f = Fixture::get();
    ConventionHost& host = ConventionHost::get();
    const bool fractional = (f.info().flags & ANTUMBRA_TECHNIQUE_FRACTIONAL) != 0 || f.is_ao();
    const antumbra_light_type type = f.is_ao() ? antumbra_light_type(ANTUMBRA_LIGHT_NONE) : f.supported_light_types().at(0);
    const HostConvention engine = engine_convention();
    size_t settings = 0;
    for (uint32_t i = 0; i < f.info().param_count; ++i) {
        antumbra_param_info p{};
        p.struct_size = sizeof p;
        REQUIRE(antumbra_plugin_get_param_info(f.plugin(), i, &p) == ANTUMBRA_OK);
        if (p.type != ANTUMBRA_PARAM_BOOL && p.type != ANTUMBRA_PARAM_ENUM) continue;
        if (p.flags & ANTUMBRA_PARAM_DEBUG_VIEW) continue;  // not the declared output kind
        for (double value = p.min_value; value <= p.max_value; value += 1.0) {
            if (value == p.default_value) continue;
            INFO(p.name << " = " << value);
            const std::vector<std::pair<uint32_t, double>> params{{p.id, value}};
            const ConventionResult base = host.render(HostConvention{"default"}, type, params);
            const ConventionResult r = host.render(engine, type, params);
            INFO(base.message << " / " << r.message);
            REQUIRE(base.status == ANTUMBRA_OK);
            REQUIRE(r.status == ANTUMBRA_OK);
            ++settings;
            for (const std::string& s : r.state_changes) FAIL_CHECK("GL state changed: " << s);
            for (const std::string& e : r.gl_errors) FAIL_CHECK("GL error: " << e);
            CHECK(r.written_outside == 0);
            const Difference d = compare(r.mask, base.mask);
            if (std::getenv("ANTUMBRA_CONVENTIONS_REPORT"))
                std::printf("conventions %s %s=%g | engine: misclassified %.5f%% MAE %.6f\n", f.info().name, p.name,
                            value, d.misclassified * 100.0, d.mae);
            CHECK(d.not_finite == 0);
            CHECK(d.out_of_range == 0);
            if (fractional)
                CHECK(d.mae <= kFarFromOrigin.mae);
            else
                CHECK(d.misclassified <= kFarFromOrigin.misclassified);
        }
    }
    INFO(settings << " settings");
    SUCCEED();
}
