#include "host/image_io.hpp"

// Static: the reference library carries its own copy of stb_image_write.
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace antumbra::host {

namespace {
// Readback into client memory, tightly packed, whatever the pack state was.
void pack_defaults(const GladGLContext& gl) {
    gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.PixelStorei(GL_PACK_ROW_LENGTH, 0);
    gl.PixelStorei(GL_PACK_SKIP_ROWS, 0);
    gl.PixelStorei(GL_PACK_SKIP_PIXELS, 0);
    gl.PixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
}
}  // namespace

std::vector<float> read_red_float(const GladGLContext& gl, GLuint texture, int w, int h) {
    pack_defaults(gl);
    std::vector<float> out(size_t(w) * size_t(h));
    gl.GetTextureImage(texture, 0, GL_RED, GL_FLOAT, GLsizei(out.size() * 4), out.data());
    return out;
}

std::vector<unsigned char> read_rgba8(const GladGLContext& gl, GLuint texture, int w, int h) {
    pack_defaults(gl);
    std::vector<unsigned char> out(size_t(w) * size_t(h) * 4);
    gl.GetTextureImage(texture, 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(out.size()), out.data());
    return out;
}

std::vector<float> read_depth(const GladGLContext& gl, GLuint tex, int w, int h) {
    pack_defaults(gl);
    std::vector<float> out(size_t(w) * size_t(h));
    gl.GetTextureImage(tex, 0, GL_DEPTH_COMPONENT, GL_FLOAT, GLsizei(out.size() * 4), out.data());
    return out;
}

std::vector<unsigned char> read_stencil(const GladGLContext& gl, GLuint tex, int w, int h) {
    pack_defaults(gl);
    std::vector<unsigned char> out(size_t(w) * size_t(h));
    gl.GetTextureImage(tex, 0, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, GLsizei(out.size()), out.data());
    return out;
}

void read_ids(const GladGLContext& gl, GLuint tex, int w, int h, std::vector<int>& instance, std::vector<int>& primitive) {
    pack_defaults(gl);
    std::vector<GLuint> raw(size_t(w) * size_t(h) * 2);
    gl.GetTextureImage(tex, 0, GL_RG_INTEGER, GL_UNSIGNED_INT, GLsizei(raw.size() * 4), raw.data());
    instance.resize(size_t(w) * size_t(h));
    primitive.resize(size_t(w) * size_t(h));
    for (size_t i = 0; i < instance.size(); ++i) {
        instance[i] = int(raw[2 * i]) - 1;
        primitive[i] = raw[2 * i] ? int(raw[2 * i + 1]) : -1;
    }
}

void write_png(const std::string& path, int w, int h, int channels, const unsigned char* bottom_up) {
    const size_t stride = size_t(w) * size_t(channels);
    std::vector<unsigned char> top_down(stride * size_t(h));
    for (int y = 0; y < h; ++y)
        std::memcpy(&top_down[size_t(h - 1 - y) * stride], bottom_up + size_t(y) * stride, stride);
    // Written beside and renamed into place: a failure never leaves a truncated PNG.
    const std::string partial = path + ".partial";
    if (!stbi_write_png(partial.c_str(), w, h, channels, top_down.data(), int(stride))) {
        std::remove(partial.c_str());
        throw std::runtime_error("cannot write PNG '" + path + "'");
    }
    if (std::rename(partial.c_str(), path.c_str()) != 0) {
        std::remove(partial.c_str());
        throw std::runtime_error("cannot write PNG '" + path + "'");
    }
}

void write_png_gray(const std::string& path, int w, int h, const std::vector<float>& values) {
    std::vector<unsigned char> grey(values.size());
    for (size_t i = 0; i < values.size(); ++i)
        grey[i] = static_cast<unsigned char>(std::clamp(values[i], 0.0f, 1.0f) * 255.0f + 0.5f);
    write_png(path, w, h, 1, grey.data());
}

}  // namespace antumbra::host
