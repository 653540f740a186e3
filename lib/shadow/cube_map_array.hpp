// The cube maps of a batch of point lights in one GL_TEXTURE_CUBE_MAP_ARRAY (one cube, six
// layer-faces, per light), so one screen pass reads every light's map from one texture
// unit by its layer (a samplerCubeArray: kGlslLookupCube with SHADOW_LAYER_ARRAY), as the
// 2D maps of a batch are layers of one ShadowMapArray.
//
// The storage only: each light's CubeShadowMap stays its own unit of the cache and draws
// into its layer through a cube view of it (CubeShadowMap::use_layer), so its fill, its
// key and a later single render of that light are unchanged. The array lives as long as a
// map uses one of its layers (std::shared_ptr).
//
// Context rule: every member that takes `gl` runs on the thread where that context is
// current, inside a plugin call; the texture is deleted with the object.
#pragma once

#include "shadow/depth_format.hpp"

#include "gl/objects.hpp"

#include <cstdint>
#include <string>

namespace antumbra::shadow {

class CubeMapArray {
public:
    // Allocates `cubes` cube maps of resolution^2 per face. False with `error` when GL
    // cannot make them (6 * cubes layers beyond GL_MAX_ARRAY_TEXTURE_LAYERS, or no memory).
    bool allocate(const GladGLContext& gl, int resolution, int cubes, DepthFormat format, std::string& error);

    GLuint texture() const { return texture_.get(); }
    int resolution() const { return resolution_; }
    int cubes() const { return cubes_; }
    DepthFormat format() const { return format_; }
    uint64_t memory_bytes() const;

private:
    gl::Texture texture_;
    int resolution_ = 0, cubes_ = 0;
    DepthFormat format_ = DepthFormat::depth32f;
};

}  // namespace antumbra::shadow
