// A host of its own for the convention matrix: the suite's scene drawn into targets made
// the way the convention asks (depth format, reversed-Z with an infinite far plane, a
// viewport inside a larger target, normals given in either encoding or not at all, the
// world moved far from the origin), and one render of the plugin under test from the
// GL state such a host is in mid-frame. Everything it hands the plugin is public ABI.
#pragma once

#include "fixture.hpp"

#include <glm/glm.hpp>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace conformance {

enum class NormalInput {
    kSigned,    // RGBA16F world normals, ANTUMBRA_NORMALS_SIGNED (the suite's default)
    kUnsigned,  // RGB10_A2 unorm, n * 0.5 + 0.5, ANTUMBRA_NORMALS_UNSIGNED (a common engine G-buffer)
    kNone       // normal_texture 0: the technique rebuilds normals from depth
};

struct HostConvention {
    std::string name;
    uint32_t depth_range = ANTUMBRA_DEPTH_NEGATIVE_ONE_TO_ONE;  // ZERO_TO_ONE = reversed-Z
    bool infinite_far = false;
    GLenum depth_format = GL_DEPTH24_STENCIL8;
    int viewport_x = 0, viewport_y = 0;  // non-zero: the viewport sits inside a larger target
    NormalInput normals = NormalInput::kSigned;
    glm::dvec3 world_offset{0.0};        // scene, lights and camera all moved by this
};

struct ConventionResult {
    antumbra_status status = ANTUMBRA_OK;
    std::string message;
    std::vector<float> mask;                  // the viewport's pixels, kWidth x kHeight, bottom row first
    std::vector<std::string> state_changes;   // host GL state before vs after the call
    std::vector<std::string> gl_errors;
    size_t written_outside = 0;               // output texels outside the viewport that changed
};

class ConventionHost {
public:
    static constexpr int kWidth = 160, kHeight = 120;
    static ConventionHost& get();

    // One render of a fresh technique, with `params` (id, value) set, for the light of
    // `light_type` (ANTUMBRA_LIGHT_NONE for ambient-occlusion techniques) under convention `c`.
    ConventionResult render(const HostConvention& c, antumbra_light_type light_type,
                            const std::vector<std::pair<uint32_t, double>>& params = {});

private:
    ConventionHost() = default;
    struct World;
    World& world_at(const glm::dvec3& offset);
    std::vector<std::unique_ptr<World>> worlds_;
};

}  // namespace conformance
