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
#include "shadow/reach_fill.hpp"
#include "shadow/reach_rect.hpp"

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
    // True when the technique's surface_visibility() returns 0 outside the light's reach
    // (reach_rect.hpp: the spot's cone and range, the point light's range, tested as that
    // file bounds them): then the resolve runs only over the reach's screen rectangle and
    // the rest of the viewport is filled without the map (reach_fill.hpp).
    virtual bool resolve_within_reach() const { return false; }
    // True when the technique's surface GLSL defines surface_in_reach() (batch_resolve.hpp):
    // then a single render's resolve with a map is split (screen_split.hpp), and its map
    // lookups run only on the pixels that test may not rule out.
    virtual bool resolve_split_by_reach() const { return false; }
    // True when a batch must resolve this light's `map` with the single render's program
    // (over the whole viewport when its reach does not bound it): a map with parts the
    // batch program does not read (a cube's horizon band).
    virtual bool resolve_alone(const Map& /*map*/) const { return false; }
    // #define lines (static) the single render's resolve program is built with for this
    // call's map: a variant of the screen pass for maps with more parts (the cube's horizon
    // band), so the others run none of its code. "" by default.
    virtual const char* resolve_variant() const { return ""; }
    // A batch's maps in one caster pass: during a batch, a technique that can fill many
    // maps at once takes this call's map (map(), for light_) into its queue instead of
    // drawing it (true), and draws every queued map in draw_queued_maps, once the batch's
    // map passes are planned; false: draw_map draws it now. clear_queued_maps forgets the
    // queue (a batch that failed before drawing it).
    virtual bool queue_map_draw(const antumbra_call& /*call*/, const MapSettings& /*settings*/) { return false; }
    virtual antumbra_status draw_queued_maps(const antumbra_call& /*call*/, const MapSettings& /*settings*/,
                                             std::string& /*error*/) {
        return ANTUMBRA_OK;
    }
    virtual void clear_queued_maps() {}
    // A batch's maps in one array, for its per-pixel light list: once every light's map
    // pass is planned, before the queued maps are drawn, a technique may move the batch's
    // maps (`maps`: every light that has one; `queued[k]`: maps[k] is drawn by
    // draw_queued_maps next, so its texels need not be kept) into one array when they are
    // not distinct layers of one already. True from wants_maps_gathered: call
    // gather_maps_in_array (its passes in the batch's layered statistics). By default neither: the 2D
    // maps' layered pass makes its own array of the maps it draws.
    virtual bool wants_maps_gathered(const std::vector<const Map*>& /*maps*/) const { return false; }
    virtual antumbra_status gather_maps_in_array(const std::vector<Map*>& /*maps*/, const std::vector<bool>& /*queued*/,
                                                 std::string& /*error*/) {
        return ANTUMBRA_OK;
    }
    // A batch's lights bounded by their reach are resolved by one per-pixel light list
    // (BatchResolve::begin_list) when the technique's surface GLSL defines
    // surface_in_reach() and their maps are layers of one array (Map::array(), layer(),
    // bind_array_for_lookup): then this gives light k's layer in `layers` (maps[k] is
    // nullptr for a light without a map), and with `bind` binds the array with its
    // sampler to kUnitShadowMap. False when the maps are not all in one array (each light
    // is then resolved over its own rectangle).
    bool use_map_array(const std::vector<const Map*>& maps, std::vector<int>& layers, bool bind) {
        const Map* any = nullptr;
        layers.assign(maps.size(), 0);
        for (size_t k = 0; k < maps.size(); ++k) {
            const Map* m = maps[k];
            if (!m) continue;
            if (!m->array() || (any && m->array() != any->array())) return false;
            any = m;
            layers[k] = m->layer();
        }
        if (!any) return false;
        if (bind) any->bind_array_for_lookup(gl(), GLuint(kUnitShadowMap));
        return true;
    }

    // What the technique holds: the cache's maps and the split resolve's depth buffer.
    uint64_t gpu_memory() const override { return map_memory() + screen_.bytes(); }

    // The cache's maps (what its budget bounds). Maps that are layers of one array share
    // its storage: it counts once. What a map holds of its own beside it (a cube's
    // horizon band) counts per map.
    uint64_t map_memory() const {
        uint64_t bytes = 0;
        std::vector<const void*> counted;
        for (const auto& [id, e] : entries_) {
            bytes += e.map.unshared_bytes();
            const void* storage = e.map.storage();
            if (std::find(counted.begin(), counted.end(), storage) != counted.end()) continue;
            counted.push_back(storage);
            bytes += e.map.memory_bytes() - e.map.unshared_bytes();
        }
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
            if (batching_ && queue_map_draw(c.call, settings_)) queued_.push_back(current_);
            else draw_map(c.call, settings_);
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
            // The output is bound with the viewport as scissor box (bind_output).
            const antumbra_plugin_frame& frame = *c.call.frame;
            const std::optional<PixelRect> rect = resolve_rect(c.call);
            std::string error;
            if (rect) {
                int draws = 0;
                const bool filled = fill_.draw_outside(c.gl(), frame, *rect, draws, error);
                for (int i = 0; i < draws; ++i) c.profiler().count_draw(1);
                if (!filled) return c.fail(ANTUMBRA_ERROR_GL, error);
                if (rect->empty()) return ANTUMBRA_OK;
                c.gl().ScissorIndexed(0, rect->x, rect->y, rect->width, rect->height);
            }
            const antumbra_status status = resolve_one(c.call, error);
            c.profiler().count_draw(1);
            const int32_t* vp = frame.viewport;
            c.gl().ScissorIndexed(0, vp[0], vp[1], vp[2], vp[3]);
            if (status != ANTUMBRA_OK) return c.fail(status, error);
            return ANTUMBRA_OK;
        };
        return p;
    }

    // The rectangle this call's resolve is bounded to; none: the whole viewport.
    std::optional<PixelRect> resolve_rect(const antumbra_call& call) const {
        if (!resolve_within_reach() || !plugin::param(call, kParamReachBound)) return std::nullopt;
        return reach_rect(*call.frame, call.light->desc);
    }

    // The single render's resolve draw of light_ into the bound output, within the bound
    // scissor box.
    antumbra_status resolve_one(const antumbra_call& call, std::string& error) {
        const MapSettings settings = read_settings(call);
        const GLuint program = screen_.begin(gl(), *call.frame, settings, has_map_, error, resolve_variant());
        if (!program) return ANTUMBRA_ERROR_GL;
        set_resolve_uniforms(program, call, settings);
        if (has_map_ && resolve_split_by_reach() && plugin::param(call, kParamScreenSplit)) {
            const GLuint sort = screen_.begin_sort(gl(), *call.frame, settings, has_map_, error, resolve_variant());
            if (!sort) return ANTUMBRA_ERROR_GL;
            set_resolve_uniforms(sort, call, settings);
            if (screen_.finish_split(gl(), *call.frame, sort, program, settings)) {
                profiler().count_draw(1);  // the sort pass; the caller counts the resolve's
                return ANTUMBRA_OK;
            }
        }
        screen_.finish(gl(), program, settings);
        return ANTUMBRA_OK;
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
    // True while a batch runs its lights' map passes (queue_map_draw may queue).
    bool batching_ = false;

private:
    ScreenPass screen_;
    BatchResolve batch_;  // the screen pass of a batch of lights
    TileLightCulling tiles_;  // which tiles a batch's bounded lights reach
    bool tiles_warned_ = false;  // the culling's failure to build was logged
    static_assert(kMaxTileLights == kMaxBatchLights, "a tile's mask holds one group of the batch's resolve");
    ReachFill fill_;      // outside the lights' reach rectangles
    struct Entry {
        Map map;
        std::optional<Key> key;
        uint64_t last_use = 0;
    };

    void enforce_budget() {
        if (budget_ == 0) return;
        while (!entries_.empty() && map_memory() > budget_) {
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


    // A light of a batch after its map pass: what its resolve reads.
    struct Prepared {
        Light light;
        Entry* entry;
        bool has_map;
    };

    // The resolve of a batch, in a bound resolve pass. Lights whose reach bounds their
    // resolve (resolve_rect) get one fill of their outsides for every kMaxBatchLights of
    // them, then each its single render's resolve over its rectangle only: so a light
    // reaching a corner of the screen costs a corner, whoever else is in the batch. The
    // others share one full-screen draw per kMaxBatchLights (BatchResolve).
    antumbra_status resolve_batch(const antumbra_light_batch_call& b, const std::vector<Prepared>& prepared) {
        const uint32_t n = b.light_count;
        std::vector<uint32_t> whole, bounded;
        std::vector<std::optional<PixelRect>> rects(n);
        for (uint32_t i = 0; i < n; ++i) {
            const BatchCall one(b, i, nullptr);
            rects[i] = resolve_rect(one.call);
            // A light whose reach covers the viewport (the camera inside its range) is still
            // bounded by it: the list and its tiles skip the pixels it does not reach, where
            // the full-screen draw would pay its lookup on every one.
            if (!rects[i] && resolve_within_reach() && plugin::param(one.call, kParamReachBound) &&
                has_finite_reach(one.call.light->desc)) {
                const int32_t* vp = b.frame->viewport;
                rects[i] = PixelRect{vp[0], vp[1], vp[2], vp[3]};
            }
            if (!rects[i] && prepared[i].has_map && prepared[i].entry && resolve_alone(prepared[i].entry->map)) {
                const int32_t* vp = b.frame->viewport;
                rects[i] = PixelRect{vp[0], vp[1], vp[2], vp[3]};
            }
            (rects[i] ? bounded : whole).push_back(i);
        }
        auto use = [this, &prepared](uint32_t i) {
            light_ = prepared[i].light;
            current_ = prepared[i].entry;
            has_map_ = prepared[i].has_map;
        };
        std::string error;
        for (size_t first = 0; first < whole.size(); first += kMaxBatchLights) {
            const int count = int(std::min<size_t>(whole.size() - first, kMaxBatchLights));
            uint32_t outputs[kMaxBatchLights];
            const GLuint program = batch_.begin(gl(), *b.frame, settings_, error);
            if (program) {
                for (int k = 0; k < kMaxBatchLights; ++k) gl().BindTextureUnit(GLuint(kUnitShadowMap + k), 0);
                for (int k = 0; k < count; ++k) {
                    const uint32_t i = whole[first + size_t(k)];
                    use(i);
                    outputs[k] = b.output_textures[i];
                    const BatchCall one(b, i, nullptr);
                    plugin::set_uniform(gl(), program, light_uniform_name("u_has_map", k).c_str(), has_map_ ? 1 : 0);
                    set_batch_uniforms(program, one.call, settings_, k);
                }
            }
            if (!program || !batch_.draw(gl(), program, *b.frame, outputs, count, error))
                return fail(ANTUMBRA_ERROR_GL, error);
            profiler().count_draw(1);
        }
        // The tiles' depth reduction is made once, for every group of the batch.
        TiledBatch tiled{int((bounded.size() + kMaxBatchLights - 1) / kMaxBatchLights)};
        for (size_t first = 0; first < bounded.size(); first += kMaxBatchLights) {
            const int count = int(std::min<size_t>(bounded.size() - first, kMaxBatchLights));
            uint32_t outputs[kMaxBatchLights];
            for (int k = 0; k < count; ++k) outputs[k] = b.output_textures[bounded[first + size_t(k)]];
            if (!batch_.bind_outputs(gl(), *b.frame, outputs, count, error) || !fill_.draw(gl(), *b.frame, error))
                return fail(ANTUMBRA_ERROR_GL, error);
            profiler().count_draw(1);
            // A light the batch program cannot read (resolve_alone: a cube's horizon band)
            // takes its single render's program over its rectangle; the others the list.
            uint32_t list_lights[kMaxBatchLights], list_outputs[kMaxBatchLights];
            int list_count = 0;
            for (int k = 0; k < count; ++k) {
                const uint32_t i = bounded[first + size_t(k)];
                if (prepared[i].has_map && prepared[i].entry && resolve_alone(prepared[i].entry->map)) continue;
                list_lights[list_count] = i;
                list_outputs[list_count++] = outputs[k];
            }
            bool listed = false;
            if (list_count > 0) {
                const antumbra_status status =
                    resolve_by_light_list(b, prepared, rects, list_lights, list_count, list_outputs, tiled,
                                          int(first / kMaxBatchLights), listed, error);
                if (status != ANTUMBRA_OK) return fail(status, error);
            }
            for (int k = 0; k < count; ++k) {
                const uint32_t i = bounded[first + size_t(k)];
                if (listed && std::find(list_lights, list_lights + list_count, i) != list_lights + list_count) continue;
                const PixelRect& rect = *rects[i];
                if (rect.empty()) continue;
                if (!batch_.bind_outputs(gl(), *b.frame, &outputs[k], 1, error)) return fail(ANTUMBRA_ERROR_GL, error);
                gl().ScissorIndexed(0, rect.x, rect.y, rect.width, rect.height);
                use(i);
                const BatchCall one(b, i, nullptr);
                if (resolve_one(one.call, error) != ANTUMBRA_OK) return fail(ANTUMBRA_ERROR_GL, error);
                profiler().count_draw(1);
            }
        }
        return ANTUMBRA_OK;
    }

    // "tile_culling" (params.hpp), on unless the technique declares it and it is off.
    static bool tile_culling_on(const antumbra_light_batch_call& b) {
        for (uint32_t k = 0; k < b.param_count; ++k)
            if (b.param_ids[k] == kParamTileCulling.id) return b.params[k] != 0.0;
        return true;
    }

    // The tiled light culling of one batch's resolve: reduced at the first group that uses it.
    struct TiledBatch {
        int groups;
        bool tried = false, reduced = false;
    };

    // Lights lights[0 .. count-1] of the batch (group `group` of the bounded ones, their
    // outsides filled) by the per-pixel light list, when use_map_array finds their maps in
    // one array; `listed` false: not done. The list is drawn over only the tiles some light
    // of the group reaches (tile_light_culling.hpp); without the culling's programs, in one
    // draw over the union of their rectangles.
    antumbra_status resolve_by_light_list(const antumbra_light_batch_call& b, const std::vector<Prepared>& prepared,
                                          const std::vector<std::optional<PixelRect>>& rects, const uint32_t* lights,
                                          int count, const uint32_t* outputs, TiledBatch& tiled, int group,
                                          bool& listed, std::string& error) {
        listed = false;
        std::vector<const Map*> maps(size_t(count), nullptr);
        for (int k = 0; k < count; ++k) {
            const Prepared& p = prepared[lights[k]];
            if (p.has_map && p.entry) maps[size_t(k)] = &p.entry->map;
        }
        std::vector<int> layers;
        if (!use_map_array(maps, layers, false)) return ANTUMBRA_OK;
        listed = true;
        int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
        bool any = false;
        for (int k = 0; k < count; ++k) {
            const PixelRect& r = *rects[lights[k]];
            if (r.empty()) continue;
            x0 = any ? std::min(x0, r.x) : r.x;
            y0 = any ? std::min(y0, r.y) : r.y;
            x1 = any ? std::max(x1, r.x + r.width) : r.x + r.width;
            y1 = any ? std::max(y1, r.y + r.height) : r.y + r.height;
            any = true;
        }
        if (!any) return ANTUMBRA_OK;  // every reach off screen: the fill wrote them
        if (!tiled.tried && !tile_culling_on(b)) tiled.tried = true;  // off: the union-rectangle draw
        if (!tiled.tried) {
            tiled.tried = true;
            std::string why;
            tiled.reduced = tiles_.reduce(gl(), *b.frame, tiled.groups, why);
            if (tiled.reduced) profiler().count_draw(1);  // the reduction's dispatch
            else if (!tiles_warned_) log(ANTUMBRA_LOG_WARNING, "render_lights: " + why + " (resolving without tiles)");
            tiles_warned_ = tiles_warned_ || !tiled.reduced;  // once per instance, not per batch
        }
        if (tiled.reduced) {
            TileLightReach reach[kMaxTileLights];
            for (int k = 0; k < count; ++k) reach[k] = tile_light_reach(*b.frame, b.lights[lights[k]].desc);
            tiles_.cull(gl(), reach, count, group);
            profiler().count_draw(1);
        }
        const GLuint program = tiled.reduced ? batch_.begin_tiled(gl(), *b.frame, settings_, error)
                                             : batch_.begin_list(gl(), *b.frame, settings_, error);
        if (!program) return ANTUMBRA_ERROR_GL;
        for (int k = 0; k < count; ++k) {
            const uint32_t i = lights[k];
            light_ = prepared[i].light;
            current_ = prepared[i].entry;
            has_map_ = prepared[i].has_map;
            const BatchCall one(b, i, nullptr);
            plugin::set_uniform(gl(), program, light_uniform_name("u_has_map", k).c_str(), has_map_ ? 1 : 0);
            set_batch_uniforms(program, one.call, settings_, k);
            plugin::set_uniform(gl(), program, light_uniform_name("u_layer", k).c_str(), double(layers[size_t(k)]));
        }
        for (int k = 0; k < kMaxBatchLights; ++k) gl().BindTextureUnit(GLuint(kUnitShadowMap + k), 0);
        use_map_array(maps, layers, true);
        const int32_t scissor[4] = {x0, y0, x1 - x0, y1 - y0};
        const bool drawn =
            tiled.reduced ? batch_.draw_tiles(gl(), program, *b.frame, outputs, count, tiles_, group, error)
                          : batch_.draw_within(gl(), program, *b.frame, outputs, count, scissor, error);
        if (!drawn) return ANTUMBRA_ERROR_GL;
        profiler().count_draw(1);
        return ANTUMBRA_OK;
    }

    // The batch: each light's map pass (its cache entry reused or drawn, as in its single
    // render; a technique that queues its maps draws all of them in one more pass, named
    // "shadow_maps_layered", once every light is planned), then one screen pass per
    // kMaxBatchLights lights writing all their outputs. The budget is enforced after the
    // batch, so no map of the batch is evicted before its resolve. Statistics: per light its
    // map pass (a queued map's draws are in the layered pass); the batch's sum adds the
    // layered pass and the resolve pass.
    antumbra_status render_batch(const antumbra_light_batch_call& b) {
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
            std::vector<Prepared> prepared;
            prepared.reserve(n);
            const plugin::Pass pass = map_pass();
            const uint64_t evictions_before = evictions_;
            // A queue left by a batch that threw is forgotten; so is this one's if it fails.
            clear_queued_maps();
            queued_.clear();
            struct QueueGuard {
                MapTechniqueOf& t;
                ~QueueGuard() {
                    t.batching_ = false;
                    t.clear_queued_maps();
                    t.queued_.clear();
                }
            } queue_guard{*this};
            batching_ = true;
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
            batching_ = false;

            antumbra_plugin_stats layered_stats{};
            layered_stats.struct_size = sizeof layered_stats;
            layered_stats.flags = flags;
            std::vector<Map*> batch_maps;
            std::vector<const Map*> batch_maps_read;
            std::vector<bool> batch_queued;
            for (const Prepared& p : prepared) {
                if (!p.has_map || !p.entry) continue;
                batch_maps.push_back(&p.entry->map);
                batch_maps_read.push_back(&p.entry->map);
                batch_queued.push_back(std::find(queued_.begin(), queued_.end(), p.entry) != queued_.end());
            }
            const bool gather = wants_maps_gathered(batch_maps_read);
            const bool layered = !queued_.empty() || gather;
            if (layered) {
                const BatchCall last(b, n - 1, nullptr);
                std::string error;
                profiler().begin(gl(), b.stats ? &layered_stats : nullptr);
                // The gathering records its own pass (cube_batch_maps.hpp); the queued maps'
                // draws are one pass, whatever passes each map's fill begins.
                antumbra_status drawn = ANTUMBRA_OK;
                if (gather) drawn = gather_maps_in_array(batch_maps, batch_queued, error);
                if (drawn == ANTUMBRA_OK && !queued_.empty()) {
                    profiler().begin_group("shadow_maps_layered");
                    drawn = draw_queued_maps(last.call, settings_, error);
                    profiler().end_group();
                }
                profiler().end(gpu_memory());
                if (drawn != ANTUMBRA_OK) {
                    for (Entry* e : queued_) e->key.reset();  // not drawn: never reused
                    return fail(drawn, error);
                }
                // The last light's map may now be a layer of a new array (its texture a
                // new view): what the technique exports of it is taken again.
                if (has_map_) map_ready(last.call, settings_);
            }

            antumbra_plugin_stats resolve_stats{};
            resolve_stats.struct_size = sizeof resolve_stats;
            resolve_stats.flags = flags;
            profiler().begin(gl(), b.stats ? &resolve_stats : nullptr);
            profiler().begin_pass("resolve");
            const antumbra_status resolved = resolve_batch(b, prepared);
            if (resolved != ANTUMBRA_OK) {
                profiler().end_pass();
                profiler().end(gpu_memory());
                return resolved;
            }
            profiler().end_pass();
            enforce_budget();
            profiler().end(gpu_memory());

            if (b.light_stats)
                for (uint32_t i = 0; i < n; ++i) b.light_stats[i].cache_bytes = map_memory();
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
                if (layered) add(layered_stats);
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
        info.bytes = t.map_memory();
        info.hits = t.hits_;
        info.misses = t.misses_;
        info.evictions = t.evictions_;
        *out = info;
        return ANTUMBRA_OK;
    }

    std::map<uint32_t, Entry> entries_;  // by light id
    Entry* current_ = nullptr;           // the entry of this call's light
    std::vector<Entry*> queued_;         // entries whose maps queue_map_draw took, this batch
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
