// Rule 4: parameters are data. Every declared default lies in its range, get returns it,
// values outside the range (or of the wrong kind) are refused and leave the value as it
// was, and every value a benchmark is told to sweep renders.
#include <catch2/catch.hpp>

#include "fixture.hpp"

#include <cmath>
#include <limits>

using namespace conformance;

namespace {
std::vector<antumbra_param_info> params() {
    Fixture& f = Fixture::get();
    std::vector<antumbra_param_info> out;
    for (uint32_t i = 0; i < f.info().param_count; ++i) {
        antumbra_param_info p{};
        p.struct_size = sizeof p;
        REQUIRE(antumbra_plugin_get_param_info(f.plugin(), i, &p) == ANTUMBRA_OK);
        out.push_back(p);
    }
    return out;
}
}  // namespace

TEST_CASE("every parameter's default is inside its range and is what get returns", "[params]") {
    Technique t;
    for (const antumbra_param_info& p : params()) {
        INFO("parameter " << p.name);
        CHECK(p.min_value <= p.default_value);
        CHECK(p.default_value <= p.max_value);
        double v = -1;
        REQUIRE(antumbra_technique_get_param(t.get(), p.id, &v) == ANTUMBRA_OK);
        CHECK(v == p.default_value);
        uint32_t id = 0;
        CHECK(antumbra_plugin_find_param(Fixture::get().plugin(), p.name, &id) == ANTUMBRA_OK);
        CHECK(id == p.id);
        if (p.type == ANTUMBRA_PARAM_ENUM) {
            REQUIRE(p.enum_count > 0);
            for (uint32_t k = 0; k < p.enum_count; ++k) CHECK(std::string(p.enum_labels[k]).size() > 0);
        }
    }
}

TEST_CASE("out-of-range and malformed parameter values are refused and change nothing", "[params]") {
    Fixture& f = Fixture::get();
    Technique t;
    for (const antumbra_param_info& p : params()) {
        INFO("parameter " << p.name);
        const double span = p.max_value - p.min_value;
        const double step = p.type == ANTUMBRA_PARAM_FLOAT ? std::max(span * 1e-3, 1e-6) : 1.0;
        struct Bad { double value; antumbra_status expected; };
        std::vector<Bad> bad = {{p.min_value - step, ANTUMBRA_ERROR_OUT_OF_RANGE},
                                {p.max_value + step, ANTUMBRA_ERROR_OUT_OF_RANGE},
                                {std::numeric_limits<double>::quiet_NaN(), ANTUMBRA_ERROR_INVALID_ARGUMENT},
                                {std::numeric_limits<double>::infinity(), ANTUMBRA_ERROR_INVALID_ARGUMENT}};
        if (p.type != ANTUMBRA_PARAM_FLOAT && p.max_value > p.min_value)
            bad.push_back({p.min_value + 0.5, ANTUMBRA_ERROR_INVALID_ARGUMENT});
        for (const Bad& b : bad) {
            INFO("value " << b.value);
            const antumbra_status st = antumbra_technique_set_param(t.get(), p.id, b.value);
            CHECK(status_text(st) == status_text(b.expected));
            CHECK(std::string(antumbra_get_error_message(f.context())).find(p.name) != std::string::npos);
            double v = -1;
            REQUIRE(antumbra_technique_get_param(t.get(), p.id, &v) == ANTUMBRA_OK);
            CHECK(v == p.default_value);
        }
        // The ends of the range are accepted and read back.
        for (double ok : {p.min_value, p.max_value, p.default_value}) {
            CHECK(antumbra_technique_set_param(t.get(), p.id, ok) == ANTUMBRA_OK);
            double v = -1;
            CHECK(antumbra_technique_get_param(t.get(), p.id, &v) == ANTUMBRA_OK);
            CHECK(v == ok);
        }
    }
    CHECK(antumbra_technique_set_param(t.get(), 0xDEADBEEFu, 1.0) == ANTUMBRA_ERROR_NOT_FOUND);
    double v = 0;
    CHECK(antumbra_technique_get_param(t.get(), 0xDEADBEEFu, &v) == ANTUMBRA_ERROR_NOT_FOUND);
    CHECK(antumbra_technique_get_param(t.get(), 0, nullptr) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
}

TEST_CASE("every sweep value renders valid output", "[params]") {
    Fixture& f = Fixture::get();
    for (const antumbra_param_info& p : params()) {
        for (uint32_t k = 0; k < p.sweep_count; ++k) {
            const double value = p.sweep_values[k];
            INFO("parameter " << p.name << " = " << value);
            Technique t;
            REQUIRE(antumbra_technique_set_param(t.get(), p.id, value) == ANTUMBRA_OK);
            const antumbra_light light = f.supported_lights().front();
            f.redraw_gbuffer();
            f.fill_output(-3.0f);
            antumbra_frame_desc frame = f.frame();
            const antumbra_status st = antumbra_technique_render(t.get(), f.scene(), light, &frame, nullptr);
            INFO(antumbra_get_error_message(f.context()));
            REQUIRE(st == ANTUMBRA_OK);
            const std::vector<float> out = f.read_output();
            const int* vp = f.viewport();
            size_t bad = 0;
            for (int y = vp[1]; y < vp[1] + vp[3]; ++y)
                for (int x = vp[0]; x < vp[0] + vp[2]; ++x) {
                    const float o = out[size_t(y) * size_t(f.gbuffer().width()) + size_t(x)];
                    bad += !(o >= 0.0f && o <= 1.0f);
                }
            CHECK(bad == 0);
            CHECK(f.drain_gl_errors().empty());
        }
    }
}
