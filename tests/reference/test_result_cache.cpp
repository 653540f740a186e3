// The on-disk result cache: a second request is a load, not a render; every input that
// changes the result changes the key and nothing else does; damaged files are re-traced;
// a disabled cache neither reads nor writes.
#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>

#include <catch2/catch.hpp>
#include <glm/ext/matrix_transform.hpp>

#include "test_scenes.hpp"

using namespace antumbra::reference;
using namespace antumbra::reference::testing;

namespace {

Scene small_scene(double sphere_height = 1.5) {
    Scene scene;
    scene.meshes.push_back(horizontal_rect(-4.0, 4.0, -4.0, 4.0));
    scene.meshes.push_back(uv_sphere({0.0, sphere_height, 0.0}, 1.0, 12, 24));
    scene.instances.push_back({0, glm::dmat4(1.0), 0});
    scene.instances.push_back({1, glm::dmat4(1.0), 0});
    return scene;
}

antumbra_light_desc small_rect_light() {
    return rect_light({0.5, 5.0, 0.0}, {0.0, -1.0, 0.0}, glm::dvec3(0.0), 2.0, 1.0);
}

Settings cache_settings() {
    Settings settings = test_settings();
    settings.area_samples = 16;
    settings.ao_samples = 16;
    return settings;
}

size_t files_in(const std::filesystem::path& directory) {
    size_t count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(directory)) count += entry.is_regular_file();
    return count;
}

// Sets an environment variable for the lifetime of the object, then restores it.
class ScopedEnvironment {
public:
    ScopedEnvironment(const char* name, const char* value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        if (value) setenv(name, value, 1);
        else unsetenv(name);
    }
    ~ScopedEnvironment() {
        if (old_) setenv(name_.c_str(), old_->c_str(), 1);
        else unsetenv(name_.c_str());
    }

private:
    std::string name_;
    std::optional<std::string> old_;
};

}  // namespace

TEST_CASE("a cached result is loaded, identical, without tracing", "[reference][cache]") {
    TemporaryDirectory directory;
    const ResultCache cache(directory.path());
    Tracer tracer(small_scene());
    const Camera camera = top_down_camera(0.0, 0.0, 4.0, 32);
    bool from_cache = true;
    const VisibilityImage first = visibility_cached(tracer, cache, camera, small_rect_light(), cache_settings(), &from_cache);
    CHECK_FALSE(from_cache);
    CHECK(std::filesystem::exists(cache.file_for(visibility_key(tracer, camera, small_rect_light(), cache_settings()))));
    const uint64_t rays_traced = tracer.total_stats().rays();

    const VisibilityImage second = visibility_cached(tracer, cache, camera, small_rect_light(), cache_settings(), &from_cache);
    CHECK(from_cache);
    CHECK(tracer.total_stats().rays() == rays_traced);
    CHECK(second.width == first.width);
    CHECK(second.height == first.height);
    CHECK(second.value == first.value);
    CHECK(second.pixel_class == first.pixel_class);
    CHECK(second.instance == first.instance);
    CHECK(second.triangle == first.triangle);
    CHECK(second.stats.rays() == first.stats.rays());
    CHECK(second.stats.seconds == first.stats.seconds);

    const VisibilityImage ao = ambient_occlusion_cached(tracer, cache, camera, cache_settings(), &from_cache);
    CHECK_FALSE(from_cache);
    const VisibilityImage ao_again = ambient_occlusion_cached(tracer, cache, camera, cache_settings(), &from_cache);
    CHECK(from_cache);
    CHECK(ao_again.value == ao.value);
    CHECK(files_in(directory.path()) == 2);
}

