// Reading host textures back to the CPU and writing PNGs (rows stored bottom-up as GL
// does; PNG files are written top row first).
#pragma once

#include <glad/gl.h>

#include <string>
#include <vector>

namespace antumbra::host {

std::vector<float> read_red_float(const GladGLContext& gl, GLuint texture, int width, int height);
std::vector<unsigned char> read_rgba8(const GladGLContext& gl, GLuint texture, int width, int height);
std::vector<float> read_depth(const GladGLContext& gl, GLuint depth_stencil_texture, int width, int height);
std::vector<unsigned char> read_stencil(const GladGLContext& gl, GLuint depth_stencil_texture, int width, int height);
// The G-buffer's surface ids: instance index (-1 = background) and primitive per pixel.
void read_ids(const GladGLContext& gl, GLuint ids_texture, int width, int height, std::vector<int>& instance,
              std::vector<int>& primitive);

// Writes 1 (grey) or 3/4 channel 8-bit images; throws std::runtime_error on failure.
void write_png(const std::string& path, int width, int height, int channels, const unsigned char* bottom_up);
// A [0,1] float image as greyscale.
void write_png_gray(const std::string& path, int width, int height, const std::vector<float>& values);

}  // namespace antumbra::host
