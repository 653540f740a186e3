// The GL programs of the volumes plugin, built together at the first prepare or render.
#pragma once

#include "gl/objects.hpp"

#include <string>

namespace antumbra::volumes {

struct Programs {
    gl::Program classify;     // compute: facing of each triangle
    gl::Program silhouettes;  // compute: side-quad records from multiplicities
    gl::Program sides;        // side quads from records
    gl::Program caps;         // near and far caps from the facing
    gl::Program triangles;    // per-triangle volumes (geometry shader)
    gl::Program light;        // spot cone and range
    gl::Program resolve;      // 0 where the count is not zero

    explicit operator bool() const { return bool(resolve); }
    // Builds every program; on failure leaves *this empty and says which and why.
    bool build(const GladGLContext& context, std::string& error);
};

}  // namespace antumbra::volumes
