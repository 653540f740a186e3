// The depth formats a shadow map can be stored in, and what each implies.
#pragma once

#include <glad/gl.h>

#include <cstdint>

namespace antumbra::shadow {

enum class DepthFormat : int { depth16 = 0, depth24 = 1, depth32f = 2 };

struct DepthFormatInfo {
    GLenum internal_format;
    uint32_t bytes_per_texel;   // what the driver allocates (24-bit depth is padded to 32)
    // Floating-point depth is stored reversed (1 at the near plane): float spacing is finest
    // near 0, which then falls where perspective depth needs it (far from the light).
    bool reversed;
    // The nearest a perspective (spot) near plane may come, as a fraction of the far
    // distance: fixed-point depth loses the far range when near/far grows.
    double min_near_ratio;
    // One step of stored depth near 1 (for depth written by a shader, which gets no
    // polygon offset).
    double resolution;
};

const DepthFormatInfo& depth_format_info(DepthFormat format);

}  // namespace antumbra::shadow
