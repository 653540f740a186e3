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

#include "plugin/frame_math.hpp"
#include "plugin/passes.hpp"

#include "shadow/batch_resolve.hpp"

#include <antumbra/ext/light_batch.h>
#include <antumbra/ext/light_cache.h>

#include <algorithm>
#include <cstring>
#include <map>

#include <optional>
#include <string>

namespace antumbra::shadow {

// What a technique's fit reads: the call, its map settings, and the scene's shadow bounds.
struct MapFitInputs {
    const antumbra_call& call;
    const MapSettings& settings;
    const ShadowScene& scene;
};

// What a map technique holds (a map and key per light: its per-light cache, the screen
// pass, the fitted light of the call) and its passes. `Map` has allocated(),
// ensure(gl, resolution, format, error) and memory_bytes().
//
// The cache ("antumbra.light_cache/1"): lights A, B, A reuse A's map. Entries are evicted
// least recently used first while their memory exceeds the host's budget; the entry of the
// light being drawn is always made (a budget below one map still renders) and evicted after
// the call when it alone is over the budget.
template <class Map, class Light, class Key>
class MapTechniqueOf : public plugin::PassTechnique {
public:
    // The screen pass reads the map through the map type's lookup GLSL (Map::kGlslLookup:
    // kGlslLookup2D or kGlslLookupCube); `surface_visibility` is the technique's GLSL of that
    // function (glsl.hpp), a static string, and `surface_light_uniforms` its LIGHT_UNIFORMs,
    // which a batch of lights loads per light (with Map::kLookupLightUniforms).
    MapTechniqueOf(const antumbra_host& host, const char* surface_visibility,
                   std::vector<LightUniform> surface_light_uniforms)
        : PassTechnique(host),
          screen_(Map::kGlslLookup, surface_visibility),
          batch_(Map::kGlslLookup, Map::kLookupLightUniforms, surface_visibility, std::move(surface_light_uniforms)) {}

protected:
    // Fits light_ to this call and returns the key the map drawn for it would have; none
    // when the fitted light is empty (no receiver it lights; no map is drawn then).
    virtual std::optional<Key> fit(const MapFitInputs& in) = 0;
    // The key this call's map needs given the light's cached one (both from fit). By default
    // the fitted key. A map whose texels serve more than one key returns the cached key when
    // it serves this call (a cube map with undrawn faces, for a camera needing no other
    // face), or the key of what to draw instead.
    virtual Key key_given_cached(const Key& /*cached*/, const Key& wanted) { return wanted; }
    // Fills map() (allocated for the settings) for light_.
    virtual void draw_map(const antumbra_call& call, const MapSettings& settings) = 0;
    // The map pass's statistics: one pass of this name, or the map's own passes (nullptr).
    virtual const char* map_pass_name() const { return "shadow_map"; }
    // Called once map() is valid for this call (drawn, reused, or not needed).
    virtual void map_ready(const antumbra_call& /*call*/, const MapSettings& /*settings*/) {}
    // The resolve program's own uniforms, and the map bound (only when has_map_).
    virtual void set_resolve_uniforms(GLuint program, const antumbra_call& call, const MapSettings& settings) = 0;
    // A batch of lights is resolved in one screen pass (antumbra.light_batch/1): the
    // technique sets light `index`'s uniforms of the batch program for light_ and
    // current_map() (the map bound to kUnitShadowMap + index, when has_map_).
    virtual void set_batch_uniforms(GLuint program, const antumbra_call& call, const MapSettings& settings,
                                    int index) = 0;

    uint64_t gpu_memory() const override {
        uint64_t bytes = 0;
        for (const auto& [id, e] : entries_) bytes += e.map.memory_bytes();
        return bytes;
    }

    const void* extension(const char* id) override {
        static const antumbra_ext_light_cache kTable = {&ext_set_budget, &ext_invalidate, &ext_get_info};
        static const antumbra_ext_light_batch kBatch = {&ext_render_lights};
        if (std::strcmp(id, ANTUMBRA_EXT_LIGHT_CACHE) == 0) return &kTable;
        if (std::strcmp(id, ANTUMBRA_EXT_LIGHT_BATCH) == 0) return &kBatch;
        return nullptr;
    }

