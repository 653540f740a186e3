// Pictures of visibility and of a technique's error against the reference, as PNG.
// Images are built with row 0 at the bottom like every image here, and written top row
// first, as PNG viewers expect.
#ifndef ANTUMBRA_REFERENCE_ERROR_IMAGES_HPP
#define ANTUMBRA_REFERENCE_ERROR_IMAGES_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "reference/images.hpp"
#include "reference/metrics.hpp"

namespace antumbra::reference {

struct Rgb {
    uint8_t r = 0, g = 0, b = 0;
    bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
};

// The colours of the error images (also stated in docs/accuracy.md).
namespace palette {
inline constexpr Rgb background{0, 0, 0};
inline constexpr Rgb agree_lit{200, 200, 200};
inline constexpr Rgb agree_shadowed{80, 80, 80};
inline constexpr Rgb missed_shadow{230, 30, 30};   // red: technique lit, reference shadowed
inline constexpr Rgb false_shadow{30, 90, 255};    // blue: technique shadowed, reference lit
inline constexpr Rgb silhouette{255, 190, 0};      // amber: raster and ray see different surfaces
inline constexpr Rgb back_facing{30, 80, 30};      // dark green: light behind the surface, not compared
inline constexpr Rgb not_finite{255, 0, 255};      // magenta: the technique wrote NaN or Inf
}  // namespace palette

struct RgbImage {
    int width = 0;
    int height = 0;
    std::vector<Rgb> pixels;  // row 0 at the bottom
};

// Hard shadows: agreement in the grey of the reference class, missed and false shadows,
// silhouette and back-facing pixels in their palette colours, background black.
RgbImage hard_error_image(const VisibilityImage& reference, const std::vector<float>& technique,
                          const RasterSurfaces* raster = nullptr);

// Fractional results (soft shadows, AO): compared pixels in the grey of the reference
// value, tinted red where the technique is brighter (e = technique - reference > 0, light
// where there should be shadow) and blue where it is darker, fully so at |e| >= full_scale.
RgbImage signed_error_image(const VisibilityImage& reference, const std::vector<float>& technique,
                            const RasterSurfaces* raster = nullptr, double full_scale = 0.25);

// Values in [0, 1] as grey (clamped; NaN and Inf magenta).
RgbImage grey_image(int width, int height, const std::vector<float>& values);

// Throws std::runtime_error when the file cannot be written.
void write_png(const std::string& path, const RgbImage& image);

void write_visibility_png(const std::string& path, const VisibilityImage& image);
void write_hard_error_png(const std::string& path, const VisibilityImage& reference,
                          const std::vector<float>& technique, const RasterSurfaces* raster = nullptr);
void write_signed_error_png(const std::string& path, const VisibilityImage& reference,
                            const std::vector<float>& technique, const RasterSurfaces* raster = nullptr,
                            double full_scale = 0.25);

}  // namespace antumbra::reference

#endif
