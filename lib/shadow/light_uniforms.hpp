// The uniforms of a screen pass that belong to one light (declared LIGHT_UNIFORM in its
// GLSL): a batch of lights (batch_resolve.hpp) loads each from a per-light array. A map
// type names those of its lookup GLSL (ShadowMap2D / CubeShadowMap::kLookupLightUniforms).
#pragma once

#include <vector>

namespace antumbra::shadow {

// A uniform that belongs to one light, as declared with LIGHT_UNIFORM in the GLSL.
struct LightUniform {
    const char* type;  // GLSL type: "int", "float", "vec3", "mat4"
    const char* name;
};

// The LIGHT_UNIFORMs of kGlslLookup2D (or kGlslLookupCube) and kGlslVisibilityMain
// (u_has_map).
extern const std::vector<LightUniform> kLookup2DLightUniforms;
extern const std::vector<LightUniform> kLookupCubeLightUniforms;

}  // namespace antumbra::shadow
