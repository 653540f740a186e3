#include "reference/result_cache.hpp"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <system_error>
#include <utility>

#include <unistd.h>

#include "reference/light_model.hpp"
#include "reference/sampling.hpp"

namespace antumbra::reference {
namespace {

constexpr char kMagic[8] = {'A', 'N', 'T', 'R', 'E', 'F', 'C', '1'};
constexpr uint64_t kVisibilityKind = 1;
constexpr uint64_t kAmbientKind = 2;

struct FileHeader {
    char magic[8];
    uint64_t algorithm_version;
    uint64_t key_high;
    uint64_t key_low;
    int32_t width;
    int32_t height;
    uint64_t primary_rays;
    uint64_t shadow_rays;
    uint64_t ambient_rays;
    double seconds;
    int32_t threads;
    int32_t reserved;
};

ContentHasher& hash_camera(ContentHasher& h, const Camera& camera) {
    return h.mat4(camera.view).mat4(camera.projection).u64(uint64_t(camera.width)).u64(uint64_t(camera.height))
        .u64(camera.depth_range);
}

ContentHasher& hash_vec(ContentHasher& h, const glm::dvec3& v) { return h.f64(v.x).f64(v.y).f64(v.z); }

template <typename T>
bool read_array(std::ifstream& in, std::vector<T>& out, size_t n) {
    out.resize(n);
    return bool(in.read(reinterpret_cast<char*>(out.data()), std::streamsize(n * sizeof(T))));
}

template <typename T>
void write_array(std::ofstream& out, const std::vector<T>& values) {
    out.write(reinterpret_cast<const char*>(values.data()), std::streamsize(values.size() * sizeof(T)));
}

}  // namespace

ResultCache ResultCache::from_environment() {
    if (const char* named = std::getenv("ANTUMBRA_REFERENCE_CACHE"); named && *named) {
        if (std::strcmp(named, "off") == 0) return disabled();
        return ResultCache(named);
    }
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
        return ResultCache(std::filesystem::path(xdg) / "antumbra" / "reference");
    if (const char* home = std::getenv("HOME"); home && *home)
        return ResultCache(std::filesystem::path(home) / ".cache" / "antumbra" / "reference");
    return disabled();
}

ResultCache ResultCache::disabled() { return ResultCache(); }

ResultCache::ResultCache(std::filesystem::path directory) : directory_(std::move(directory)), enabled_(true) {}

std::filesystem::path ResultCache::file_for(const Digest& key) const { return directory_ / (key.hex() + ".vis"); }

std::optional<VisibilityImage> ResultCache::load(const Digest& key) const {
    if (!enabled_) return std::nullopt;
    std::ifstream in(file_for(key), std::ios::binary);
    if (!in) return std::nullopt;
    FileHeader header{};
    if (!in.read(reinterpret_cast<char*>(&header), sizeof header)) return std::nullopt;
    if (std::memcmp(header.magic, kMagic, sizeof kMagic) != 0 || header.algorithm_version != kReferenceAlgorithmVersion ||
        header.key_high != key.high || header.key_low != key.low || header.width <= 0 || header.height <= 0)
        return std::nullopt;
    VisibilityImage image;
    image.width = header.width;
    image.height = header.height;
    const size_t n = size_t(header.width) * size_t(header.height);
    if (!read_array(in, image.value, n) || !read_array(in, image.pixel_class, n) || !read_array(in, image.instance, n) ||
        !read_array(in, image.triangle, n))
        return std::nullopt;
    if (in.peek() != std::char_traits<char>::eof()) return std::nullopt;
    for (PixelClass c : image.pixel_class)
        if (uint8_t(c) > uint8_t(PixelClass::back_facing)) return std::nullopt;
    image.stats.primary_rays = header.primary_rays;
    image.stats.shadow_rays = header.shadow_rays;
    image.stats.ambient_rays = header.ambient_rays;
    image.stats.seconds = header.seconds;
    image.stats.threads = header.threads;
    return image;
}

void ResultCache::store(const Digest& key, const VisibilityImage& image) const {
    if (!enabled_) return;
    static std::atomic<unsigned> writes{0};
    const std::filesystem::path final_path = file_for(key);
    const std::filesystem::path temporary = final_path.string() + ".tmp-" + std::to_string(getpid()) + "-" +
                                            std::to_string(writes++);
    std::error_code error;
    std::filesystem::create_directories(directory_, error);
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        FileHeader header{};
        std::memcpy(header.magic, kMagic, sizeof kMagic);
        header.algorithm_version = kReferenceAlgorithmVersion;
        header.key_high = key.high;
        header.key_low = key.low;
        header.width = image.width;
        header.height = image.height;
        header.primary_rays = image.stats.primary_rays;
        header.shadow_rays = image.stats.shadow_rays;
        header.ambient_rays = image.stats.ambient_rays;
        header.seconds = image.stats.seconds;
        header.threads = image.stats.threads;
        out.write(reinterpret_cast<const char*>(&header), sizeof header);
        write_array(out, image.value);
        write_array(out, image.pixel_class);
        write_array(out, image.instance);
        write_array(out, image.triangle);
        out.close();
        if (!out) {
            std::fprintf(stderr, "antumbra reference: cannot write the cache file %s\n", temporary.c_str());
            std::filesystem::remove(temporary, error);
            return;
        }
    }
    std::filesystem::rename(temporary, final_path, error);
    if (error) {
        std::fprintf(stderr, "antumbra reference: cannot move %s into the cache: %s\n", temporary.c_str(),
                     error.message().c_str());
        std::filesystem::remove(temporary, error);
    }
}

