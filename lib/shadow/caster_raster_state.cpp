#include "shadow/caster_raster_state.hpp"

namespace antumbra::shadow {

void apply_caster_culling(const GladGLContext& gl, const CasterRaster& raster) {
    if (raster.cull_front_faces) {
        gl.Enable(GL_CULL_FACE);
        gl.CullFace(GL_FRONT);
    } else {
        gl.Disable(GL_CULL_FACE);
    }
}

void apply_caster_raster(const GladGLContext& gl, const CasterRaster& raster, bool reversed_depth) {
    const double sign = reversed_depth ? -1.0 : 1.0;
    gl.PolygonOffset(float(sign * raster.offset_factor), float(sign * raster.offset_units));
    apply_caster_culling(gl, raster);
}

}  // namespace antumbra::shadow
