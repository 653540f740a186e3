// `arealight`: soft shadows of rect, disc and sphere lights, simulated by N point samples
// spread over the light (grid, stratified jitter or Halton), each with a shadow map.
//
// All N maps live in one 2D-array texture (lib/shadow ShadowMapArray), drawn in one
// layered pass: one instanced draw per casting instance, whatever N. The resolve reads
// every map from one texture unit and sums in float in one screen pass, giving the
// fraction of the light's samples that see each pixel: the quantity the reference
// estimates (docs/accuracy.md). When N maps at the chosen resolution exceed the memory
// budget, they are drawn and resolved in batches that add into a float target of the
// technique's own, then one pass divides. With sample_technique = volumes, each sample's
// occlusion is counted exactly by stencil shadow volumes instead (volume_samples.hpp), in
// the stencil bits the host grants. See docs/arealight.md.
#include "resolve.hpp"
#include "sample_set.hpp"
#include "unsure_region.hpp"
#include "volume_samples.hpp"

#include "shadow/area_technique.hpp"
#include "shadow/bias.hpp"
#include "shadow/caster_cull.hpp"
#include "plugin/frame_math.hpp"
#include "shadow/map_inputs.hpp"
#include "shadow/params.hpp"
#include "plugin/render_target.hpp"
#include "shadow/shadow_map_array.hpp"

#include "plugin/negotiation.hpp"
#include "plugin/technique_base.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <optional>
#include <vector>

namespace {

using namespace antumbra;

constexpr plugin::Param<int> kParamSamples{shadow::kFirstPluginParamId};
constexpr plugin::Param<shadow::SamplePattern> kParamPattern{shadow::kFirstPluginParamId + 1};
constexpr plugin::Param<int> kParamSeed{shadow::kFirstPluginParamId + 2};
constexpr plugin::Param<int> kParamMemoryBudget{shadow::kFirstPluginParamId + 3};
constexpr plugin::Param<bool> kParamAdaptive{shadow::kFirstPluginParamId + 4};
constexpr plugin::Param<int> kParamCoarseSamples{shadow::kFirstPluginParamId + 5};
// A light smaller than a texel is drawn as a hard light at the resolution of the shadowmap
// plugin's default, whose hard edges the tests hold within 0.1 % misclassified.
constexpr int kHardLightResolution = 2048;
enum class SampleTechnique : uint32_t { shadow_map = 0, volumes = 1 };
constexpr plugin::Param<SampleTechnique> kParamSampleTechnique{shadow::kFirstPluginParamId + 6};

// What the maps drawn last depend on: when all of this is as it was, they are reused.
struct MapKey {
    shadow::MapInputs inputs;
    arealight::SampleSettings samples;
    std::vector<glm::dmat4> frusta;
    bool operator==(const MapKey& o) const {
        return inputs == o.inputs && samples.count == o.samples.count && samples.pattern == o.samples.pattern &&
               samples.seed == o.samples.seed && samples.coarse_first == o.samples.coarse_first &&
               frusta.size() == o.frusta.size() &&
               std::memcmp(frusta.data(), o.frusta.data(), frusta.size() * sizeof(glm::dmat4)) == 0;
    }
};

class AreaLightTechnique final : public plugin::Technique {
public:
    using Technique::Technique;

protected:
    antumbra_status prepare(const antumbra_call& call) override {
        plan(call);
        // Volumes are counted per frame in the host's stencil: nothing to draw ahead.
        if (volumes_) return require_stencil(*call.frame);
        // Only a frame whose maps fit at once can be kept for render. Adaptive refinement
        // fits its maps to what the frame's depth shows: all of it is drawn in render.
        if (!casts_ || batch_ < int(layers_.size()) || coarse_ > 0) return ANTUMBRA_OK;
        return draw_maps(call, 0, int(layers_.size()), true);
    }

