// Primary rays through pixel centres and GL window depth, from a camera's view and
// projection, computed in double so a camera far from the world origin loses nothing.
#ifndef ANTUMBRA_REFERENCE_CAMERA_RAYS_HPP
#define ANTUMBRA_REFERENCE_CAMERA_RAYS_HPP

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "reference/camera.hpp"

namespace antumbra::reference {

// The part of a pixel-centre line inside the view frustum: from the near plane, along a
// unit direction, to the far plane (t_max = +infinity when the far plane is at infinity).
struct PrimaryRay {
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0.0, 0.0, -1.0};
    double t_max = 0.0;
    bool valid = false;  // false only for pixels a degenerate projection maps to no line
};

class CameraRays {
public:
    // Throws std::invalid_argument for a NaN/Inf matrix, a singular projection * view, a
    // non-positive image size or an unknown depth_range.
    explicit CameraRays(const Camera& camera);

    PrimaryRay pixel_ray(int x, int y) const;

    // The window depth GL would write for a world point, clamped to [0, 1] as GL clamps.
    double window_depth(const glm::dvec3& world) const;

    // The window depth of the frustum's far end: what "nothing was drawn" looks like.
    double background_depth() const { return background_depth_; }

    bool far_plane_at_infinity() const { return far_at_infinity_; }

private:
    glm::dmat4 view_;
    glm::dmat4 projection_;
    glm::dmat4 world_from_ndc_;
    double near_ndc_z_ = -1.0;
    double far_ndc_z_ = 1.0;
    double background_depth_ = 1.0;
    bool far_at_infinity_ = false;
    uint32_t depth_range_ = 0;
    int width_ = 0;
    int height_ = 0;
};

}  // namespace antumbra::reference

#endif
