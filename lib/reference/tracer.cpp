#include "reference/tracer.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>

#include "reference/ambient_accessibility.hpp"
#include "reference/camera_rays.hpp"
#include "reference/embree_scene.hpp"
#include "reference/light_model.hpp"
#include "reference/light_visibility.hpp"
#include "reference/ray_queries.hpp"
#include "reference/row_scheduler.hpp"
#include "reference/sampling.hpp"

namespace antumbra::reference {
namespace {

// Purposes of the per-pixel random streams, so that area-light and ambient samples of a
// pixel are independent.
constexpr uint64_t kAreaLightStream = 1;
constexpr uint64_t kAmbientStream = 2;

Digest digest_of(const Scene& scene) {
    ContentHasher hasher;
    hasher.u64(scene.meshes.size());
    for (const Mesh& mesh : scene.meshes) {
        hasher.u64(mesh.positions.size()).bytes(mesh.positions.data(), mesh.positions.size() * sizeof(float));
        hasher.u64(mesh.indices.size()).bytes(mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t));
    }
    hasher.u64(scene.instances.size());
    for (const Instance& instance : scene.instances) hasher.u64(instance.mesh).mat4(instance.model).u64(instance.flags);
    return hasher.finish();
}

void check_settings(const Settings& settings) {
    if (settings.area_samples < 1) throw std::invalid_argument("reference settings: area_samples must be >= 1");
    if (settings.ao_samples < 1) throw std::invalid_argument("reference settings: ao_samples must be >= 1");
    if (!(settings.ao_radius > 0.0)) throw std::invalid_argument("reference settings: ao_radius must be > 0");
    if (settings.threads < 0) throw std::invalid_argument("reference settings: threads must be >= 0");
}

const char* light_name(antumbra_light_type type) {
    switch (type) {
    case ANTUMBRA_LIGHT_DIRECTIONAL: return "directional light";
    case ANTUMBRA_LIGHT_SPOT: return "spot light";
    case ANTUMBRA_LIGHT_POINT: return "point light";
    case ANTUMBRA_LIGHT_AREA_RECT: return "rect light";
    case ANTUMBRA_LIGHT_AREA_DISC: return "disc light";
    case ANTUMBRA_LIGHT_AREA_SPHERE: return "sphere light";
    default: return "light";
    }
}

std::string size_text(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

void print_summary(const std::string& label, const TraceStats& stats) {
    std::fprintf(stderr, "%s: %.3f M rays in %.2f s, %.2f M rays/s on %d threads\n", label.c_str(),
                 double(stats.rays()) * 1e-6, stats.seconds, stats.rays_per_second() * 1e-6, stats.threads);
}

VisibilityImage blank_visibility(int width, int height) {
    VisibilityImage image;
    image.width = width;
    image.height = height;
    const size_t n = size_t(width) * size_t(height);
    image.value.assign(n, 1.0f);
    image.pixel_class.assign(n, PixelClass::background);
    image.instance.assign(n, kNoInstance);
    image.triangle.assign(n, kNoTriangle);
    return image;
}

using FindSurface = std::function<SurfaceHit(int x, int y, RayCounts& counts)>;
using Shade = std::function<PointVisibility(const SurfaceHit& hit, size_t pixel, RayCounts& counts)>;

}  // namespace

struct Tracer::Impl {
    explicit Impl(const Scene& scene) : embree(scene), queries(embree), digest(digest_of(scene)) {}

    VisibilityImage render(int width, int height, const Settings& settings, const std::string& label,
                           const FindSurface& find_surface, const Shade& shade) {
        VisibilityImage image = blank_visibility(width, height);
        image.stats = run_rows(height, settings.threads, label, settings.progress, [&](int y, RayCounts& counts) {
            for (int x = 0; x < width; ++x) {
                const size_t pixel = size_t(y) * size_t(width) + size_t(x);
                const SurfaceHit hit = find_surface(x, y, counts);
                if (!hit.covered) continue;
                const PointVisibility v = shade(hit, pixel, counts);
                image.value[pixel] = v.value;
                image.pixel_class[pixel] = v.pixel_class;
                image.instance[pixel] = int32_t(hit.instance);
                image.triangle[pixel] = hit.triangle;
            }
        });
        finish(label, image.stats, settings);
        return image;
    }

    void finish(const std::string& label, const TraceStats& stats, const Settings& settings) {
        total += stats;
        if (settings.print_summary) print_summary(label, stats);
    }

    FindSurface trace_from(const CameraRays& rays) const {
        return [this, &rays](int x, int y, RayCounts& counts) {
            ++counts.primary;
            return queries.nearest_surface(rays.pixel_ray(x, y));
        };
    }

    FindSurface read_from(const SurfaceImage& surfaces) const {
        return [this, &surfaces](int x, int y, RayCounts&) {
            const size_t pixel = size_t(y) * size_t(surfaces.width) + size_t(x);
            return queries.surface_at(surfaces.instance[pixel], surfaces.triangle[pixel], surfaces.position[pixel],
                                      surfaces.normal[pixel]);
        };
    }

    Shade light_shader(const LightModel& light, const Settings& settings) const {
        if (light.is_area()) {
            return [this, &light, &settings](const SurfaceHit& hit, size_t pixel, RayCounts& counts) {
                return area_light_visibility(queries, hit, light, settings.area_samples,
                                             stream_seed(settings.seed, pixel, kAreaLightStream), counts);
            };
        }
        return [this, &light](const SurfaceHit& hit, size_t, RayCounts& counts) {
            return hard_light_visibility(queries, hit, light, counts);
        };
    }

