// --batch: what many lights in one call and the per-light cache cost. With 8 spot lights
// over a plane and spheres, then 8 point lights over the same (--batch-lights spot|point:
// one of them), measures in one run, median of --frames: the unshadowed frame (`none`),
// 8 single renders, one antumbra_technique_render_lights call, and 8 single renders with a
// cache budget below one map (every map re-made each frame, as with a one-slot cache), for
// each map technique handling the type. Writes batch.json in --report (records carry
// "light_type").
#pragma once

#include "options.hpp"

#include "host/antumbra_bridge.hpp"
#include "host/egl_context.hpp"

namespace bench {

int run_batch(const Options& options, antumbra::host::Library& library, const antumbra::host::EglContext& egl);

}  // namespace bench
