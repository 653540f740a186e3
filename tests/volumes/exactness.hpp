// The check every reference test applies to a frame: enough compared pixels to mean
// something, enough shadow that a technique shadowing nothing could not pass, and at most
// 0.05% of the compared pixels misclassified (issue 6's bound for exact variants).
#pragma once

#include <catch2/catch.hpp>

#include "reference_check.hpp"

#include <string>

namespace volumes_test {

inline void check_exact(const ReferenceImage& reference, const Frame& frame, const std::string& label,
                        uint64_t min_compared) {
    REQUIRE(frame.status == ANTUMBRA_OK);
    const antumbra::reference::HardMetrics m = reference.compare(frame);
    reference.dump(label, frame);
    const std::string figures = "compared " + std::to_string(m.compared) + " shadowed " +
                                std::to_string(m.reference_shadowed) + " misclassified " +
                                std::to_string(m.misclassified) + " (missed " + std::to_string(m.missed_shadow) +
                                ", false " + std::to_string(m.false_shadow) + ") silhouette " +
                                std::to_string(m.silhouette) + " back-facing " + std::to_string(m.back_facing);
    report(label + " | " + figures);
    INFO(label << ": " << figures);
    CHECK(m.compared > min_compared);
    CHECK(m.reference_shadowed > m.compared / 50);
    CHECK(m.misclassified_fraction <= 0.0005);
}

}  // namespace volumes_test