TEST_CASE("the key changes with what changes the result, and only with that", "[reference][cache]") {
    Tracer tracer(small_scene());
    Tracer moved(small_scene(1.6));
    const Camera camera = top_down_camera(0.0, 0.0, 4.0, 32);
    const Settings settings = cache_settings();
    const antumbra_light_desc rect = small_rect_light();
    const Digest key = visibility_key(tracer, camera, rect, settings);

    CHECK(visibility_key(moved, camera, rect, settings) != key);
    Camera wider = camera;
    wider.width = 33;
    CHECK(visibility_key(tracer, wider, rect, settings) != key);
    antumbra_light_desc nudged = rect;
    nudged.position[0] += 1e-9;
    CHECK(visibility_key(tracer, camera, nudged, settings) != key);
    Settings other_seed = settings;
    other_seed.seed = 2;
    CHECK(visibility_key(tracer, camera, rect, other_seed) != key);
    Settings more_samples = settings;
    more_samples.area_samples = 25;
    CHECK(visibility_key(tracer, camera, rect, more_samples) != key);

    // Not: threads, progress, sample counts that round to the same square, a direction's length.
    Settings other_threads = settings;
    other_threads.threads = 1;
    other_threads.progress = true;
    other_threads.area_samples = 17;
    CHECK(visibility_key(tracer, camera, rect, other_threads) == key);
    antumbra_light_desc longer = rect;
    longer.direction[1] = -3.0;
    CHECK(visibility_key(tracer, camera, longer, settings) == key);
    // A hard light does not depend on the area samples or the seed.
    const antumbra_light_desc sun = directional_light({0.3, -1.0, 0.2});
    CHECK(visibility_key(tracer, camera, sun, settings) == visibility_key(tracer, camera, sun, other_seed));
    // Ambient occlusion depends on its radius.
    Settings wider_ao = settings;
    wider_ao.ao_radius = 2.0;
    CHECK(ambient_occlusion_key(tracer, camera, wider_ao) != ambient_occlusion_key(tracer, camera, settings));
}

TEST_CASE("a damaged cache file is traced again and replaced", "[reference][cache]") {
    TemporaryDirectory directory;
    const ResultCache cache(directory.path());
    Tracer tracer(small_scene());
    const Camera camera = top_down_camera(0.0, 0.0, 4.0, 16);
    const Settings settings = cache_settings();
    const VisibilityImage original = visibility_cached(tracer, cache, camera, small_rect_light(), settings);
    const std::filesystem::path file = cache.file_for(visibility_key(tracer, camera, small_rect_light(), settings));
    std::filesystem::resize_file(file, std::filesystem::file_size(file) / 2);
    CHECK_FALSE(cache.load(visibility_key(tracer, camera, small_rect_light(), settings)).has_value());
    bool from_cache = true;
    const VisibilityImage again = visibility_cached(tracer, cache, camera, small_rect_light(), settings, &from_cache);
    CHECK_FALSE(from_cache);
    CHECK(again.value == original.value);
    visibility_cached(tracer, cache, camera, small_rect_light(), settings, &from_cache);
    CHECK(from_cache);
}

TEST_CASE("a disabled cache neither reads nor writes", "[reference][cache]") {
    TemporaryDirectory directory;
    Tracer tracer(small_scene());
    const Camera camera = top_down_camera(0.0, 0.0, 4.0, 16);
    const ResultCache off = ResultCache::disabled();
    CHECK_FALSE(off.enabled());
    bool from_cache = true;
    visibility_cached(tracer, off, camera, small_rect_light(), cache_settings(), &from_cache);
    CHECK_FALSE(from_cache);
    visibility_cached(tracer, off, camera, small_rect_light(), cache_settings(), &from_cache);
    CHECK_FALSE(from_cache);
    CHECK(files_in(directory.path()) == 0);
}

TEST_CASE("the cache directory comes from the environment", "[reference][cache]") {
    {
        ScopedEnvironment named("ANTUMBRA_REFERENCE_CACHE", "/tmp/antumbra-named-cache");
        CHECK(ResultCache::from_environment().directory() == "/tmp/antumbra-named-cache");
    }
    {
        ScopedEnvironment off("ANTUMBRA_REFERENCE_CACHE", "off");
        CHECK_FALSE(ResultCache::from_environment().enabled());
    }
    {
        ScopedEnvironment unnamed("ANTUMBRA_REFERENCE_CACHE", nullptr);
        ScopedEnvironment xdg("XDG_CACHE_HOME", "/tmp/xdg");
        CHECK(ResultCache::from_environment().directory() == "/tmp/xdg/antumbra/reference");
    }
    {
        ScopedEnvironment unnamed("ANTUMBRA_REFERENCE_CACHE", nullptr);
        ScopedEnvironment xdg("XDG_CACHE_HOME", nullptr);
        ScopedEnvironment home("HOME", "/home/someone");
        CHECK(ResultCache::from_environment().directory() == "/home/someone/.cache/antumbra/reference");
    }
}
