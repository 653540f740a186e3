#include "hybrid_frames.hpp"

#include <cstring>

namespace hybrid_test {

namespace {
bool has_pass(const antumbra_stats& stats, const char* name) {
    for (uint32_t i = 0; i < stats.pass_count && i < ANTUMBRA_MAX_PASSES; ++i)
        if (std::strcmp(stats.passes[i].name, name) == 0) return true;
    return false;
}
bool drew_map(const antumbra_stats& stats) {
    if (has_pass(stats, "shadow_map") || has_pass(stats, "edge_map")) return true;
    for (uint32_t i = 0; i < stats.pass_count && i < ANTUMBRA_MAX_PASSES; ++i)
        if (std::strncmp(stats.passes[i].name, "cube_face", 9) == 0) return true;
    return false;
}
double unsure_fraction(const Frame& mask) {
    uint64_t surfaces = 0, unsure = 0;
    for (size_t i = 0; i < mask.visibility.size(); ++i) {
        if (mask.instance[i] < 0) continue;
        ++surfaces;
        unsure += mask.visibility[i] >= 0.5f;
    }
    return surfaces ? double(unsure) / double(surfaces) : 0.0;
}
}  // namespace

const char* hybrid_plugin_path() { return HYBRID_PLUGIN_PATH; }

HybridFrame render_hybrid(SceneUnderTest& sut, const antumbra::host::Camera& camera, RenderOptions options) {
    HybridFrame out;
    RenderOptions mask_options = options;
    mask_options.params.emplace_back("output", 1.0);  // unsure_mask
    out.frame = sut.render(camera, options);
    const Frame mask = sut.render(camera, mask_options);
    out.unsure = mask.visibility;
    out.unsure_fraction = unsure_fraction(mask);
    if (options.technique) return out;

    World& w = World::get();
    antumbra_technique* kept = nullptr;
    REQUIRE(antumbra_technique_create(w.context(), w.plugin(hybrid_plugin_path()), &kept) == ANTUMBRA_OK);
    options.technique = kept;
    mask_options.technique = kept;
    options.params.emplace_back("classify", 1.0);  // always_classify: the map path on every call
    mask_options.params.emplace_back("classify", 1.0);
    const Frame drawn = sut.render(camera, options);
    out.cached = sut.render(camera, options);
    const Frame cached_mask = sut.render(camera, mask_options);
    antumbra_technique_destroy(kept);
    out.has_cached = drawn.status == ANTUMBRA_OK;
    out.cached_unsure = cached_mask.visibility;
    out.cached_drew_map = drew_map(out.cached.stats) || drew_map(cached_mask.stats);
    out.cached_formed_bounds = has_pass(out.cached.stats, "cell_bounds") && !has_pass(cached_mask.stats, "cell_bounds");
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
    if (f.has_cached && f.frame.stats.pass_count > 0 && has_pass(f.frame.stats, "classify")) {
        const std::string cached_label = label + " | map cached, classified from the cell bounds";
        check_exact(reference, f.cached, cached_label, min_compared);
        const antumbra::reference::HardMetrics cached_outside = reference.compare_outside(f.cached, f.cached_unsure);
        size_t masks_differ = 0;
        for (size_t i = 0; i < f.unsure.size() && i < f.cached_unsure.size(); ++i)
            masks_differ += (f.unsure[i] >= 0.5f) != (f.cached_unsure[i] >= 0.5f);
        INFO(cached_label << ": outside the unsure mask " << cached_outside.misclassified << " of "
                          << cached_outside.compared << " misclassified; " << masks_differ
                          << " pixels' class differs from the fresh call's");
        CHECK(cached_outside.misclassified == 0);
        CHECK(masks_differ == 0);
        CHECK(!f.cached_drew_map);
        CHECK(f.cached_formed_bounds);
    }
    return all.misclassified_fraction;
}

}  // namespace hybrid_test
