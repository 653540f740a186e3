// What the ssao tests share: one GL context and library with the ssao plugin loaded, host
// scenes registered with it and traced by the reference, an AO frame rendered into a
// G-buffer and read back with every pixel's world position, and the comparison with the
// ray-traced accessibility (docs/accuracy.md, "Ambient occlusion" and "Halo metric").
#pragma once

#include "host/antumbra_bridge.hpp"
#include "host/camera.hpp"
#include "host/egl_context.hpp"
#include "host/scene.hpp"

#include "reference/reference.hpp"

#include <glm/glm.hpp>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace ssaotest {

using antumbra::host::Camera;
using antumbra::host::Scene;

// The ssao plugin's parameters by name (unset ones keep their defaults).
using Params = std::map<std::string, double>;

struct AoFrame {
    int width = 0, height = 0;
    std::vector<float> ao;                 // the technique's output, row 0 at the bottom
    std::vector<int> instance;             // -1 = background
    std::vector<int> primitive;
    std::vector<glm::dvec3> world;         // from the depth buffer, in double
    antumbra::reference::RasterSurfaces raster;
    size_t index(int x, int y) const { return size_t(y) * size_t(width) + size_t(x); }
    bool covered(size_t i) const { return instance[i] >= 0; }
};

struct Comparison {
    antumbra::reference::SoftMetrics soft;
    antumbra::reference::HaloMetrics halo;
};

// A host scene registered with antumbra, its G-buffer renderer and its reference tracer.
class AoWorld {
public:
    explicit AoWorld(Scene scene);
    ~AoWorld();
    const Scene& scene() const { return scene_; }

    // Renders ssao with `params` (radius included) for `camera`. With `state_changes`, the
    // host first binds buffers of its own (shader storage binding 0, the indirect draw
    // buffer) and sets a point size with program point size on, and the GL state the
    // render call changed is listed there (empty: none).
    AoFrame render(const Camera& camera, const Params& params, bool with_normals = true,
                   std::vector<std::string>* state_changes = nullptr);
    // The reference accessibility for `camera` at `radius` (cached on disk), `samples` rays
    // per pixel, and seed.
    const antumbra::reference::VisibilityImage& reference(const Camera& camera, double radius, int samples = 256,
                                                          uint64_t seed = 1);
    // The frame against the reference of the same radius; the halo band at `radius`. With
    // `save_as` and $ANTUMBRA_TEST_OUT set, writes the signed error image there too.
    Comparison compare(const AoFrame& frame, const Camera& camera, double radius, int samples = 256,
                       const std::string& save_as = {});

    // 1 for the halo pixels of `camera` at separation `radius` (docs/accuracy.md, "Halo metric").
    std::vector<uint8_t> halo_mask(const Camera& camera, double radius);

private:
    const antumbra::reference::SurfaceImage& surfaces(const Camera& camera);
    struct Registered;
    Scene scene_;
    std::unique_ptr<Registered> registered_;
    std::unique_ptr<antumbra::reference::Tracer> tracer_;
    std::map<std::string, antumbra::reference::VisibilityImage> references_;
    std::map<std::string, antumbra::reference::SurfaceImage> surfaces_;
};

// The error an overhanging figure adds to its own halo band (docs/accuracy.md, "Halo
// excess"): over the halo pixels of `with` (the scene with the figure) that see the same
// instance in `without` (the same scene, the figure taken out), the technique's MAE with
// the figure, the MAE at the same pixels without it, and their difference. The halo metric
// counts the band's whole error, also what the planes there get wrong with no figure at
// all (a crease seen at a grazing angle); the difference is the part the figure causes,
// which is what a halo treatment can remove. The per-pixel noise pattern is the same in
// both renders, so it cancels in the difference.
struct HaloExcess {
    double with_figure = 0.0, without_figure = 0.0, excess = 0.0;
    size_t pixels = 0;
};
HaloExcess halo_excess(AoWorld& with, AoWorld& without, const Camera& camera, const Params& params, double radius);

// A camera looking from `eye` at `target`, width x height, finite far plane unless far <= 0.
Camera look_camera(const glm::dvec3& eye, const glm::dvec3& target, int width, int height, double fovy = 0.9,
                   double near_plane = 0.05, double far_plane = 100.0);

// Writes an AO image as a PNG under $ANTUMBRA_TEST_OUT (when set), for looking at failures.
void save(const std::string& name, const AoFrame& frame);

const char* const kMethods[] = {"crytek", "hemisphere", "thesis_disc", "horizon"};
const char* const kHalos[] = {"none", "attenuate", "range_discard", "two_layer"};

}  // namespace ssaotest
