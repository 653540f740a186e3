// The control wired the right way round: `none` lights every pixel, so on the default
// scene its misclassified fraction must equal the reference's shadowed fraction of the
// same compared pixels, and every miss must be a missed shadow, none a false one.
#include <catch2/catch.hpp>

#include "host/antumbra_bridge.hpp"
#include "host/default_scene.hpp"
#include "host/egl_context.hpp"
#include "host/gbuffer.hpp"
#include "host/image_io.hpp"
#include "host/reference_bridge.hpp"

using namespace antumbra::host;
namespace ref = antumbra::reference;

TEST_CASE("none's misclassified fraction on the default scene is the reference's shadowed fraction", "[accuracy]") {
    EglContext egl;
    const GladGLContext& gl = egl.gl();
    Library lib;
    lib.scan_plugins();
    const Scene scene = default_scene();
    RegisteredScene registered(lib.get(), scene);
    SceneRenderer renderer(gl, scene);
    GBuffer gbuffer(gl, 192, 128);
    const Camera camera = standard_views(scene.bounds(), 192, 128).front();
    renderer.draw_gbuffer(gbuffer, camera);

    antumbra_technique* none = nullptr;
    check(antumbra_technique_create(lib.get(), lib.plugin("none"), &none), lib.get(), "create none");
    antumbra_frame_desc frame = gbuffer.frame(camera);
    check(antumbra_technique_render(none, registered.get(), registered.lights()[0], &frame, nullptr), lib.get(),
          "render none");
    antumbra_technique_destroy(none);
    const std::vector<float> lit = read_red_float(gl, gbuffer.visibility(), 192, 128);

    ref::Tracer tracer(to_reference(scene));
    ref::Settings settings;
    settings.progress = false;
    const ref::VisibilityImage reference = tracer.visibility(to_reference(camera), scene.lights[0], settings);
    const ref::RasterSurfaces raster = raster_surfaces(gl, gbuffer);
    const ref::HardMetrics m = ref::compare_hard(reference, lit, &raster);

    CHECK(m.compared > 5000);  // a third of the 192x128 frame shows surfaces
    CHECK(m.reference_shadowed > 200);  // the scene shows shadows to miss
    CHECK(m.misclassified == m.reference_shadowed);
    CHECK(m.missed_shadow == m.misclassified);
    CHECK(m.false_shadow == 0);
    CHECK(m.misclassified_fraction == Approx(m.reference_shadowed_fraction).epsilon(1e-12));
    // Rasterization and ray tracing agree on which surface almost every pixel sees.
    CHECK(double(m.silhouette) < 0.03 * double(m.covered));
}
