// A shadow-map technique assembled from two passes (lib/plugin/passes.hpp):
//
//   map pass  (prepare and render; writes kShadowMap)  fits the light, and draws the map
//             unless its key finds the last one still valid (stats->cached = 1) or no map
//             is needed (a light that casts nothing, nothing that casts)
//   resolve   (render; reads the host's depth and normals and the map; writes the output)
//             the screen pass, into the output (viewport = frame viewport, red only)
//
// A technique supplies the fit (which also says whether a map is needed), the map draw,
// and how the map pass is profiled; the hybrid or an area-light technique can take the
// same map pass and chain other passes after it.
#pragma once

#include "shadow/params.hpp"

#include "plugin/passes.hpp"

#include <optional>
#include <string>

namespace antumbra::shadow {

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
// drawn) and its two passes. `Map` has allocated(), ensure(gl, resolution, format, error)
// and memory_bytes(); `Resolve::draw` takes (gl, call, settings, light, const Map* or
// null, error).
template <class Map, class Resolve, class Light, class Key>
class MapTechniqueOf : public plugin::PassTechnique {
public:
    using PassTechnique::PassTechnique;

protected:
    // Fits light_ to this call, sets has_map_ (false: nothing can shadow) and returns the
    // key the map drawn for it would have.
    virtual Key fit(const antumbra_call& call, const MapSettings& settings) = 0;
    // Fills map_ (allocated for the settings) for light_.
    virtual void draw_map(const antumbra_call& call, const MapSettings& settings) = 0;
    // The map pass's statistics: one pass of this name, or the map's own passes (nullptr).
    virtual const char* map_pass_name() const { return "shadow_map"; }
    // Called once map_ is valid for this call (drawn, reused, or not needed).
    virtual void map_ready(const antumbra_call& /*call*/, const MapSettings& /*settings*/) {}

    uint64_t gpu_memory() const override { return map_.memory_bytes(); }

    std::vector<plugin::Pass> assemble() override { return {map_pass(), resolve_pass()}; }

    plugin::Pass map_pass() {
        plugin::Pass p;
        p.name = map_pass_name() ? map_pass_name() : "shadow_map";
        p.writes = plugin::kShadowMap;
        p.stage = plugin::PassStage::prepare_and_render;
        p.profiling = map_pass_name() ? plugin::PassProfiling::one_pass : plugin::PassProfiling::own_passes;
        p.plan = [this](plugin::PassContext& c) -> plugin::PassPlan {
            settings_ = read_settings(c.call);
            key_ = fit(c.call, settings_);
            if (!has_map_ || (map_.allocated() && cache_.reuse(key_, c.call.stats))) {
                map_ready(c.call, settings_);
                return {ANTUMBRA_OK, false};
            }
            // Forgotten first, so a map that fails to allocate is not reused.
            cache_.invalidate();
            std::string error;
            if (!map_.ensure(c.gl(), settings_.resolution, settings_.format, error))
                return {c.fail(ANTUMBRA_ERROR_GL, error), false};
            return {};
        };
        p.run = [this](plugin::PassContext& c) -> antumbra_status {
            draw_map(c.call, settings_);
            cache_.store(key_);
            map_ready(c.call, settings_);
            return ANTUMBRA_OK;
        };
        return p;
    }

    plugin::Pass resolve_pass() {
        plugin::Pass p;
        p.name = "resolve";
        p.reads = plugin::kHostDepth | plugin::kHostNormals | plugin::kShadowMap;
        p.writes = plugin::kOutput;
        p.run = [this](plugin::PassContext& c) -> antumbra_status {
            std::string error;
            const bool ok = resolve_.draw(c.gl(), c.call, read_settings(c.call), light_, has_map_ ? &map_ : nullptr,
                                          error);
            c.profiler().count_draw(1);
            if (!ok) return c.fail(ANTUMBRA_ERROR_GL, error);
            return ANTUMBRA_OK;
        };
        return p;
    }

    Map map_;
    Resolve resolve_;
    Light light_;
    // False when nothing can shadow (fit decided): the screen pass runs without a map.
    bool has_map_ = false;

private:
    MapCache<Key> cache_;
    MapSettings settings_;  // of this call's map pass
    Key key_{};
};

}  // namespace antumbra::shadow
