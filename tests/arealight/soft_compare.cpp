#include "soft_compare.hpp"

#include "scenes.hpp"

#include "host/default_scene.hpp"
#include "host/reference_bridge.hpp"

#include <cstdlib>
#include <cstring>

namespace arealighttest {

Scene model_with_light(const char* model, const char* name, antumbra_light_type type, double size_scale) {
    Scene s = model_on_ground(model, name);
    antumbra_light_desc l = antumbra::host::area_light_for(s.bounds(), type);
    l.size[0] *= size_scale;
    l.size[1] *= size_scale;
    s.lights = {l};
    return s;
}

Camera close_view(const Scene& s, int size) {
    const double d = s.bounds().radius() / 2.1;
    return look_camera({1.1 * d, 0.8 * d, 1.5 * d}, {0.0, 0.25 * d, 0.0}, size, 0.9, 0.01 * d, 20.0 * d);
}

SoftWorld::SoftWorld(Scene scene)
    : world_(scene),
      tracer_(std::make_unique<ref::Tracer>(antumbra::host::to_reference(scene))),
      cache_(ref::ResultCache::from_environment()) {}

const ref::VisibilityImage& SoftWorld::reference(size_t light, const Camera& camera, int samples, uint64_t seed) {
    std::string key = std::to_string(light) + "/" + std::to_string(samples) + "/" + std::to_string(seed) + "/";
    key.append(reinterpret_cast<const char*>(&camera.view), sizeof camera.view);
    key.append(reinterpret_cast<const char*>(&camera.projection), sizeof camera.projection);
    for (auto& [k, image] : images_)
        if (k == key) return image;
    ref::Settings settings;
    settings.progress = false;
    settings.area_samples = samples;
    settings.seed = seed;
    images_.emplace_back(key, ref::visibility_cached(*tracer_, cache_, antumbra::host::to_reference(camera),
                                                     world_.scene().lights.at(light), settings));
    return images_.back().second;
}

Soft SoftWorld::compare(Technique& technique, size_t light, const Camera& camera, const std::string& save_as) {
    Soft s;
    s.frame = render(world_, technique, world_.light(light), camera);
    s.reference = reference(light, camera);
    s.raster = raster_surfaces(s.frame);
    s.metrics = ref::compare_soft(s.reference, s.frame.visibility, &s.raster);
    if (!save_as.empty()) {
        save_mask(save_as, s.frame);
        if (const char* dir = std::getenv("ANTUMBRA_TEST_OUT"); dir && *dir)
            ref::write_signed_error_png(std::string(dir) + "/" + save_as + "_error.png", s.reference,
                                        s.frame.visibility, &s.raster);
    }
    return s;
}

}  // namespace arealighttest