Digest visibility_key(const Tracer& tracer, const Camera& camera, const antumbra_light_desc& light,
                      const Settings& settings) {
    const LightModel model = make_light_model(light);
    ContentHasher h;
    h.u64(kReferenceAlgorithmVersion).u64(kVisibilityKind).digest(tracer.scene_digest());
    hash_camera(h, camera);
    h.u64(model.type).u64(model.casts_shadows ? 1 : 0);
    hash_vec(h, model.position);
    hash_vec(h, model.direction);
    hash_vec(h, model.up);
    hash_vec(h, model.right);
    h.f64(model.range).f64(model.cos_spot_angle).f64(model.width).f64(model.height).f64(model.radius);
    if (model.is_area()) h.u64(uint64_t(strata_per_side(settings.area_samples))).u64(settings.seed);
    return h.finish();
}

Digest ambient_occlusion_key(const Tracer& tracer, const Camera& camera, const Settings& settings) {
    ContentHasher h;
    h.u64(kReferenceAlgorithmVersion).u64(kAmbientKind).digest(tracer.scene_digest());
    hash_camera(h, camera);
    h.u64(uint64_t(strata_per_side(settings.ao_samples))).f64(settings.ao_radius).u64(settings.seed);
    return h.finish();
}

VisibilityImage visibility_cached(Tracer& tracer, const ResultCache& cache, const Camera& camera,
                                  const antumbra_light_desc& light, const Settings& settings, bool* from_cache) {
    const Digest key = visibility_key(tracer, camera, light, settings);
    if (std::optional<VisibilityImage> hit = cache.load(key)) {
        if (from_cache) *from_cache = true;
        return std::move(*hit);
    }
    VisibilityImage image = tracer.visibility(camera, light, settings);
    cache.store(key, image);
    if (from_cache) *from_cache = false;
    return image;
}

VisibilityImage ambient_occlusion_cached(Tracer& tracer, const ResultCache& cache, const Camera& camera,
                                         const Settings& settings, bool* from_cache) {
    const Digest key = ambient_occlusion_key(tracer, camera, settings);
    if (std::optional<VisibilityImage> hit = cache.load(key)) {
        if (from_cache) *from_cache = true;
        return std::move(*hit);
    }
    VisibilityImage image = tracer.ambient_occlusion(camera, settings);
    cache.store(key, image);
    if (from_cache) *from_cache = false;
    return image;
}

}  // namespace antumbra::reference
