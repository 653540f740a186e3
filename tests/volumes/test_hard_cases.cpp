// The hard cases against the CPU oracle: every exact variant (z-fail and automatic, for
// both constructions) misclassifies at most 0.05% of the compared pixels; z-pass is held to
// the same bound where the eye is outside every volume, and shown to fail where it is not.
#include <catch2/catch.hpp>

#include "cpu_visibility.hpp"
#include "hard_cases.hpp"
#include "harness.hpp"

#include <cstdlib>

using namespace volumes_test;

namespace {

constexpr int kSize = 128;

void dump(const std::string& name, const std::vector<PixelTruth>& truth, const Frame& f) {
    if (const char* dir = std::getenv("VOLUMES_TEST_IMAGES"); dir && *dir) {
        std::string file = name;
        for (char& ch : file)
            if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
        write_comparison_png(std::string(dir) + "/" + file + ".png", truth, f);
    }
}

antumbra::host::GBufferOptions options_for(const HardCase& c) {
    antumbra::host::GBufferOptions o;
    if (c.camera.depth_range == ANTUMBRA_DEPTH_ZERO_TO_ONE) o.depth_format = GL_DEPTH32F_STENCIL8;
    return o;
}

}  // namespace

TEST_CASE("hard cases: every exact variant matches the oracle", "[hard]") {
    for (HardCase& hc : hard_cases(kSize, kSize)) {
        SceneUnderTest sut(hc.scene, kSize, kSize, options_for(hc));
        const Frame first = sut.render(hc.camera);
        REQUIRE(first.status == ANTUMBRA_OK);
        const std::vector<PixelTruth> truth = cpu_visibility(sut.scene(), hc.camera, sut.scene().lights[0], first);
        for (int construction : {kPerTriangle, kSilhouette}) {
            for (int counting : {kZPass, kZFail, kAutomatic}) {
                if (counting == kZPass && hc.eye_in_shadow) continue;  // the next test
                INFO(hc.name << ": " << construction_name(construction) << " " << counting_name(counting));
                RenderOptions o;
                o.construction = construction;
                o.counting = counting;
                const Frame f = sut.render(hc.camera, o);
                REQUIRE(f.status == ANTUMBRA_OK);
                const Comparison c = compare(truth, f);
                dump(hc.name + "_" + construction_name(construction) + "_" + counting_name(counting), truth, f);
                INFO("compared " << c.compared << ", shadowed " << c.shadowed << ", misclassified "
                                 << c.misclassified);
                CHECK(c.compared > size_t(kSize * kSize / 8));
                CHECK(c.shadowed > c.compared / 50);
                CHECK(c.misclassified_fraction() <= 0.0005);
            }
        }
    }
}

TEST_CASE("with the eye inside a volume z-pass fails and automatic is right", "[hard]") {
    for (bool directional : {false, true}) {
        HardCase hc = camera_inside_volume(kSize, kSize, directional);
        SceneUnderTest sut(hc.scene, kSize, kSize);
        const Frame first = sut.render(hc.camera);
        const std::vector<PixelTruth> truth = cpu_visibility(sut.scene(), hc.camera, sut.scene().lights[0], first);
        for (int construction : {kPerTriangle, kSilhouette}) {
            INFO(hc.name << ", " << construction_name(construction));
            RenderOptions o;
            o.construction = construction;
            o.counting = kZPass;
            const Frame zpass = sut.render(hc.camera, o);
            o.counting = kAutomatic;
            const Frame automatic = sut.render(hc.camera, o);
            const Comparison wrong = compare(truth, zpass), right = compare(truth, automatic);
            dump(hc.name + "_" + construction_name(construction) + "_z_pass", truth, zpass);
            INFO("z-pass misclassifies " << wrong.misclassified << " of " << wrong.compared << ", automatic "
                                         << right.misclassified);
            // The eye's own count is off by one everywhere: most pixels flip.
            CHECK(wrong.misclassified_fraction() > 0.25);
            CHECK(right.misclassified_fraction() <= 0.0005);
        }
    }
}
