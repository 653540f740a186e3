// What a reference render produces. Every per-pixel vector has width * height entries,
// pixel (x, y) at index y * width + x, row 0 at the bottom (OpenGL's order).
#ifndef ANTUMBRA_REFERENCE_IMAGES_HPP
#define ANTUMBRA_REFERENCE_IMAGES_HPP

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace antumbra::reference {

inline constexpr int32_t kNoInstance = -1;            // background in instance ids
inline constexpr uint32_t kNoTriangle = 0xFFFFFFFFu;  // background in triangle ids

// What one render cost. Rays are counted as traced (primary, shadow and ambient rays
// alike); seconds is wall-clock time of the render, so rays_per_second() is the
// throughput of all threads together.
struct TraceStats {
    uint64_t primary_rays = 0;
    uint64_t shadow_rays = 0;
    uint64_t ambient_rays = 0;
    double seconds = 0.0;
    int threads = 0;

    uint64_t rays() const { return primary_rays + shadow_rays + ambient_rays; }
    double rays_per_second() const { return seconds > 0.0 ? double(rays()) / seconds : 0.0; }
    TraceStats& operator+=(const TraceStats& other) {
        primary_rays += other.primary_rays;
        shadow_rays += other.shadow_rays;
        ambient_rays += other.ambient_rays;
        seconds += other.seconds;
        threads = other.threads > threads ? other.threads : threads;
        return *this;
    }
};

// Which surface each pixel sees: the nearest hit of the pixel-centre ray inside the view
// frustum over every instance that is not HIDDEN (NO_CAST ones included).
struct SurfaceImage {
    int width = 0;
    int height = 0;
    std::vector<int32_t> instance;      // index into Scene::instances, or kNoInstance
    std::vector<uint32_t> triangle;     // triangle within the instance's mesh, or kNoTriangle
    std::vector<double> depth;          // window depth in [0, 1] as GL writes it; background:
                                        // the depth of the far end of the frustum (the value
                                        // a host clears to: 1, or 0 for reversed depth)
    std::vector<glm::dvec3> position;   // world position of the hit; zero for background
    std::vector<glm::dvec3> normal;     // unit geometric normal facing the camera; zero for
                                        // background
    TraceStats stats;

    bool covered(size_t pixel) const { return instance[pixel] != kNoInstance; }
};

// The class of a pixel for one light.
enum class PixelClass : uint8_t {
    background = 0,   // no surface: visibility 1, not compared
    front_facing = 1, // a surface on whose camera side the light is (at least partly)
    back_facing = 2   // a surface whose camera side the light never reaches (N.L <= 0 for
                      // the whole light): any shading model zeroes direct light here, so
                      // the metrics count these pixels apart
};

// Visibility of a light (1 lit, 0 shadowed, fractions for area lights), or ambient
// accessibility (1 open, 0 occluded), per pixel, with the surface ids the metrics need to
// tell where rasterization saw another surface.
struct VisibilityImage {
    int width = 0;
    int height = 0;
    std::vector<float> value;
    std::vector<PixelClass> pixel_class;
    std::vector<int32_t> instance;
    std::vector<uint32_t> triangle;
    TraceStats stats;

    bool covered(size_t pixel) const { return instance[pixel] != kNoInstance; }
};

}  // namespace antumbra::reference

#endif
