#include "reference_check.hpp"

#include "host/reference_bridge.hpp"

#include <cctype>
#include <cstdlib>

namespace ref = antumbra::reference;

namespace volumes_test {

ReferenceImage::ReferenceImage(const antumbra::host::Scene& scene, const antumbra::host::Camera& camera,
                               const antumbra_light_desc& light, const Frame& raster) {
    ref::Tracer tracer(antumbra::host::to_reference(scene));
    ref::Settings settings;
    settings.progress = false;
    image_ = tracer.visibility(antumbra::host::to_reference(camera), light, settings);
    raster_.instance.assign(raster.instance.begin(), raster.instance.end());
    raster_.triangle.resize(raster.primitive.size());
    for (size_t i = 0; i < raster.primitive.size(); ++i)
        raster_.triangle[i] = raster.primitive[i] < 0 ? ref::kNoTriangle : uint32_t(raster.primitive[i]);
}

ref::HardMetrics ReferenceImage::compare(const Frame& frame) const {
    return ref::compare_hard(image_, frame.visibility, &raster_);
}

ref::HardMetrics ReferenceImage::compare_outside(const Frame& frame, const std::vector<float>& excluded) const {
    ref::RasterSurfaces raster = raster_;
    // A surface id no ray finds: the pixel reads as a silhouette pixel, counted apart.
    for (size_t i = 0; i < excluded.size() && i < raster.instance.size(); ++i)
        if (excluded[i] >= 0.5f) raster.instance[i] = -2;
    return ref::compare_hard(image_, frame.visibility, &raster);
}

void ReferenceImage::dump(const std::string& name, const Frame& frame) const {
    const char* dir = std::getenv("VOLUMES_TEST_IMAGES");
    if (!dir || !*dir) return;
    std::string file = name;
    for (char& c : file)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    ref::write_hard_error_png(std::string(dir) + "/" + file + ".png", image_, frame.visibility, &raster_);
}

}  // namespace volumes_test
