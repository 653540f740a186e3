// What a frame's G-buffer saw per pixel (instance and triangle), in the form the
// reference's comparison rules (silhouette and back-facing pixels left out) read it.
// Shared by the hard-shadow accuracy tests and the soft-shadow (area light) tests.
#pragma once

#include "harness.hpp"

#include "reference/reference.hpp"

namespace shadowtest {

antumbra::reference::RasterSurfaces raster_surfaces(const Frame& frame);

}  // namespace shadowtest
