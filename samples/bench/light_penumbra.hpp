// The planner's size-normalised predictor of a soft technique's error for one light and
// view (penumbra_screen in the plan report: the typical penumbra width over the viewport's
// height), recorded beside each area-light measurement so that scripts/calibrate.py can
// put it into the calibration and the planner can carry a calibration over to lights of
// other sizes and scenes (docs/planner.md).
#pragma once

#include <antumbra/antumbra.h>

namespace bench {

// -1 for a punctual light or when the planner gives none. [no-gl]
double penumbra_screen(antumbra_context* ctx, antumbra_scene* scene, antumbra_light light,
                       const antumbra_frame_desc& frame);

}  // namespace bench