    antumbra_status render(const antumbra_call& call) override {
        plan(call);
        if (volumes_) return render_volumes(call);
        const int n = int(layers_.size());
        if (casts_ && batch_ >= n && coarse_ > 0) return render_adaptive(call);
        if (!casts_ || batch_ >= n) {
            if (casts_)
                if (antumbra_status st = draw_maps(call, 0, n, true)) return st;
            if (antumbra_status st = bind_output(*call.frame, false)) return st;
            upload_layers(call);
            return resolve_pass(call, {0, n, n, casts_, false, coarse_});
        }
        // Batches: each adds its sums (resolve.hpp) into the float target, then one division.
        // Every layer's data is uploaded once, before the first batch: re-uploading it per
        // batch (new storage each time) let Mesa llvmpipe 22.3's queued resolve of the
        // previous batch read the next batch's data (0.8 off without a glFinish per batch;
        // one upload needs no wait).
        if (antumbra_status st = ensure_accumulator(*call.frame)) return st;
        upload_layers(call);
        for (int first = 0; first < n; first += batch_) {
            const int count = std::min(batch_, n - first);
            if (antumbra_status st = draw_maps(call, first, count, false)) return st;
            bind_accumulator(*call.frame, first == 0);
            if (antumbra_status st = resolve_pass(call, {first, count, n, true, true, 0})) return st;
            gl().Disablei(GL_BLEND, 0);
        }
        return normalize_pass(call, n);
    }

    uint64_t gpu_memory() const override {
        return maps_.memory_bytes() + accumulator_.bytes() + volume_samples_.gpu_bytes() + layer_buffer_.gpu_bytes() +
               unsure_.gpu_bytes() + resolve_.gpu_bytes();
    }

private:
    // Adaptive, all maps at once: the coarse maps, a classify pass that writes their
    // estimate and flags where they disagree, then the refinement maps fitted to the
    // flagged receivers that read maps (instead of every receiver: their texels land where
    // they are read, and casters outside those frusta are not drawn), and a pass that
    // reads every layer at the flagged pixels only.
    antumbra_status render_adaptive(const antumbra_call& call) {
        const int n = int(layers_.size());
        if (antumbra_status st = draw_maps(call, 0, coarse_, false)) return st;
        if (antumbra_status st = bind_output(*call.frame, false)) return st;
        upload_layers(call);
        const int* vp = call.frame->viewport;
        unsure_.reset(gl(), vp);
        unsure_.bind(gl());
        arealight::ResolveRange range{0, n, n, true, false, coarse_};
        range.stage = arealight::ResolveRange::Stage::classify;
        if (antumbra_status st = resolve_pass(call, range, "classify")) return st;
        const arealight::UnsureRegion region = unsure_.read(gl());
        if (region.pixels == 0) return ANTUMBRA_OK;
        if (region.pixels_with_maps > 0) {
            arealight::refit_layers(layers_, size_t(coarse_), scene_, may_cast_,
                                    refit_receivers(call, region.view_box), call.light->desc.range, settings_,
                                    all_around_);
            std::vector<shadow::LightSpace> frusta;
            for (int i = coarse_; i < n; ++i) frusta.push_back(layers_[size_t(i)].light);
            profiler().begin_pass("refine_maps");
            maps_.render(gl(), *call.scene, frusta, settings_.bias, profiler(), &may_cast_, coarse_);
            profiler().end_pass();
            if (antumbra_status st = bind_output(*call.frame, false)) return st;
            upload_layers(call);
        }
        unsure_.bind(gl());
        gl().MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
        range.stage = arealight::ResolveRange::Stage::refine;
        return resolve_pass(call, range, "refine");
    }

    // The world box the refinement maps must cover: the flagged view-space box, grown by
    // what a lookup's receiver offset may move p (per unit distance from the light, at the
    // widest layer's texel) and a little for the float positions it was gathered from.
    shadow::Box refit_receivers(const antumbra_call& call, const shadow::Box& view_box) const {
        const glm::dmat4 world_from_view = glm::inverse(plugin::to_dmat4(call.frame->view));
        shadow::Box world;
        for (const glm::dvec3& c : view_box.corners()) world.add(glm::dvec3(world_from_view * glm::dvec4(c, 1.0)));
        const double reach = world.max_distance(reach_.light_centre) + reach_.light_radius;
        const double grow = reach_.offset_per_distance * reach + 1e-3 * glm::length(world.max - world.min) +
                            1e-6 * reach;
        world.min -= glm::dvec3(grow);
        world.max += glm::dvec3(grow);
        return world;
    }

