// What a light skipped by culling writes under ANTUMBRA_CULLING_WRITE_ONE: visibility 1 in
// the output's red channel inside the viewport, by one clear (no pass, no shader), with
// the host's GL state as it was.
#pragma once

#include "core/internal.hpp"

namespace antumbra::core {

antumbra_status write_visibility_one(antumbra_context& ctx, const antumbra_frame_desc& frame, const char* function);

}  // namespace antumbra::core
