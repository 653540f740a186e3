// The host's scene and camera as the ray-traced reference takes them, and the G-buffer's
// surface ids as the metrics take them: so every test and the benchmark compare a
// technique with the reference of exactly the scene it rendered.
#pragma once

#include "host/camera.hpp"
#include "host/gbuffer.hpp"
#include "host/scene.hpp"

#include "reference/reference.hpp"

namespace antumbra::host {

reference::Scene to_reference(const Scene& scene);
reference::Camera to_reference(const Camera& camera);
// The instance index and gl_PrimitiveID rasterization saw per pixel of `gbuffer`
// (kNoInstance / kNoTriangle for background).
reference::RasterSurfaces raster_surfaces(const GladGLContext& gl, const GBuffer& gbuffer);

}  // namespace antumbra::host
