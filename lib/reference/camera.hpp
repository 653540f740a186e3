// The camera of a reference image: the same view and projection a host hands a technique
// in antumbra_frame_desc, and the size of the image.
#ifndef ANTUMBRA_REFERENCE_CAMERA_HPP
#define ANTUMBRA_REFERENCE_CAMERA_HPP

#include <cstdint>

#include <glm/mat4x4.hpp>

#include <antumbra/antumbra.h>

namespace antumbra::reference {

// Pixel (x, y) of a width x height image is the pixel whose centre is at window
// coordinates (x + 0.5, y + 0.5); row 0 is the bottom row, as in OpenGL. Perspective
// (finite or infinite far plane, normal or reversed depth) and orthographic projections
// in the GL clip convention are accepted. depth_range is ANTUMBRA_DEPTH_* and only
// decides how output depth is encoded, as glClipControl would.
struct Camera {
    glm::dmat4 view{1.0};        // world to camera
    glm::dmat4 projection{1.0};  // camera to clip
    int width = 0;
    int height = 0;
    uint32_t depth_range = ANTUMBRA_DEPTH_NEGATIVE_ONE_TO_ONE;
};

// The camera of a frame as a host fills antumbra_frame_desc; the image is the viewport's
// size (its pixel (0, 0) is the viewport's lower left pixel).
Camera camera_from_frame(const antumbra_frame_desc& frame);

}  // namespace antumbra::reference

#endif
