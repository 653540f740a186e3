#include "shadow/bias.hpp"

namespace antumbra::shadow {

CasterRaster caster_raster(const BiasSettings& bias, uint32_t mesh_flags) {
    CasterRaster r;
    r.offset_units = kDepthUnits;
    switch (bias.mode) {
    case BiasMode::slope_scaled:
        r.offset_factor = bias.slope_factor;
        break;
    case BiasMode::back_faces:
        // Back faces only work for a mesh that has a back: closed and consistently wound.
        if ((mesh_flags & ANTUMBRA_MESH_CLOSED) && !(mesh_flags & ANTUMBRA_MESH_INCONSISTENT_WINDING))
            r.cull_front_faces = true;
        else
            r.offset_factor = bias.slope_factor;
        break;
    case BiasMode::constant:
    case BiasMode::normal_offset:
        break;
    }
    return r;
}

ReceiverOffset receiver_offset(const BiasSettings& bias) {
    ReceiverOffset o;
    o.towards_light = kReceiverFloorTexels;
    if (bias.mode == BiasMode::constant) o.towards_light += bias.constant_texels;
    if (bias.mode == BiasMode::normal_offset) o.along_normal = bias.normal_offset_texels;
    return o;
}

}  // namespace antumbra::shadow
