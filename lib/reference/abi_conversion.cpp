// Conversions from the C ABI's arrays to the reference's values, so a host passes the
// reference exactly what it passed the technique.
#include <stdexcept>

#include <glm/gtc/type_ptr.hpp>

#include "reference/camera.hpp"
#include "reference/scene.hpp"

namespace antumbra::reference {

glm::dmat4 matrix_from_abi(const double column_major[16]) {
    bool all_zero = true;
    for (int i = 0; i < 16; ++i) all_zero = all_zero && column_major[i] == 0.0;
    return all_zero ? glm::dmat4(1.0) : glm::make_mat4(column_major);
}

Camera camera_from_frame(const antumbra_frame_desc& frame) {
    Camera camera;
    camera.view = glm::make_mat4(frame.view);
    camera.projection = glm::make_mat4(frame.projection);
    camera.width = frame.viewport[2];
    camera.height = frame.viewport[3];
    camera.depth_range = frame.depth_range;
    return camera;
}

}  // namespace antumbra::reference