    antumbra_status require_stencil(const antumbra_plugin_frame& frame) const {
        if (arealight::granted_counting_bits(frame) != 0) return ANTUMBRA_OK;
        char mask[16];
        std::snprintf(mask, sizeof mask, "0x%X", frame.stencil_mask);
        return fail(ANTUMBRA_ERROR_MISSING_TARGET,
                    std::string("arealight: sample_technique = volumes counts each sample's shadow volumes in the "
                                "host's stencil, but the frame grants none (") +
                        (frame.depth_stencil.name == 0 ? "depth_stencil is 0" : "stencil_mask " + std::string(mask) +
                                                                                    " lacks bit 0") +
                        "); grant stencil bits from bit 0 (8 for counts up to 255) or use sample_technique = "
                        "shadow_map");
    }

    // Per sample: count its volumes in the host's stencil, then add the sample's conditions
    // into the float target where the count is 0; one pass divides at the end. Adaptive:
    // the coarse samples alike over the whole viewport, a pass that flags where their exact
    // counts disagree, then the other samples only there (render_volume_refinement).
    antumbra_status render_volumes(const antumbra_call& call) {
        const antumbra_plugin_frame& frame = *call.frame;
        if (antumbra_status st = require_stencil(frame)) return st;
        const uint32_t bits = arealight::granted_counting_bits(frame);
        std::string error;
        if (!volume_samples_.ensure(gl(), error)) return fail(ANTUMBRA_ERROR_GL, "arealight: " + error);
        if (antumbra_status st = ensure_accumulator(frame)) return st;
        if (antumbra_status st = bind_counting_target(frame)) return st;
        const int n = int(layers_.size());
        // With nothing casting, every sample's conditions are exact already: no refinement.
        const int whole = casts_ && coarse_ > 0 ? coarse_ : n;
        layer_buffer_.upload(gl(), layers_, plugin::to_dmat4(frame.view));
        const bool sphere = call.light->desc.type == ANTUMBRA_LIGHT_AREA_SPHERE;
        // A sphere divides by the samples facing p, whatever occludes them (green), or by its
        // stand-ins where none faces p (alpha); with nothing casting, the same pass gives the
        // visible counts too (red, blue).
        if (sphere || !casts_) {
            const GLboolean visible = casts_ ? GL_FALSE : GL_TRUE;
            gl().ColorMaski(0, visible, GL_TRUE, visible, GL_TRUE);
            if (antumbra_status st = add_conditions(call, 0, whole, "facing")) return st;
        }
        for (int i = 0; casts_ && i < whole; ++i)
            if (antumbra_status st = add_counted_sample(call, i, bits, false)) return st;
        if (whole < n)
            if (antumbra_status st = render_volume_refinement(call, bits)) return st;
        gl().Disable(GL_STENCIL_TEST);
        gl().Disablei(GL_BLEND, 0);
        return normalize_pass(call, n, whole < n ? whole : 0);
    }

    // Sample i's volumes counted in the stencil (inside the current scissor box), then its
    // conditions added where the count is 0: over the whole viewport, or (`refine`) only
    // over the tiles the unsure-region buffer lists.
    antumbra_status add_counted_sample(const antumbra_call& call, int i, uint32_t bits, bool refine) {
        volume_samples_.count(gl(), profiler(), call, layers_[size_t(i)].origin, bits);
        gl().Disable(GL_DEPTH_TEST);
        gl().StencilMask(0);
        gl().StencilFunc(GL_EQUAL, 0, bits);
        gl().StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        gl().ColorMaski(0, GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);  // lit as facing or as stand-in
        return add_conditions(call, i, 1, refine ? "refine_add" : "sample_add", refine);
    }

