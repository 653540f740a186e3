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
    gl::Texture texture = gl::make_texture(gl, GL_TEXTURE_CUBE_MAP_ARRAY);
    gl.TextureStorage3D(texture.get(), 1, depth_format_info(format).internal_format, resolution, resolution, 6 * cubes);
    // Storage GL could not make (out of memory) leaves the texture mutable and empty: asked
    // of the texture itself, so no error of the host's is read or cleared.
    GLint immutable = GL_FALSE;
    gl.GetTextureParameteriv(texture.get(), GL_TEXTURE_IMMUTABLE_FORMAT, &immutable);
    if (immutable != GL_TRUE) {
        error = "GL could not allocate a cube-map array of " + std::to_string(cubes) + " x 6 x " +
                std::to_string(resolution) + "^2";
        return false;
    }
    texture_ = std::move(texture);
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
