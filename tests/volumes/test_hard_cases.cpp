// The hard cases against the ray-traced reference: every exact variant (z-fail and
// automatic, for both constructions) misclassifies at most 0.05% of the compared pixels
// (silhouette and back-facing pixels counted apart, docs/accuracy.md); z-pass is held to
// the same bound where the eye is outside every volume, and shown to fail where it is not.
#include <catch2/catch.hpp>

#include "hard_cases.hpp"
#include "harness.hpp"
#include "exactness.hpp"
#include "reference_check.hpp"

using namespace volumes_test;

constexpr int kSize = 128;

TEST_CASE("hard cases: every exact variant matches the reference", "[hard]") {
    for (HardCase& hc : hard_cases(kSize, kSize)) {
        SceneUnderTest sut(hc.scene, kSize, kSize, gbuffer_options_for(hc));
        const Frame first = sut.render(hc.camera);
        REQUIRE(first.status == ANTUMBRA_OK);
        const ReferenceImage reference(sut.scene(), hc.camera, sut.scene().lights[0], first);
        for (int construction : {kPerTriangle, kSilhouette}) {
            for (int counting : {kZPass, kZFail, kAutomatic}) {
                if (counting == kZPass && hc.eye_in_shadow) continue;  // the next test
                RenderOptions o;
                o.construction = construction;
                o.counting = counting;
                check_exact(reference, sut.render(hc.camera, o),
                            hc.name + " | " + construction_name(construction) + " " + counting_name(counting),
                            uint64_t(kSize * kSize / 8));
            }
        }
    }
}

TEST_CASE("with the eye inside a volume z-pass fails and automatic is right", "[hard]") {
    for (bool directional : {false, true}) {
        HardCase hc = camera_inside_volume(kSize, kSize, directional);
        SceneUnderTest sut(hc.scene, kSize, kSize);
        const Frame first = sut.render(hc.camera);
        const ReferenceImage reference(sut.scene(), hc.camera, sut.scene().lights[0], first);
        for (int construction : {kPerTriangle, kSilhouette}) {
            INFO(hc.name << ", " << construction_name(construction));
            RenderOptions o;
            o.construction = construction;
            o.counting = kZPass;
            const Frame zpass = sut.render(hc.camera, o);
            o.counting = kAutomatic;
            const Frame automatic = sut.render(hc.camera, o);
            const antumbra::reference::HardMetrics wrong = reference.compare(zpass), right = reference.compare(automatic);
            reference.dump(hc.name + "_" + construction_name(construction) + "_z_pass", zpass);
            INFO("z-pass misclassifies " << wrong.misclassified << " of " << wrong.compared << ", automatic "
                                         << right.misclassified);
            report(hc.name + " | " + construction_name(construction) + " | z_pass misclassified " +
                   std::to_string(wrong.misclassified) + " of " + std::to_string(wrong.compared) +
                   ", automatic " + std::to_string(right.misclassified));
            // The eye's own count is off by one everywhere: most pixels flip.
            CHECK(wrong.misclassified_fraction > 0.25);
            CHECK(right.misclassified_fraction <= 0.0005);
        }
    }
}