    // Adaptive with volumes. Each coarse sample's count is exact, so where they agree (all
    // see the light or none does) the pixel is final; the classify pass flags the rest and
    // lists their 16 x 16 tiles. The other N - coarse samples are then counted inside the
    // listed tiles' bounding box only (the scissor: a volume's cost is its fill) and added
    // over every pixel of the listed tiles only (their quads), so their cost follows the
    // penumbra's screen area, not the screen's. The normalize pass divides a pixel of a
    // listed tile by N, the others by the coarse count (a sphere's estimate is a ratio of
    // its own sums).
    antumbra_status render_volume_refinement(const antumbra_call& call, uint32_t bits) {
        const antumbra_plugin_frame& frame = *call.frame;
        const int n = int(layers_.size());
        unsure_.reset(gl(), frame.viewport);
        unsure_.bind(gl());
        // The classify pass reads the sums the samples' passes wrote into the bound target;
        // it writes no colour, and the barrier makes the earlier writes visible to it.
        gl().Disable(GL_STENCIL_TEST);
        gl().ColorMaski(0, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        gl().TextureBarrier();
        std::string error;
        profiler().begin_pass("classify");
        const bool classified = resolve_.classify_sums(gl(), call, accumulator_.texture(), coarse_, error);
        profiler().count_draw(1);
        profiler().end_pass();
        if (!classified) return fail(ANTUMBRA_ERROR_GL, error);
        const arealight::UnsureRegion region = unsure_.read(gl());
        if (region.tiles == 0) return ANTUMBRA_OK;
        gl().MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
        const std::array<int, 4>& box = region.tile_box;
        gl().ScissorIndexed(0, box[0], box[1], box[2], box[3]);
        if (call.light->desc.type == ANTUMBRA_LIGHT_AREA_SPHERE) {
            gl().ColorMaski(0, GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
            if (antumbra_status st = add_conditions(call, coarse_, n - coarse_, "refine_facing", true)) return st;
        }
        for (int i = coarse_; i < n; ++i)
            if (antumbra_status st = add_counted_sample(call, i, bits, true)) return st;
        const int* vp = frame.viewport;
        gl().ScissorIndexed(0, vp[0], vp[1], vp[2], vp[3]);
        return ANTUMBRA_OK;
    }

    // The accumulated sums divided into the host's output.
    // Adaptive (`coarse_samples` > 0): pixels outside the listed tiles summed only the
    // coarse samples.
    antumbra_status normalize_pass(const antumbra_call& call, int total_samples, int coarse_samples = 0) {
        if (antumbra_status st = bind_output(*call.frame, false)) return st;
        std::string error;
        if (coarse_samples > 0) unsure_.bind(gl());
        profiler().begin_pass("normalize");
        const bool ok = resolve_.normalize(gl(), call, accumulator_.texture(), total_samples, error, coarse_samples);
        profiler().count_draw(1);
        profiler().end_pass();
        if (!ok) return fail(ANTUMBRA_ERROR_GL, error);
        return ANTUMBRA_OK;
    }

    // Adds the sums (resolve.hpp) of layers [first, first + count) without maps; `refine`:
    // only over the tiles the unsure-region buffer lists (every pixel of them).
    antumbra_status add_conditions(const antumbra_call& call, int first, int count, const char* pass,
                                   bool refine = false) {
        std::string error;
        layer_buffer_.bind(gl());  // the volume draws use the same binding slot
        if (refine) unsure_.bind(gl());
        arealight::ResolveRange range{first, count, int(layers_.size()), false, true, 0};
        if (refine) {
            range.stage = arealight::ResolveRange::Stage::refine;
            range.whole_tiles = true;
        }
        profiler().begin_pass(pass);
        const bool ok = resolve_.draw(gl(), call, settings_, range, reach_, may_cast_, error, &unsure_);
        profiler().count_draw(1);
        profiler().end_pass();
        if (!ok) return fail(ANTUMBRA_ERROR_GL, error);
        return ANTUMBRA_OK;
    }

    // The float target as colour and the host's depth-stencil image (its depth tests the
    // volumes, its granted bits count them), cleared, adding from here on.
    antumbra_status bind_counting_target(const antumbra_plugin_frame& frame) {
        if (!counting_fbo_) counting_fbo_ = gl::make_framebuffer(gl());
        const GLuint fbo = counting_fbo_.get();
        gl().NamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, accumulator_.texture(), 0);
        if (frame.depth_stencil.target == ANTUMBRA_GL_RENDERBUFFER)
            gl().NamedFramebufferRenderbuffer(fbo, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, frame.depth_stencil.name);
        else
            gl().NamedFramebufferTexture(fbo, GL_DEPTH_STENCIL_ATTACHMENT, frame.depth_stencil.name, 0);
        gl().NamedFramebufferDrawBuffer(fbo, GL_COLOR_ATTACHMENT0);
        const GLenum status = gl().CheckNamedFramebufferStatus(fbo, GL_DRAW_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            char hex[16];
            std::snprintf(hex, sizeof hex, "0x%04X", status);
            return fail(ANTUMBRA_ERROR_GL, std::string("arealight: the float target with the host's depth_stencil "
                                                       "image is an incomplete framebuffer (status ") +
                                               hex + ")");
        }
        gl().BindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
        set_accumulating_state(frame);
        const GLfloat zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        gl().ClearBufferfv(GL_COLOR, 0, zero);
        return ANTUMBRA_OK;
    }

    // The frame's samples, their frusta, and how many maps one batch may hold.
    void plan(const antumbra_call& call) {
        using plugin::param;
        settings_ = shadow::read_map_settings(call);
        samples_.count = param(call, kParamSamples);
        samples_.pattern = param(call, kParamPattern);
        samples_.seed = uint32_t(param(call, kParamSeed));
        volumes_ = param(call, kParamSampleTechnique) == SampleTechnique::volumes;
        // Adaptive refines where a coarse prefix of the samples disagrees (maps or volumes).
        const bool adaptive = param(call, kParamAdaptive);
        samples_.coarse_first = adaptive;
        coarse_ = adaptive ? std::min(param(call, kParamCoarseSamples), samples_.count) : 0;
        if (coarse_ >= samples_.count) coarse_ = 0;
        scene_ = shadow::shadow_scene_from(*call.scene);
        const shadow::ShadowScene& scene = scene_;
        layers_ = arealight::sample_layers(call.light->desc, scene, samples_, settings_, &all_around_);
        // Casters that shadow no receiver from any point of the light (a ground plane under
        // everything) stay out of the maps: they would fill most of every layer for nothing.
        may_cast_ = shadow::casters_that_may_shadow(scene, shadow::AreaLight::from(call.light->desc).bounds());
        casts_ = shadow::needs_map(*call.light, scene) &&
                 std::find(may_cast_.begin(), may_cast_.end(), true) != may_cast_.end();
        // A light below one texel at its nearest caster casts hard shadows at this resolution
        // (sample_set.hpp): its N maps would be N copies of one hard map, whose edge error
        // no averaging removes. It gets one map at a hard shadow map's resolution instead,
        // as many texels as 16 maps at the default 512^2 (docs/arealight.md, "A light below
        // a texel").
        hard_light_ = !volumes_ && casts_ &&
                      arealight::casts_hard_shadows(shadow::AreaLight::from(call.light->desc), layers_, scene, may_cast_,
                                                    settings_.resolution);
        if (hard_light_) {
            settings_.resolution = std::max(settings_.resolution, kHardLightResolution);
            samples_.count = 1;
            samples_.coarse_first = false;
            coarse_ = 0;
            layers_ = arealight::sample_layers(call.light->desc, scene, samples_, settings_, &all_around_);
        }
        reach_ = caster_reach(call);
        const uint64_t budget = uint64_t(param(call, kParamMemoryBudget)) << 20;
        const uint64_t per_map = uint64_t(settings_.resolution) * uint64_t(settings_.resolution) *
                                 shadow::depth_format_info(settings_.format).bytes_per_texel;
        batch_ = int(std::clamp<uint64_t>(budget / per_map, 1, layers_.size()));
    }

    // The light's ball, and how far a lookup's receiver offset may move p per unit distance
    // (area-light layers are perspective: a texel is 2 d tan_half / resolution wide at d).
    shadow::CasterReach caster_reach(const antumbra_call& call) const {
        const shadow::AreaLight light = shadow::AreaLight::from(call.light->desc);
        double widest = 0.0;
        for (const shadow::MapLayerInfo& l : layers_) widest = std::max(widest, l.light.tan_half);
        const shadow::ReceiverOffset offset = shadow::receiver_offset(settings_.bias);
        shadow::CasterReach reach;
        reach.light_centre = light.centre;
        reach.light_radius = light.extent();
        reach.offset_per_distance = (offset.towards_light + offset.along_normal) * 2.0 * widest / settings_.resolution;
        return reach;
    }

    // Draws the maps of layers [first, first + count) into array layers [0, count).
    antumbra_status draw_maps(const antumbra_call& call, int first, int count, bool cacheable) {
        MapKey key{shadow::MapInputs::of(call, settings_), samples_, {}};
        for (const shadow::MapLayerInfo& l : layers_) key.frusta.push_back(l.light.view_proj);
        if (cacheable && maps_.allocated() && key_ && *key_ == key) {
            if (call.stats) call.stats->cached = 1;
            return ANTUMBRA_OK;
        }
        key_.reset();
        std::string error;
        if (!maps_.ensure(gl(), settings_.resolution, batch_, settings_.format, error))
            return fail(ANTUMBRA_ERROR_GL, error);
        std::vector<shadow::LightSpace> frusta;
        for (int i = first; i < first + count; ++i) frusta.push_back(layers_[size_t(i)].light);
        // Not bound for sampling while drawn into (the previous batch's resolve read it).
        gl().BindTextureUnit(shadow::kUnitShadowArray, 0);
        profiler().begin_pass("shadow_maps");
        maps_.render(gl(), *call.scene, frusta, settings_.bias, profiler(), &may_cast_);
        profiler().end_pass();
        if (cacheable) key_ = key;
        return ANTUMBRA_OK;
    }

    void upload_layers(const antumbra_call& call) {
        layer_buffer_.upload(gl(), layers_, plugin::to_dmat4(call.frame->view));
    }

    // Resolves layers [range.first_layer, + layer_count), whose maps the array holds from
    // slot 0 (the whole frame, or the current batch).
    antumbra_status resolve_pass(const antumbra_call& call, const arealight::ResolveRange& range,
                                 const char* pass = "resolve") {
        std::string error;
        layer_buffer_.bind(gl());
        if (range.has_maps) maps_.bind_for_lookup(gl(), shadow::kUnitShadowArray);
        profiler().begin_pass(pass);
        const bool ok = resolve_.draw(gl(), call, settings_, range, reach_, may_cast_, error, &unsure_);
        for (int i = 0; i < resolve_.draws(); ++i) profiler().count_draw(1);
        profiler().end_pass();
        if (!ok) return fail(ANTUMBRA_ERROR_GL, error);
        return ANTUMBRA_OK;
    }

    // Draws into the float target from here on, adding (the first batch clears it).
    void bind_accumulator(const antumbra_plugin_frame& frame, bool clear) {
        accumulator_.bind(gl());
        set_accumulating_state(frame);
        if (clear) {
            const GLfloat zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
            gl().ClearNamedFramebufferfv(accumulator_.framebuffer(), GL_COLOR, 0, zero);
        }
    }

    // The host's viewport, (lit, faced, stand-in lit, stand-ins) written, nothing tested,
    // additive blending.
    void set_accumulating_state(const antumbra_plugin_frame& frame) {
        const int* vp = frame.viewport;
        gl().ViewportIndexedf(0, float(vp[0]), float(vp[1]), float(vp[2]), float(vp[3]));
        gl().Enablei(GL_SCISSOR_TEST, 0);
        gl().ScissorIndexed(0, vp[0], vp[1], vp[2], vp[3]);
        gl().ColorMaski(0, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        gl().Disable(GL_DEPTH_TEST);
        gl().Disable(GL_STENCIL_TEST);
        gl().Disable(GL_CULL_FACE);
        gl().Enablei(GL_BLEND, 0);
        gl().BlendEquationi(0, GL_FUNC_ADD);
        gl().BlendFunci(0, GL_ONE, GL_ONE);
    }

    antumbra_status ensure_accumulator(const antumbra_plugin_frame& frame) {
        const int w = frame.viewport[0] + frame.viewport[2], h = frame.viewport[1] + frame.viewport[3];
        if (!accumulator_.ensure(gl(), w, h, GL_RGBA32F, false))
            return fail(ANTUMBRA_ERROR_GL, "the RGBA32F accumulation target (" + std::to_string(w) + "x" +
                                               std::to_string(h) + ") is incomplete");
        return ANTUMBRA_OK;
    }

    shadow::MapSettings settings_;
    arealight::SampleSettings samples_;
    std::vector<shadow::MapLayerInfo> layers_;
    shadow::ShadowScene scene_;   // this call's bounds
    bool all_around_ = false;     // sample_layers: sphere maps look at every receiver
    arealight::UnsureRegionBuffer unsure_;  // adaptive: where the coarse layers disagreed
    bool casts_ = false;
    std::vector<bool> may_cast_;  // per scene instance: may shadow a receiver (caster_cull.hpp)
    shadow::CasterReach reach_;   // where the maps are worth reading (caster_spheres.hpp)
    int batch_ = 1;
    int coarse_ = 0;  // adaptive: layers of the coarse estimate (0 = off)
    shadow::ShadowMapArray maps_;
    shadow::MapLayerBuffer layer_buffer_;
    arealight::Resolve resolve_;
    std::optional<MapKey> key_;
    plugin::RenderTarget accumulator_;  // resolve.hpp's sums of batches, at the host's pixel positions
    bool volumes_ = false;              // sample_technique = volumes
    bool hard_light_ = false;           // casts_hard_shadows: one map at kHardLightResolution
    arealight::VolumeSamples volume_samples_;
    gl::Framebuffer counting_fbo_;      // accumulator_ + the host's depth-stencil image
};

const double kSampleSweep[] = {1, 4, 16, 64, 256};
const double kPatternSweep[] = {0, 1, 2};
const double kBoolSweep[] = {0, 1};
const char* const kPatternLabels[] = {"grid", "stratified", "halton"};
const char* const kSampleTechniqueLabels[] = {"shadow_map", "volumes"};

const std::vector<antumbra_param_info>& params() {
    static const std::vector<antumbra_param_info> p = [] {
        shadow::ParamDefaults d;
        d.resolution = 512;
        d.max_resolution = 4096;
        // Resolution is not swept: the benchmark's full sweep covers samples x pattern x
        // adaptive, the axes of the error-vs-cost curve.
        std::vector<antumbra_param_info> all = shadow::area_map_params(d);
        all.push_back(shadow::screen_split_param());
        using namespace antumbra::plugin;
        all.push_back(param_int(kParamSamples, "samples",
                                "Point samples on the light, each with its own shadow map (layers of one array).", 1,
                                1024, 16,
                                ANTUMBRA_PARAM_SWEEP | ANTUMBRA_PARAM_LOG_SCALE | ANTUMBRA_PARAM_SAMPLE_COUNT,
                                kSampleSweep));
        all.push_back(param_enum(kParamPattern, "pattern",
                                 "How samples spread over the light: regular grid, stratified jitter (one random "
                                 "point per grid cell), or the Halton (2, 3) sequence. Deterministic for a seed.",
                                 kPatternLabels, uint32_t(shadow::SamplePattern::stratified), ANTUMBRA_PARAM_SWEEP,
                                 kPatternSweep));
        all.push_back(param_int(kParamSeed, "seed", "Seed of the stratified jitter and the Halton rotation.", 0,
                                1 << 30, 0));
        all.push_back(param_int(kParamMemoryBudget, "map_memory_mb",
                                "Most memory the maps of one batch may hold; more samples are drawn and resolved in "
                                "batches into a float target.",
                                1, 4096, 256));
        all.push_back(param_bool(kParamAdaptive, "adaptive",
                                 "Read every sample only where a well-spread coarse subset of them disagrees (a "
                                 "penumbra); elsewhere the coarse estimate stands (all lit or all shadowed).",
                                 false, ANTUMBRA_PARAM_SWEEP));
        all.back().sweep_values = kBoolSweep;
        all.back().sweep_count = 2;
        all.push_back(param_int(kParamCoarseSamples, "coarse_samples",
                                "adaptive: samples of the coarse estimate (the first of the coarse-first order).", 1,
                                256, 16));
        all.push_back(param_enum(kParamSampleTechnique, "sample_technique",
                                 "How each sample's occlusion is found: its shadow map (approximate, any frame), or "
                                 "its stencil shadow volumes (exact; the error left is the light's sampling). "
                                 "volumes counts in the host's stencil: the frame must grant stencil bits from bit 0 "
                                 "and a depth_stencil image, else render returns ANTUMBRA_ERROR_MISSING_TARGET. "
                                 "adaptive applies to both: with volumes the other samples are counted only in the "
                                 "screen tiles where the coarse ones disagree.",
                                 kSampleTechniqueLabels, uint32_t(SampleTechnique::shadow_map), ANTUMBRA_PARAM_SWEEP,
                                 kBoolSweep));
        return all;
    }();
    return p;
}

plugin::Description description() {
    return shadow::area_light_description(
        "arealight",
        "Soft shadows of rect, disc and sphere lights from N point samples, one shadow map each in one 2D "
        "array, resolved in one float-accumulating pass; or, with sample_technique = volumes, each sample's "
        "shadow volumes counted in the host's stencil (then the frame must grant stencil).",
        "1.0.0", params());
}

}  // namespace

ANTUMBRA_PLUGIN(AreaLightTechnique, description())
