#include "shadow/depth_format.hpp"

namespace antumbra::shadow {

const DepthFormatInfo& depth_format_info(DepthFormat format) {
    static const DepthFormatInfo kInfo[] = {
        {GL_DEPTH_COMPONENT16, 2, false, 1e-2, 1.0 / 65535.0},
        {GL_DEPTH_COMPONENT24, 4, false, 1e-3, 1.0 / 16777215.0},
        {GL_DEPTH_COMPONENT32F, 4, true, 1e-6, 1.0 / 16777216.0},
    };
    const int i = static_cast<int>(format);
    return kInfo[i >= 0 && i < 3 ? i : 2];
}

}  // namespace antumbra::shadow
