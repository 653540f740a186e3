// Which faces of a point light's cube map one frame needs drawn (double precision,
// conservative). A face is drawn only when its pyramid holds both
//   - a caster within the map's far distance (the fill's own per-face instance test), and
//   - part of a receiver the camera sees, within the reach of the screen pass's lookup;
// every other face is cleared to the far distance ("no occluder") and not drawn.
//
// Why the mask is the six-face mask bit for bit:
//   - a face no caster touches would hold only its clear value after a full fill: the
//     fill skips an instance (six_passes) or a triangle (the geometry-shader fills) only
//     when it lies wholly outside one clip plane of that face, and an instance this test
//     finds outside a face has every triangle outside it too;
//   - a face no visible receiver's lookup reaches is read by no pixel. The receiver test
//     widens each face's pyramid by the lookup's reach across its border: the filter's
//     footprint and the receiver offset's sideways move (map_layout's pad), plus the
//     bilinear tap and seamless blending across the border (two texels more).
// What depends on the camera is only which faces are needed, so a cached map stays valid
// for any later camera that needs no face it did not draw (the cubemap key unions them).
#pragma once

#include "shadow/convex.hpp"
#include "shadow/light_space.hpp"
#include "shadow/params.hpp"
#include "shadow/shadow_scene.hpp"

#include <antumbra/plugin.h>

#include <cstdint>
#include <string>
#include <vector>

namespace antumbra::shadow {

struct CubeLight;

// Bit f: face f in GL's order (+x, -x, +y, -y, +z, -z).
using CubeFaceMask = uint32_t;
constexpr CubeFaceMask kAllCubeFaces = 0x3f;

// The faces' names as a pass suffix, e.g. " +x-y" (empty for no face).
std::string cube_face_list(CubeFaceMask faces);

// The instances of `scene` the fill draws for `light`: casters (casts_shadow) whose bounds
// come within the far distance.
std::vector<const antumbra_instance_data*> cube_casters(const antumbra_scene_data& scene, const CubeLight& light);

// The clip planes (sides and near) of face f; an instance wholly outside one of them, by
// more than float rounding of its positions, draws nothing into the face.
std::vector<Plane> cube_face_planes(int face, const CubeLight& light);
bool cube_face_may_touch(const std::vector<Plane>& face_planes, const antumbra_instance_data& instance,
                         const CubeLight& light);

// Faces some caster may touch.
CubeFaceMask cube_faces_with_casters(const std::vector<const antumbra_instance_data*>& casters,
                                     const CubeLight& light);
// Faces the lookup of some visible receiver point may read: `receivers` are point sets
// whose convex hulls hold the visible receivers (visible_receiver_hulls), `reach_texels`
// how far across a face's border, in texels of a `resolution` map, a lookup reads.
CubeFaceMask cube_faces_seen(const std::vector<std::vector<glm::dvec3>>& receivers, const CubeLight& light,
                             int resolution, double reach_texels);

// Both, for a call's camera (call.frame) and map settings.
CubeFaceMask cube_faces_needed(const antumbra_call& call, const ShadowScene& scene, const CubeLight& light,
                               const MapSettings& settings);

}  // namespace antumbra::shadow
