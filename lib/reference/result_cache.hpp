// Reference images kept on disk, keyed by a digest of everything they depend on, so a
// benchmark rerun loads in milliseconds what took minutes to trace.
#ifndef ANTUMBRA_REFERENCE_RESULT_CACHE_HPP
#define ANTUMBRA_REFERENCE_RESULT_CACHE_HPP

#include <cstdint>
#include <filesystem>
#include <optional>

#include <antumbra/antumbra.h>

#include "reference/camera.hpp"
#include "reference/content_hash.hpp"
#include "reference/images.hpp"
#include "reference/settings.hpp"
#include "reference/tracer.hpp"

namespace antumbra::reference {

// Part of every key: bump it whenever what an image means or how it is computed changes,
// so results of an older reference are never mistaken for current ones.
inline constexpr uint64_t kReferenceAlgorithmVersion = 1;

class ResultCache {
public:
    // The directory named by ANTUMBRA_REFERENCE_CACHE (the value "off" disables caching),
    // else ${XDG_CACHE_HOME:-$HOME/.cache}/antumbra/reference; disabled when none is set.
    static ResultCache from_environment();
    static ResultCache disabled();
    explicit ResultCache(std::filesystem::path directory);

    bool enabled() const { return enabled_; }
    const std::filesystem::path& directory() const { return directory_; }
    std::filesystem::path file_for(const Digest& key) const;

    // nullopt when disabled, absent, unreadable, or not exactly the result of this key.
    std::optional<VisibilityImage> load(const Digest& key) const;
    // Best effort: a cache that cannot be written costs time, not results, so failure is
    // reported on stderr and otherwise ignored. Concurrent writers of one key are safe
    // (each writes its own file and renames it into place).
    void store(const Digest& key, const VisibilityImage& image) const;

private:
    ResultCache() = default;
    std::filesystem::path directory_;
    bool enabled_ = false;
};

// The keys: scene digest, camera, the normalized light, the settings that change the
// result (sample counts as actually used, seed, AO radius; not threads or progress) and
// kReferenceAlgorithmVersion.
Digest visibility_key(const Tracer& tracer, const Camera& camera, const antumbra_light_desc& light,
                      const Settings& settings);
Digest ambient_occlusion_key(const Tracer& tracer, const Camera& camera, const Settings& settings);

// Load the result if the cache has it, else trace it and store it. from_cache (optional)
// tells which happened; a loaded image's stats are those of the render that made it.
VisibilityImage visibility_cached(Tracer& tracer, const ResultCache& cache, const Camera& camera,
                                  const antumbra_light_desc& light, const Settings& settings,
                                  bool* from_cache = nullptr);
VisibilityImage ambient_occlusion_cached(Tracer& tracer, const ResultCache& cache, const Camera& camera,
                                         const Settings& settings, bool* from_cache = nullptr);

}  // namespace antumbra::reference

#endif
