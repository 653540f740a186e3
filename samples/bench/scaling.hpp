// --scaling: how each technique's cost grows with the work: triangles (a sphere tessellated
// from about 1k to 1M triangles over a plane), number of lights, and resolution. Writes
// scaling.json beside results.json; the report plots one curve per technique.
#pragma once

#include "options.hpp"

#include "host/antumbra_bridge.hpp"
#include "host/egl_context.hpp"

namespace bench {

int run_scaling(const Options& options, antumbra::host::Library& library, const antumbra::host::EglContext& egl);

}  // namespace bench
