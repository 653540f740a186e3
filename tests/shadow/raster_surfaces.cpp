#include "raster_surfaces.hpp"

namespace shadowtest {

namespace ref = antumbra::reference;

ref::RasterSurfaces raster_surfaces(const Frame& f) {
    ref::RasterSurfaces raster;
    raster.instance.assign(f.instance.begin(), f.instance.end());
    raster.triangle.resize(f.primitive.size());
    for (size_t i = 0; i < f.primitive.size(); ++i)
        raster.triangle[i] = f.instance[i] < 0 ? ref::kNoTriangle : uint32_t(f.primitive[i]);
    return raster;
}

}  // namespace shadowtest
