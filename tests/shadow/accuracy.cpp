#include "accuracy.hpp"

#include "host/reference_bridge.hpp"

#include <cstdlib>

namespace shadowtest {

namespace ref = antumbra::reference;

ReferenceWorld::ReferenceWorld(Scene scene)
    : world_(scene), tracer_(std::make_unique<ref::Tracer>(antumbra::host::to_reference(scene))) {}

Comparison ReferenceWorld::compare(Technique& technique, size_t light, const Camera& camera,
                                   const std::string& save_as) {
    Comparison c;
    c.frame = render(world_, technique, world_.light(light), camera);
    ref::Settings settings;
    settings.progress = false;
    c.reference = tracer_->visibility(antumbra::host::to_reference(camera), world_.scene().lights.at(light), settings);
    const Frame& f = c.frame;
    const ref::VisibilityImage& reference = c.reference;
    const ref::RasterSurfaces raster = raster_surfaces(f);
    Accuracy& a = c.accuracy;
    a.hard = ref::compare_hard(reference, f.visibility, &raster);
    auto compared = [&](int x, int y) {
        return x >= 0 && y >= 0 && x < f.width && y < f.height &&
               ref::compared_as(reference, &raster, f.index(x, y)) == ref::ComparedAs::compared;
    };
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) {
            if (!compared(x, y)) continue;
            const size_t i = f.index(x, y);
            const bool lit = reference.value[i] >= 0.5f;
            bool edge = false;
            for (const auto& d : {std::pair<int, int>{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
                if (compared(x + d.first, y + d.second) &&
                    (reference.value[f.index(x + d.first, y + d.second)] >= 0.5f) != lit)
                    edge = true;
            a.edge_pixels += edge;
            const bool wrong = !(f.visibility[i] >= 0.0f) || (f.visibility[i] >= 0.5f) != lit;
            a.misclassified_off_edges += wrong && !edge;
        }
    if (!save_as.empty()) {
        save_mask(save_as, f);
        if (const char* dir = std::getenv("ANTUMBRA_TEST_OUT"); dir && *dir)
            ref::write_hard_error_png(std::string(dir) + "/" + save_as + "_error.png", reference, f.visibility, &raster);
    }
    return c;
}

}  // namespace shadowtest
