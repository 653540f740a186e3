// The hard cases of issue 6, each a scene and a camera built so that the case really
// happens (the eye inside a volume, the near plane inside one, a caster beyond the far
// plane, ...), checked by the tests rather than hoped for.
#pragma once

#include "host/camera.hpp"
#include "host/gbuffer.hpp"
#include "host/scene.hpp"

#include <string>
#include <vector>

namespace volumes_test {

struct HardCase {
    std::string name;
    antumbra::host::Scene scene;
    antumbra::host::Camera camera;
    bool eye_in_shadow = false;  // z-pass alone must fail here
};

// The G-buffer a hard case needs (a float depth buffer for reversed-Z).
antumbra::host::GBufferOptions gbuffer_options_for(const HardCase& c);

// Every hard case at width x height.
std::vector<HardCase> hard_cases(int width, int height);

// The camera inside the shadow of a slab, looking out of it (point or directional light).
HardCase camera_inside_volume(int width, int height, bool directional);

}  // namespace volumes_test
