// The ray-traced reference (lib/reference) of one scene, camera and light, traced once and
// compared with any number of frames of the same G-buffer: the exactness figures of issue 6
// (misclassified compared pixels, silhouette and back-facing pixels counted apart).
#pragma once

#include "harness.hpp"

#include "reference/reference.hpp"

#include <string>

namespace volumes_test {

class ReferenceImage {
public:
    // `raster` is any frame rendered with this camera (its surface ids are the G-buffer's).
    ReferenceImage(const antumbra::host::Scene& scene, const antumbra::host::Camera& camera,
                   const antumbra_light_desc& light, const Frame& raster);
    antumbra::reference::HardMetrics compare(const Frame& frame) const;
    // The same on the pixels where `excluded` is < 0.5 only: the others are counted apart
    // with the silhouette pixels (the hybrid's answer outside its unsure mask).
    antumbra::reference::HardMetrics compare_outside(const Frame& frame, const std::vector<float>& excluded) const;
    // Writes the reference's hard error image when VOLUMES_TEST_IMAGES names a folder.
    void dump(const std::string& name, const Frame& frame) const;

private:
    antumbra::reference::VisibilityImage image_;
    antumbra::reference::RasterSurfaces raster_;
};

}  // namespace volumes_test
