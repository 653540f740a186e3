// The frame every shadow-map technique follows: prepare brings the map up to date (or
// finds it still valid and issues nothing), render does the same and then the screen pass
// into the host's output. A technique supplies the two steps.
#pragma once

#include "shadow/params.hpp"

#include "plugin/technique_base.hpp"

#include <optional>
#include <string>

namespace antumbra::shadow {

class MapTechnique : public plugin::Technique {
public:
    using Technique::Technique;

protected:
    antumbra_status prepare(const antumbra_call& call) final { return update_map(call); }
    antumbra_status render(const antumbra_call& call) final;

    // Draws the map unless it is still valid (then sets call.stats->cached).
    virtual antumbra_status update_map(const antumbra_call& call) = 0;
    // The screen pass, into the bound output (viewport = frame viewport, red only).
    virtual bool resolve(const antumbra_call& call, std::string& error) = 0;
};

// The key of the map last drawn: reuse() tells whether a new key finds it still valid.
template <class Key>
class MapCache {
public:
    bool reuse(const Key& key, antumbra_plugin_stats* stats) const {
        if (!key_ || !(*key_ == key)) return false;
        if (stats) stats->cached = 1;
        return true;
    }
    void store(const Key& key) { key_ = key; }
    void invalidate() { key_.reset(); }

private:
    std::optional<Key> key_;
};

// What a map technique holds (its map, screen pass, fitted light, the key of the map last
// drawn) and what it does with them whatever the map: redraw only on a new key, give the
// screen pass the map only when one was drawn, report the map's memory. `Map` has
// allocated(), ensure(gl, resolution, format, error) and memory_bytes(); `Resolve::draw`
// takes (gl, call, settings, light, const Map* or null, error).
template <class Map, class Resolve, class Light, class Key>
class MapTechniqueOf : public MapTechnique {
public:
    using MapTechnique::MapTechnique;

protected:
    bool resolve(const antumbra_call& call, std::string& error) override {
        return resolve_.draw(gl(), call, read_settings(call), light_, has_map_ ? &map_ : nullptr, error);
    }

    uint64_t gpu_memory() const override { return map_.memory_bytes(); }

    // Draws the map with `draw()` unless `key` finds the last one still valid; the key is
    // forgotten first, so a map that fails to allocate is not reused.
    template <class Draw>
    antumbra_status draw_unless_cached(const Key& key, const antumbra_call& call, const MapSettings& settings,
                                       Draw&& draw) {
        if (map_.allocated() && cache_.reuse(key, call.stats)) return ANTUMBRA_OK;
        cache_.invalidate();
        std::string error;
        if (!map_.ensure(gl(), settings.resolution, settings.format, error)) return fail(ANTUMBRA_ERROR_GL, error);
        draw();
        cache_.store(key);
        return ANTUMBRA_OK;
    }

    Map map_;
    Resolve resolve_;
    Light light_;
    // False when nothing can shadow (update_map decided): the screen pass runs without a map.
    bool has_map_ = false;

private:
    MapCache<Key> cache_;
};

}  // namespace antumbra::shadow
