#include "shadow/cube_face_culling.hpp"

#include "shadow/caster_geometry.hpp"
#include "shadow/shadow_map_cube.hpp"

#include "plugin/frame_math.hpp"

#include <algorithm>
#include <cmath>

namespace antumbra::shadow {

namespace {

// Bounds that miss a plane by more than float rounding of the positions can be skipped.
double cull_tolerance(const Box& b, const glm::dvec3& light) {
    const glm::dvec3 e = glm::max(glm::abs(b.min - light), glm::abs(b.max - light));
    return 1e-5 * std::max({e.x, e.y, e.z, 1e-30});
}

// True when every point lies outside one plane by more than a relative tolerance.
bool all_outside_one(const std::vector<Plane>& planes, const std::vector<glm::dvec3>& points,
                     const glm::dvec3& light) {
    for (const Plane& p : planes) {
        bool all_out = true;
        for (const glm::dvec3& v : points) {
            const glm::dvec3 r = glm::abs(v - light);
            const double tol = 1e-9 * std::max({r.x, r.y, r.z, 1e-30});
            if (p.distance(v) >= -tol) {
                all_out = false;
                break;
            }
        }
        if (all_out) return true;
    }
    return false;
}

}  // namespace

std::string cube_face_list(CubeFaceMask faces) {
    static const char* const kNames[6] = {"+x", "-x", "+y", "-y", "+z", "-z"};
    std::string s;
    for (int f = 0; f < 6; ++f)
        if (faces & (1u << f)) s += kNames[f];
    return s.empty() ? s : " " + s;
}

std::vector<const antumbra_instance_data*> cube_casters(const antumbra_scene_data& scene, const CubeLight& light) {
    std::vector<const antumbra_instance_data*> casters;
    for (uint32_t i = 0; i < scene.instance_count; ++i) {
        const antumbra_instance_data& inst = scene.instances[i];
        if (!casts_shadow(scene, inst)) continue;
        // Entirely beyond the far distance it would only write 1 over 1.
        if (world_box(inst).distance(light.position) > light.range.far_plane * (1.0 + 1e-5)) continue;
        casters.push_back(&inst);
    }
    return casters;
}

std::vector<Plane> cube_face_planes(int face, const CubeLight& light) {
    return clip_volume_planes(cube_face_clip_from_world(face, light.position, light.range.near_plane), true, true,
                              false);
}

bool cube_face_may_touch(const std::vector<Plane>& face_planes, const antumbra_instance_data& instance,
                         const CubeLight& light) {
    const Box box = world_box(instance);
    return !outside(face_planes, box, cull_tolerance(box, light.position));
}

CubeFaceMask cube_faces_with_casters(const std::vector<const antumbra_instance_data*>& casters,
                                     const CubeLight& light) {
    CubeFaceMask faces = 0;
    for (int f = 0; f < 6; ++f) {
        const std::vector<Plane> planes = cube_face_planes(f, light);
        for (const antumbra_instance_data* inst : casters)
            if (cube_face_may_touch(planes, *inst, light)) {
                faces |= 1u << f;
                break;
            }
    }
    return faces;
}

CubeFaceMask cube_faces_seen(const std::vector<std::vector<glm::dvec3>>& receivers, const CubeLight& light,
                             int resolution, double reach_texels) {
    // A face's texels are 2 / resolution apart on its plane at unit distance along its
    // axis; a lookup `reach_texels` across the border reads the face from directions up to
    // 1 + 2 reach / resolution on that plane. Widening x and y of the face's clip volume by
    // that factor gives the pyramid of such directions.
    const double widen = 1.0 + 2.0 * reach_texels / double(std::max(resolution, 1));
    glm::dmat4 shrink_xy(1.0);
    shrink_xy[0][0] = shrink_xy[1][1] = 1.0 / widen;
    CubeFaceMask faces = 0;
    for (int f = 0; f < 6; ++f) {
        const glm::dmat4 clip = shrink_xy * cube_face_clip_from_world(f, light.position, 0.0);
        // Sides only: a receiver at the light itself is seen by every face.
        const std::vector<Plane> sides = clip_volume_planes(clip, true, false, false);
        for (const std::vector<glm::dvec3>& hull : receivers)
            if (!all_outside_one(sides, hull, light.position)) {
                faces |= 1u << f;
                break;
            }
    }
    return faces;
}

CubeFaceMask cube_faces_needed(const antumbra_call& call, const ShadowScene& scene, const CubeLight& light,
                               const MapSettings& settings) {
    const CubeFaceMask with_casters = cube_faces_with_casters(cube_casters(*call.scene, light), light);
    if (!with_casters || !call.frame) return with_casters;
    CameraFrustum camera;
    camera.view = plugin::to_dmat4(call.frame->view);
    camera.projection = plugin::to_dmat4(call.frame->projection);
    camera.zero_to_one = call.frame->depth_range == ANTUMBRA_DEPTH_ZERO_TO_ONE;
    // The filter's footprint and the receiver offset's sideways move, then one texel for the
    // bilinear tap and one for seamless blending across the border.
    const double reach = map_layout(settings).pad_texels + 2.0;
    return with_casters & cube_faces_seen(visible_receiver_hulls(scene, camera), light, settings.resolution, reach);
}

}  // namespace antumbra::shadow