    Shade ambient_shader(const Settings& settings) const {
        return [this, &settings](const SurfaceHit& hit, size_t pixel, RayCounts& counts) {
            const float a = ambient_accessibility(queries, hit, settings.ao_samples, settings.ao_radius,
                                                  stream_seed(settings.seed, pixel, kAmbientStream), counts);
            return PointVisibility{a, PixelClass::front_facing};
        };
    }

    EmbreeScene embree;
    RayQueries queries;
    Digest digest;
    TraceStats total;
};

namespace {

void check_surface_image(const SurfaceImage& s) {
    const size_t n = size_t(s.width) * size_t(s.height);
    if (s.width <= 0 || s.height <= 0 || s.instance.size() != n || s.triangle.size() != n || s.position.size() != n ||
        s.normal.size() != n)
        throw std::invalid_argument("reference: the surface image's arrays do not match its size");
}

std::string light_label(const char* what, const LightModel& light, const Settings& settings, int w, int h) {
    std::string label = std::string("antumbra reference: ") + what + " (" + light_name(light.type);
    if (light.is_area()) {
        const int k = strata_per_side(settings.area_samples);
        label += ", " + std::to_string(k * k) + " samples";
    }
    return label + ") " + size_text(w, h);
}

std::string ambient_label(const char* what, const Settings& settings, int w, int h) {
    const int k = strata_per_side(settings.ao_samples);
    char radius[32];
    std::snprintf(radius, sizeof radius, "%g", settings.ao_radius);
    return std::string("antumbra reference: ") + what + " (" + std::to_string(k * k) + " samples, radius " + radius +
           ") " + size_text(w, h);
}

}  // namespace

Tracer::Tracer(const Scene& scene) : impl_(std::make_unique<Impl>(scene)) {}
Tracer::~Tracer() = default;
Tracer::Tracer(Tracer&&) noexcept = default;
Tracer& Tracer::operator=(Tracer&&) noexcept = default;

SurfaceImage Tracer::surfaces(const Camera& camera, const Settings& settings) {
    check_settings(settings);
    const CameraRays rays(camera);
    SurfaceImage image;
    image.width = camera.width;
    image.height = camera.height;
    const size_t n = size_t(camera.width) * size_t(camera.height);
    image.instance.assign(n, kNoInstance);
    image.triangle.assign(n, kNoTriangle);
    image.depth.assign(n, rays.background_depth());
    image.position.assign(n, glm::dvec3(0.0));
    image.normal.assign(n, glm::dvec3(0.0));
    const std::string label = "antumbra reference: surfaces " + size_text(camera.width, camera.height);
    const FindSurface find_surface = impl_->trace_from(rays);
    image.stats = run_rows(camera.height, settings.threads, label, settings.progress, [&](int y, RayCounts& counts) {
        for (int x = 0; x < camera.width; ++x) {
            const size_t pixel = size_t(y) * size_t(camera.width) + size_t(x);
            const SurfaceHit hit = find_surface(x, y, counts);
            if (!hit.covered) continue;
            image.instance[pixel] = int32_t(hit.instance);
            image.triangle[pixel] = hit.triangle;
            image.depth[pixel] = rays.window_depth(hit.position);
            image.position[pixel] = hit.position;
            image.normal[pixel] = hit.normal;
        }
    });
    impl_->finish(label, image.stats, settings);
    return image;
}

VisibilityImage Tracer::visibility(const Camera& camera, const antumbra_light_desc& light, const Settings& settings) {
    check_settings(settings);
    const LightModel model = make_light_model(light);
    const CameraRays rays(camera);
    return impl_->render(camera.width, camera.height, settings,
                         light_label("visibility", model, settings, camera.width, camera.height),
                         impl_->trace_from(rays), impl_->light_shader(model, settings));
}

VisibilityImage Tracer::visibility(const SurfaceImage& surfaces, const antumbra_light_desc& light,
                                   const Settings& settings) {
    check_settings(settings);
    check_surface_image(surfaces);
    const LightModel model = make_light_model(light);
    return impl_->render(surfaces.width, surfaces.height, settings,
                         light_label("visibility", model, settings, surfaces.width, surfaces.height),
                         impl_->read_from(surfaces), impl_->light_shader(model, settings));
}

VisibilityImage Tracer::ambient_occlusion(const Camera& camera, const Settings& settings) {
    check_settings(settings);
    const CameraRays rays(camera);
    return impl_->render(camera.width, camera.height, settings,
                         ambient_label("ambient occlusion", settings, camera.width, camera.height),
                         impl_->trace_from(rays), impl_->ambient_shader(settings));
}

VisibilityImage Tracer::ambient_occlusion(const SurfaceImage& surfaces, const Settings& settings) {
    check_settings(settings);
    check_surface_image(surfaces);
    return impl_->render(surfaces.width, surfaces.height, settings,
                         ambient_label("ambient occlusion", settings, surfaces.width, surfaces.height),
                         impl_->read_from(surfaces), impl_->ambient_shader(settings));
}

const TraceStats& Tracer::total_stats() const { return impl_->total; }

const Digest& Tracer::scene_digest() const { return impl_->digest; }

}  // namespace antumbra::reference
