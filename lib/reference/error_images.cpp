#include "reference/error_images.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <stb_image_write.h>

namespace antumbra::reference {
namespace {

RgbImage blank(int width, int height) {
    RgbImage image;
    image.width = width;
    image.height = height;
    image.pixels.assign(size_t(width) * size_t(height), palette::background);
    return image;
}

uint8_t to_byte(double v) { return uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

Rgb grey(double level) {
    const uint8_t g = to_byte(level);
    return {g, g, g};
}

Rgb mix(Rgb a, Rgb b, double w) {
    auto channel = [w](uint8_t x, uint8_t y) { return uint8_t(std::lround(x + (double(y) - x) * w)); };
    return {channel(a.r, b.r), channel(a.g, b.g), channel(a.b, b.b)};
}

}  // namespace

RgbImage hard_error_image(const VisibilityImage& reference, const std::vector<float>& technique,
                          const RasterSurfaces* raster) {
    compare_hard(reference, technique, raster);  // the same size checks as the metrics
    RgbImage image = blank(reference.width, reference.height);
    for (size_t pixel = 0; pixel < technique.size(); ++pixel) {
        const float t = technique[pixel];
        const bool ref_shadowed = reference.value[pixel] < 0.5f;
        Rgb& out = image.pixels[pixel];
        switch (compared_as(reference, raster, pixel)) {
        case ComparedAs::background: out = palette::background; break;
        case ComparedAs::silhouette: out = palette::silhouette; break;
        case ComparedAs::back_facing: out = palette::back_facing; break;
        case ComparedAs::compared:
            if (!std::isfinite(t)) out = palette::not_finite;
            else if ((t < 0.5f) == ref_shadowed) out = ref_shadowed ? palette::agree_shadowed : palette::agree_lit;
            else out = ref_shadowed ? palette::missed_shadow : palette::false_shadow;
            break;
        }
    }
    return image;
}

RgbImage signed_error_image(const VisibilityImage& reference, const std::vector<float>& technique,
                            const RasterSurfaces* raster, double full_scale) {
    compare_soft(reference, technique, raster);
    if (!(full_scale > 0.0)) throw std::invalid_argument("signed_error_image: full_scale must be > 0");
    RgbImage image = blank(reference.width, reference.height);
    for (size_t pixel = 0; pixel < technique.size(); ++pixel) {
        const double t = technique[pixel];
        const double r = reference.value[pixel];
        Rgb& out = image.pixels[pixel];
        switch (compared_as(reference, raster, pixel)) {
        case ComparedAs::background: out = palette::background; break;
        case ComparedAs::silhouette: out = palette::silhouette; break;
        case ComparedAs::back_facing: out = palette::back_facing; break;
        case ComparedAs::compared: {
            if (!std::isfinite(t)) {
                out = palette::not_finite;
                break;
            }
            // Grey from 0.16 to 0.78 keeps both ends of the reference readable under a tint.
            const Rgb base = grey(0.16 + 0.62 * std::clamp(r, 0.0, 1.0));
            const double e = t - r;
            out = mix(base, e > 0.0 ? palette::missed_shadow : palette::false_shadow,
                      std::min(1.0, std::fabs(e) / full_scale));
            break;
        }
        }
    }
    return image;
}

RgbImage grey_image(int width, int height, const std::vector<float>& values) {
    if (width <= 0 || height <= 0 || values.size() != size_t(width) * size_t(height))
        throw std::invalid_argument("grey_image: values do not match the image size");
    RgbImage image = blank(width, height);
    for (size_t pixel = 0; pixel < values.size(); ++pixel)
        image.pixels[pixel] = std::isfinite(values[pixel]) ? grey(values[pixel]) : palette::not_finite;
    return image;
}

void write_png(const std::string& path, const RgbImage& image) {
    if (image.width <= 0 || image.height <= 0 || image.pixels.size() != size_t(image.width) * size_t(image.height))
        throw std::invalid_argument("write_png: the image is empty or its pixels do not match its size");
    std::vector<uint8_t> top_row_first(image.pixels.size() * 3);
    for (int y = 0; y < image.height; ++y) {
        const Rgb* row = &image.pixels[size_t(image.height - 1 - y) * size_t(image.width)];
        for (int x = 0; x < image.width; ++x) {
            uint8_t* out = &top_row_first[(size_t(y) * size_t(image.width) + size_t(x)) * 3];
            out[0] = row[x].r;
            out[1] = row[x].g;
            out[2] = row[x].b;
        }
    }
    if (!stbi_write_png(path.c_str(), image.width, image.height, 3, top_row_first.data(), image.width * 3))
        throw std::runtime_error("write_png: cannot write " + path);
}

void write_visibility_png(const std::string& path, const VisibilityImage& image) {
    write_png(path, grey_image(image.width, image.height, image.value));
}

void write_hard_error_png(const std::string& path, const VisibilityImage& reference,
                          const std::vector<float>& technique, const RasterSurfaces* raster) {
    write_png(path, hard_error_image(reference, technique, raster));
}

void write_signed_error_png(const std::string& path, const VisibilityImage& reference,
                            const std::vector<float>& technique, const RasterSurfaces* raster, double full_scale) {
    write_png(path, signed_error_image(reference, technique, raster, full_scale));
}

}  // namespace antumbra::reference
