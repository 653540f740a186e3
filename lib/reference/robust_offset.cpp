#include "reference/robust_offset.hpp"

#include <algorithm>

namespace antumbra::reference {

double surface_offset(double local_magnitude, double scene_extent) {
    constexpr double kRelative = 0x1.0p-18;
    constexpr double kExtentFloor = 0x1.0p-8;
    return kRelative * std::max(local_magnitude, kExtentFloor * scene_extent);
}

}  // namespace antumbra::reference
