// The error images: each pixel class in its palette colour, signs of soft errors as
// tints, and PNG files written top row first.
#include <cmath>
#include <limits>

#include <catch2/catch.hpp>
#include <stb_image.h>

#include "test_scenes.hpp"

using namespace antumbra::reference;
using namespace antumbra::reference::testing;

namespace {

Rgb decoded(const unsigned char* rgb, int width, int column, int png_row) {
    const unsigned char* p = rgb + 3 * (png_row * width + column);
    return {p[0], p[1], p[2]};
}

}  // namespace

TEST_CASE("hard error image: agreement in grey, misses and false shadows in colour", "[reference][images]") {
    const VisibilityImage reference = eight_pixel_reference();
    const std::vector<float> technique = {1.0f, 0.9f, 0.7f, 0.1f, 1.0f, 0.4f, 0.6f, kNaN};
    RasterSurfaces raster{reference.instance, reference.triangle};
    raster.triangle[6] = 9;
    const RgbImage image = hard_error_image(reference, technique, &raster);
    CHECK(image.pixels[0] == palette::background);
    CHECK(image.pixels[1] == palette::agree_lit);
    CHECK(image.pixels[2] == palette::missed_shadow);
    CHECK(image.pixels[3] == palette::agree_shadowed);
    CHECK(image.pixels[4] == palette::back_facing);
    CHECK(image.pixels[5] == palette::false_shadow);
    CHECK(image.pixels[6] == palette::silhouette);
    CHECK(image.pixels[7] == palette::not_finite);
}

TEST_CASE("signed error image: brighter than the reference red, darker blue, exact in grey", "[reference][images]") {
    VisibilityImage reference = eight_pixel_reference();
    reference.value = {1, 0.5f, 0.5f, 0.5f, 0, 0.2f, 0.8f, 0.5f};
    const std::vector<float> technique = {1.0f, 0.5f, 0.6f, 0.4f, 0.0f, 0.9f, 0.0f, 0.5f};
    const RgbImage image = signed_error_image(reference, technique, nullptr, 0.25);
    const Rgb exact = image.pixels[1];
    CHECK(exact.r == exact.g);
    CHECK(exact.g == exact.b);
    CHECK(image.pixels[2].r > image.pixels[2].b);  // +0.1: technique too bright
    CHECK(image.pixels[3].b > image.pixels[3].r);  // -0.1: technique too dark
    CHECK(image.pixels[5] == palette::missed_shadow);  // +0.7, beyond full scale
    CHECK(image.pixels[6] == palette::false_shadow);   // -0.8
    CHECK(image.pixels[4] == palette::back_facing);
}

TEST_CASE("PNG files are written top row first", "[reference][images]") {
    TemporaryDirectory directory;
    const VisibilityImage reference = eight_pixel_reference();
    const std::string path = (directory.path() / "hard.png").string();
    write_hard_error_png(path, reference, reference.value);
    int width = 0, height = 0, channels = 0;
    unsigned char* rgb = stbi_load(path.c_str(), &width, &height, &channels, 3);
    REQUIRE(rgb);
    CHECK(width == 4);
    CHECK(height == 2);
    CHECK(decoded(rgb, width, 0, 0) == palette::back_facing);  // image row 1 (top) first
    CHECK(decoded(rgb, width, 1, 0) == palette::agree_lit);
    CHECK(decoded(rgb, width, 0, 1) == palette::background);   // image row 0 last
    CHECK(decoded(rgb, width, 2, 1) == palette::agree_shadowed);
    stbi_image_free(rgb);

    const std::string grey_path = (directory.path() / "visibility.png").string();
    VisibilityImage ramp = reference;
    ramp.value = {0.0f, 0.5f, 1.0f, 2.0f, -1.0f, 0.25f, 0.75f, kNaN};
    write_visibility_png(grey_path, ramp);
    unsigned char* grey = stbi_load(grey_path.c_str(), &width, &height, &channels, 3);
    REQUIRE(grey);
    CHECK(decoded(grey, width, 1, 1).g == 128);
    CHECK(decoded(grey, width, 3, 1).g == 255);  // clamped
    CHECK(decoded(grey, width, 0, 0).g == 0);    // clamped
    CHECK(decoded(grey, width, 3, 0) == palette::not_finite);
    stbi_image_free(grey);

    CHECK_THROWS_AS(write_visibility_png((directory.path() / "missing" / "x.png").string(), reference),
                    std::runtime_error);
}
