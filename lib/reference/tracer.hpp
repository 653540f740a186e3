// The ray-traced reference: what a perfect technique would output for a scene, a camera
// and a light, computed on the CPU with Embree, independently of rasterization. The
// definitions it implements are stated in docs/accuracy.md.
#ifndef ANTUMBRA_REFERENCE_TRACER_HPP
#define ANTUMBRA_REFERENCE_TRACER_HPP

#include <memory>

#include <antumbra/antumbra.h>

#include "reference/camera.hpp"
#include "reference/content_hash.hpp"
#include "reference/images.hpp"
#include "reference/scene.hpp"
#include "reference/settings.hpp"

namespace antumbra::reference {

// A tracer renders one image at a time, on all the threads Settings::threads asks for;
// call it from one thread (or guard it), as its total_stats() is updated by each render.
class Tracer {
public:
    // Copies what it needs of the scene and builds the acceleration structure once; one
    // tracer serves any number of cameras and lights. Throws std::invalid_argument for a
    // malformed scene, std::runtime_error when Embree fails.
    explicit Tracer(const Scene& scene);
    ~Tracer();
    Tracer(Tracer&&) noexcept;
    Tracer& operator=(Tracer&&) noexcept;

    // Which surface each pixel sees (one primary ray per pixel centre).
    SurfaceImage surfaces(const Camera& camera, const Settings& settings = {});

    // Visibility of one light per pixel: 0/1 for directional, spot and point lights, the
    // visible fraction of the emitter for rect, disc and sphere lights. Throws
    // std::invalid_argument for an invalid camera or light (ANTUMBRA_LIGHT_NONE included).
    VisibilityImage visibility(const Camera& camera, const antumbra_light_desc& light, const Settings& settings = {});
    // The same from surfaces already traced (several lights, one camera).
    VisibilityImage visibility(const SurfaceImage& surfaces, const antumbra_light_desc& light,
                               const Settings& settings = {});

    // Ambient accessibility per pixel (1 open, 0 occluded) within settings.ao_radius.
    VisibilityImage ambient_occlusion(const Camera& camera, const Settings& settings = {});
    VisibilityImage ambient_occlusion(const SurfaceImage& surfaces, const Settings& settings = {});

    // Everything traced by this tracer so far.
    const TraceStats& total_stats() const;

    // A digest of the meshes, instances and flags the tracer was built from.
    const Digest& scene_digest() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace antumbra::reference

#endif
