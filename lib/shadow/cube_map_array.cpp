#include "shadow/cube_map_array.hpp"

namespace antumbra::shadow {

bool CubeMapArray::allocate(const GladGLContext& gl, int resolution, int cubes, DepthFormat format,
                            std::string& error) {
    GLint max_layers = 0;
    gl.GetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &max_layers);
    if (cubes < 1 || 6 * cubes > max_layers) {
        error = "a cube-map array of " + std::to_string(cubes) + " cubes needs " + std::to_string(6 * cubes) +
                " layers; GL_MAX_ARRAY_TEXTURE_LAYERS is " + std::to_string(max_layers);
        return false;
    }
    // A storage GL could not make shows when a map's view of it is attached
    // (CubeShadowMap::use_layer checks the framebuffer), as for ShadowMapArray.
    texture_ = gl::make_texture(gl, GL_TEXTURE_CUBE_MAP_ARRAY);
    gl.TextureStorage3D(texture_.get(), 1, depth_format_info(format).internal_format, resolution, resolution, 6 * cubes);
    resolution_ = resolution;
    cubes_ = cubes;
    format_ = format;
    return true;
}

uint64_t CubeMapArray::memory_bytes() const {
    if (!texture_) return 0;
    return 6ull * uint64_t(cubes_) * uint64_t(resolution_) * uint64_t(resolution_) *
           depth_format_info(format_).bytes_per_texel;
}

}  // namespace antumbra::shadow
