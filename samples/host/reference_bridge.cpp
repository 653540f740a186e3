#include "host/reference_bridge.hpp"

#include "host/image_io.hpp"

namespace antumbra::host {

reference::Scene to_reference(const Scene& scene) {
    reference::Scene out;
    for (const Mesh& m : scene.meshes) out.meshes.push_back({m.positions, m.indices});
    for (const Instance& inst : scene.instances) out.instances.push_back({inst.mesh, inst.model, inst.flags});
    return out;
}

reference::Camera to_reference(const Camera& camera) {
    reference::Camera c;
    c.view = camera.view;
    c.projection = camera.projection;
    c.width = camera.width;
    c.height = camera.height;
    c.depth_range = camera.depth_range;
    return c;
}

reference::RasterSurfaces raster_surfaces(const GladGLContext& gl, const GBuffer& gbuffer) {
    std::vector<int> instance, primitive;
    read_ids(gl, gbuffer.ids(), gbuffer.width(), gbuffer.height(), instance, primitive);
    reference::RasterSurfaces r;
    r.instance.assign(instance.begin(), instance.end());
    r.triangle.resize(primitive.size());
    for (size_t i = 0; i < primitive.size(); ++i)
        r.triangle[i] = primitive[i] < 0 ? reference::kNoTriangle : uint32_t(primitive[i]);
    return r;
}

}  // namespace antumbra::host
