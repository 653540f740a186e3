#include "hybrid_frames.hpp"

namespace hybrid_test {

const char* hybrid_plugin_path() { return HYBRID_PLUGIN_PATH; }

HybridFrame render_hybrid(SceneUnderTest& sut, const antumbra::host::Camera& camera, RenderOptions options) {
    HybridFrame out;
    out.frame = sut.render(camera, options);
    options.params.emplace_back("output", 1.0);  // unsure_mask
    const Frame mask = sut.render(camera, options);
    out.unsure = mask.visibility;
    uint64_t surfaces = 0, unsure = 0;
    for (size_t i = 0; i < mask.visibility.size(); ++i) {
        if (mask.instance[i] < 0) continue;
        ++surfaces;
        unsure += mask.visibility[i] >= 0.5f;
    }
    out.unsure_fraction = surfaces ? double(unsure) / double(surfaces) : 0.0;
    return out;
}

double check_hybrid(const ReferenceImage& reference, const HybridFrame& f, const std::string& label,
                    uint64_t min_compared) {
    check_exact(reference, f.frame, label, min_compared);
    const antumbra::reference::HardMetrics outside = reference.compare_outside(f.frame, f.unsure);
    const antumbra::reference::HardMetrics all = reference.compare(f.frame);
    report(label + " | unsure " + std::to_string(f.unsure_fraction * 100.0) + "% of surface pixels; outside it " +
           std::to_string(outside.misclassified) + " misclassified of " + std::to_string(outside.compared));
    INFO(label << ": outside the unsure mask " << outside.misclassified << " of " << outside.compared
               << " compared pixels misclassified; unsure " << f.unsure_fraction);
    CHECK(outside.misclassified == 0);
    return all.misclassified_fraction;
}

}  // namespace hybrid_test
