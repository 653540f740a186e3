// A shadow-map technique assembled from two passes (lib/plugin/passes.hpp):
//
//   map pass  (prepare and render; writes kShadowMap)  fits the light, and draws the map
//             unless its key finds the last one still valid (stats->cached = 1) or no map
//             is needed (a light that casts nothing, nothing that casts)
//   resolve   (render; reads the host's depth and normals and the map; writes the output)
//             the screen pass, into the output (viewport = frame viewport, red only)
//
// A technique supplies the fit, the map draw, how the map pass is profiled, and its screen
// pass: the lookup GLSL, its surface_visibility() (glsl.hpp) and the uniforms that reads.
// The hybrid or an area-light technique can take the same map pass and chain other passes
// after it.
#pragma once

#include "shadow/map_inputs.hpp"
#include "shadow/params.hpp"
#include "shadow/screen_pass.hpp"
#include "shadow/shadow_scene.hpp"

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
// and memory_bytes().
template <class Map, class Light, class Key>
class MapTechniqueOf : public plugin::PassTechnique {
public:
    // `lookup` is kGlslLookup2D or kGlslLookupCube, `surface_visibility` the technique's
    // GLSL of that function (glsl.hpp); both strings are static.
    MapTechniqueOf(const antumbra_host& host, const char* lookup, const char* surface_visibility)
        : PassTechnique(host), screen_(lookup, surface_visibility) {}

protected:
    // Fits light_ to this call and returns the key the map drawn for it would have; none
    // when the fitted light is empty (no receiver it lights; no map is drawn then).
    virtual std::optional<Key> fit(const antumbra_call& call, const MapSettings& settings,
                                   const ShadowScene& scene) = 0;
    // Fills map_ (allocated for the settings) for light_.
    virtual void draw_map(const antumbra_call& call, const MapSettings& settings) = 0;
    // The map pass's statistics: one pass of this name, or the map's own passes (nullptr).
    virtual const char* map_pass_name() const { return "shadow_map"; }
    // Called once map_ is valid for this call (drawn, reused, or not needed).
    virtual void map_ready(const antumbra_call& /*call*/, const MapSettings& /*settings*/) {}
    // The resolve program's own uniforms, and the map bound (only when has_map_).
    virtual void set_resolve_uniforms(GLuint program, const antumbra_call& call, const MapSettings& settings) = 0;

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
            const ShadowScene scene = shadow_scene_from(*c.call.scene);
            const std::optional<Key> key = fit(c.call, settings_, scene);
            // Nothing to draw: the light casts no shadow, nothing casts, or no receiver is lit.
            has_map_ = needs_map(*c.call.light, scene) && key.has_value();
            if (key) key_ = *key;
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
            const MapSettings settings = read_settings(c.call);
            std::string error;
            const GLuint program = screen_.begin(c.gl(), *c.call.frame, settings, has_map_, error);
            if (program) {
                set_resolve_uniforms(program, c.call, settings);
                screen_.finish(c.gl(), program, settings);
            }
            c.profiler().count_draw(1);
            if (!program) return c.fail(ANTUMBRA_ERROR_GL, error);
            return ANTUMBRA_OK;
        };
        return p;
    }

    Map map_;
    Light light_;
    // False when nothing can shadow: the screen pass runs without a map.
    bool has_map_ = false;

private:
    ScreenPass screen_;
    MapCache<Key> cache_;
    MapSettings settings_;  // of this call's map pass
    Key key_{};
};

}  // namespace antumbra::shadow