    std::vector<plugin::Pass> assemble() override { return {map_pass(), resolve_pass(), budget_pass()}; }

    plugin::Pass map_pass() {
        plugin::Pass p;
        p.name = map_pass_name() ? map_pass_name() : "shadow_map";
        p.writes = plugin::kShadowMap;
        p.stage = plugin::PassStage::prepare_and_render;
        p.profiling = map_pass_name() ? plugin::PassProfiling::one_pass : plugin::PassProfiling::own_passes;
        p.plan = [this](plugin::PassContext& c) -> plugin::PassPlan {
            settings_ = read_settings(c.call);
            const ShadowScene scene = shadow_scene_from(*c.call.scene);
            const std::optional<Key> key = fit({c.call, settings_, scene});
            // Nothing to draw: the light casts no shadow, nothing casts, or no receiver is lit.
            has_map_ = needs_map(*c.call.light, scene) && key.has_value();
            if (key) key_ = *key;
            current_ = nullptr;
            if (!has_map_) {
                map_ready(c.call, settings_);
                return {ANTUMBRA_OK, false};
            }
            Entry& e = entries_[c.call.light->id];
            e.last_use = ++clock_;
            current_ = &e;
            if (e.map.allocated() && e.key) key_ = key_given_cached(*e.key, key_);
            if (e.map.allocated() && e.key && *e.key == key_) {
                ++hits_;
                if (c.call.stats) c.call.stats->cached = 1;
                map_ready(c.call, settings_);
                return {ANTUMBRA_OK, false};
            }
            ++misses_;
            // Forgotten first, so a map that fails to allocate is not reused.
            e.key.reset();
            std::string error;
            if (!e.map.ensure(c.gl(), settings_.resolution, settings_.format, error))
                return {c.fail(ANTUMBRA_ERROR_GL, error), false};
            return {};
        };
        p.run = [this](plugin::PassContext& c) -> antumbra_status {
            draw_map(c.call, settings_);
            current_->key = key_;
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

    // Bookkeeping, not GL work: after the call's passes, the cache is brought within its
    // budget. It plans no pass, so it shows in no statistics.
    plugin::Pass budget_pass() {
        plugin::Pass p;
        p.name = "cache_budget";
        p.stage = plugin::PassStage::prepare_and_render;
        p.plan = [this](plugin::PassContext&) -> plugin::PassPlan {
            enforce_budget();
            return {ANTUMBRA_OK, false};
        };
        p.run = [](plugin::PassContext&) -> antumbra_status { return ANTUMBRA_OK; };
        return p;
    }

    // The key of the map `light_id`'s entry holds now; nullptr when it has none (never
    // drawn, invalidated, or its drawing failed). What a fit with hysteresis starts from.
    const Key* cached_key(uint32_t light_id) const {
        const auto it = entries_.find(light_id);
        return it != entries_.end() && it->second.key && it->second.map.allocated() ? &*it->second.key : nullptr;
    }

    // The map of this call's light (valid from fit's return when has_map_).
    Map& map() { return current_->map; }
    // nullptr when the call's map was evicted (a budget below one map) or none was needed.
    const Map* current_map() const { return current_ ? &current_->map : nullptr; }

    Light light_;
    // False when nothing can shadow: the screen pass runs without a map.
    bool has_map_ = false;

private:
    ScreenPass screen_;
    BatchResolve batch_;  // the screen pass of a batch of lights
    struct Entry {
        Map map;
        std::optional<Key> key;
        uint64_t last_use = 0;
    };

    void enforce_budget() {
        if (budget_ == 0) return;
        while (!entries_.empty() && gpu_memory() > budget_) {
            auto lru = entries_.begin();
            for (auto it = entries_.begin(); it != entries_.end(); ++it)
                if (it->second.last_use < lru->second.last_use) lru = it;
            if (current_ == &lru->second) current_ = nullptr;
            entries_.erase(lru);  // deletes the map's GL objects
            ++evictions_;
        }
    }

    // One light of a batch as its single render would see it.
    struct BatchCall {
        BatchCall(const antumbra_light_batch_call& b, uint32_t i, antumbra_plugin_stats* stats);
        BatchCall(const BatchCall&) = delete;  // call.frame points at frame
        BatchCall& operator=(const BatchCall&) = delete;
        antumbra_plugin_frame frame;
        antumbra_call call{};
    };


    // The batch: each light's map pass (its cache entry reused or drawn, as in its single
    // render), then one screen pass per kMaxBatchLights lights writing all their outputs.
    // The budget is enforced after the batch, so no map of the batch is evicted before its
    // resolve. Statistics: per light its map pass; the batch's sum adds the resolve pass.
    antumbra_status render_batch(const antumbra_light_batch_call& b) {
        BatchResolve& resolve = batch_;
        // Light i's map is bound to unit kUnitShadowMap + i.
        const auto scope = [this] {
            gl::StateScope s = state_scope();
            s.texture_units = std::max(s.texture_units, int(kUnitShadowMap) + kMaxBatchLights);
            return s;
        };
        return guarded("render_lights", scope, [&]() -> antumbra_status {
            const uint32_t n = b.light_count;
            const bool counting = b.stats || b.light_stats;
            const uint32_t flags = b.stats ? b.stats->flags : 0;
            std::vector<antumbra_plugin_stats> light_stats(counting ? n : 0);
            struct Prepared {
                Light light;
                Entry* entry;
                bool has_map;
            };
            std::vector<Prepared> prepared;
            prepared.reserve(n);
            const plugin::Pass pass = map_pass();
            const uint64_t evictions_before = evictions_;
            for (uint32_t i = 0; i < n; ++i) {
                antumbra_plugin_stats* st = counting ? &light_stats[i] : nullptr;
                if (st) {
                    st->struct_size = sizeof *st;
                    st->flags = flags;
                }
                const BatchCall one(b, i, st);
                bool drew = false;
                profiler().begin(gl(), st);
                const antumbra_status status = run_pass(pass, one.call, true, drew);
                profiler().end(gpu_memory());
                if (status != ANTUMBRA_OK) return status;
                prepared.push_back({light_, current_, has_map_});
                if (b.light_stats) {
                    antumbra_plugin_light_stats& ls = b.light_stats[i];
                    ls.result = drew ? ANTUMBRA_LIGHT_RESULT_RAN
                                     : has_map_ ? ANTUMBRA_LIGHT_RESULT_CACHED : ANTUMBRA_LIGHT_RESULT_SKIPPED;
                    ls.pass_count = st->pass_count;
                    ls.draw_calls = st->draw_calls;
                    ls.gpu_ms = st->gpu_ms;
                }
            }

            antumbra_plugin_stats resolve_stats{};
            resolve_stats.struct_size = sizeof resolve_stats;
            resolve_stats.flags = flags;
            profiler().begin(gl(), b.stats ? &resolve_stats : nullptr);
            profiler().begin_pass("resolve");
            for (uint32_t first = 0; first < n; first += kMaxBatchLights) {
                const int count = int(std::min<uint32_t>(n - first, kMaxBatchLights));
                std::string error;
                const GLuint program = resolve.begin(gl(), *b.frame, settings_, error);
                if (program) {
                    for (int k = 0; k < kMaxBatchLights; ++k) gl().BindTextureUnit(GLuint(kUnitShadowMap + k), 0);
                    for (int k = 0; k < count; ++k) {
                        const Prepared& p = prepared[first + uint32_t(k)];
                        light_ = p.light;
                        current_ = p.entry;
                        has_map_ = p.has_map;
                        const BatchCall one(b, first + uint32_t(k), nullptr);
                        plugin::set_uniform(gl(), program, light_uniform_name("u_has_map", k).c_str(), has_map_ ? 1 : 0);
                        set_batch_uniforms(program, one.call, settings_, k);
                    }
                }
                if (!program || !resolve.draw(gl(), program, *b.frame, b.output_textures + first, count, error)) {
                    profiler().end_pass();
                    profiler().end(gpu_memory());
                    return fail(ANTUMBRA_ERROR_GL, error);
                }
                profiler().count_draw(1);
            }
            profiler().end_pass();
            enforce_budget();
            profiler().end(gpu_memory());

            if (b.light_stats)
                for (uint32_t i = 0; i < n; ++i) b.light_stats[i].cache_bytes = gpu_memory();
            if (b.light_stats && n > 0) b.light_stats[n - 1].evictions = uint32_t(evictions_ - evictions_before);
            if (b.stats) {
                antumbra_plugin_stats& sum = *b.stats;
                bool all_cached = true;
                auto add = [&sum](const antumbra_plugin_stats& one) {
                    for (uint32_t p = 0; p < one.pass_count && p < ANTUMBRA_PLUGIN_MAX_PASSES; ++p) {
                        const uint32_t at = sum.pass_count + p;
                        if (at < ANTUMBRA_PLUGIN_MAX_PASSES) sum.passes[at] = one.passes[p];
                    }
                    sum.pass_count += one.pass_count;
                    sum.draw_calls += one.draw_calls;
                    sum.samples_passed += one.samples_passed;
                    sum.gpu_ms += one.gpu_ms;
                };
                for (uint32_t i = 0; i < n; ++i) {
                    add(light_stats[i]);
                    all_cached = all_cached && light_stats[i].cached;
                }
                add(resolve_stats);
                sum.cached = all_cached ? 1 : 0;
                sum.gpu_memory_bytes = gpu_memory();
            }
            return ANTUMBRA_OK;
        });
    }

    static antumbra_status ext_render_lights(void* instance, const antumbra_light_batch_call* call) {
        if (!instance || !call || !call->lights || !call->output_textures || !call->frame)
            return ANTUMBRA_ERROR_INVALID_ARGUMENT;
        return self(instance)->render_batch(*call);
    }

    static MapTechniqueOf* self(void* instance) {
        return static_cast<MapTechniqueOf*>(static_cast<plugin::Technique*>(instance));
    }
    static antumbra_status ext_set_budget(void* instance, uint64_t bytes) {
        if (!instance) return ANTUMBRA_ERROR_INVALID_ARGUMENT;
        self(instance)->budget_ = bytes;
        self(instance)->enforce_budget();  // erasing entries does not throw
        return ANTUMBRA_OK;
    }
    static antumbra_status ext_invalidate(void* instance, uint32_t light_id) {
        if (!instance) return ANTUMBRA_ERROR_INVALID_ARGUMENT;
        for (auto& [id, e] : self(instance)->entries_)
            if (light_id == 0 || id == light_id) e.key.reset();
        return ANTUMBRA_OK;
    }
    static antumbra_status ext_get_info(void* instance, antumbra_plugin_cache_info* out) {
        if (!instance || !out) return ANTUMBRA_ERROR_INVALID_ARGUMENT;
        const MapTechniqueOf& t = *self(instance);
        antumbra_plugin_cache_info info{};
        info.struct_size = sizeof info;
        info.entries = uint32_t(t.entries_.size());
        info.bytes = t.gpu_memory();
        info.hits = t.hits_;
        info.misses = t.misses_;
        info.evictions = t.evictions_;
        *out = info;
        return ANTUMBRA_OK;
    }

    std::map<uint32_t, Entry> entries_;  // by light id
    Entry* current_ = nullptr;           // the entry of this call's light
    uint64_t budget_ = 0, clock_ = 0, hits_ = 0, misses_ = 0, evictions_ = 0;
    MapSettings settings_;  // of this call's map pass
    Key key_{};
};

template <class Map, class Light, class Key>
MapTechniqueOf<Map, Light, Key>::BatchCall::BatchCall(const antumbra_light_batch_call& b, uint32_t i,
                                                      antumbra_plugin_stats* stats)
    : frame(*b.frame) {
    frame.output_texture = b.output_textures[i];
    call.scene = b.scene;
    call.light = &b.lights[i];
    call.frame = &frame;
    call.stats = stats;
    call.params = b.params;
    call.param_ids = b.param_ids;
    call.param_count = b.param_count;
}

}  // namespace antumbra::shadow
