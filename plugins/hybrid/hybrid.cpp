// `hybrid`: exact hard shadows at shadow-map cost where the map can be trusted. A 2D
// shadow map (and an edge map of the silhouettes' light-space footprint) sorts every pixel
// into lit, shadowed and unsure; shadow volumes (lib/volumes) are rasterized only over the
// screen tiles holding unsure pixels, scissored, and count only where the stencil marks a
// pixel unsure. The output equals the volumes'. docs/hybrid.md gives the argument for why
// the unsure set covers every pixel the map can get wrong, and the measured cost.
#include "light_classifier.hpp"
#include "path_choice.hpp"
#include "unsure_region.hpp"

#include "volumes/volume_technique.hpp"

#include "plugin/negotiation.hpp"
#include "plugin/technique_base.hpp"

#include "gl/deferred_timer.hpp"

#include <antumbra/ext/hybrid_path.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <string>
#include <unordered_map>
#include <vector>

namespace {

using namespace antumbra;
using namespace antumbra::volumes;

enum Output { kVisibility = 0, kUnsureMask = 1 };
enum ClassifyMode { kAuto = 0, kAlwaysClassify = 1, kNeverClassify = 2 };
// Stable parameter ids (the get/set keys), with the type each is read as.
constexpr plugin::Param<int> kResolutionId{1};
constexpr plugin::Param<int> kTileSizeId{2};
constexpr plugin::Param<double> kMarginId{3};
constexpr plugin::Param<Counting> kCountingId{4};
constexpr plugin::Param<Output> kOutputId{5};
constexpr plugin::Param<ClassifyMode> kClassifyId{6};

const char* const kCountingLabels[] = {"z_pass", "z_fail", "automatic"};
const char* const kOutputLabels[] = {"visibility", "unsure_mask"};
const char* const kClassifyLabels[] = {"auto", "always_classify", "never_classify"};
const double kResolutionSweep[] = {512, 1024, 2048, 4096};
const double kTileSweep[] = {8, 16, 32, 64};
const double kMarginSweep[] = {1.0, 2.0};
const double kCountingSweep[] = {kZPass, kZFail, kAutomatic};
const double kClassifySweep[] = {kAuto, kAlwaysClassify, kNeverClassify};

const antumbra_param_info kParams[] = {
    plugin::param_int(kResolutionId, "resolution",
                      "Shadow-map texels per side: a finer map leaves fewer pixels unsure (the volumes' fill) at "
                      "the map pass's cost",
                      256, 8192, 1024, ANTUMBRA_PARAM_SWEEP, kResolutionSweep),
    plugin::param_int(kTileSizeId, "tile_size",
                      "Screen tile side in pixels: the volumes are rasterized over the tiles holding an unsure "
                      "pixel (scissored), so smaller tiles cut more fill",
                      4, 256, 16, ANTUMBRA_PARAM_SWEEP, kTileSweep),
    plugin::param_float(kMarginId, "margin",
                        "Classification margin: scales the silhouette reach and every depth tolerance. 1 is what "
                        "the argument in docs/hybrid.md needs; below 1 the output is no longer exact",
                        0.0, 8.0, 1.0, ANTUMBRA_PARAM_SWEEP, kMarginSweep),
    plugin::param_enum(kCountingId, "counting",
                       "How the stencil counts in the unsure pixels: z-pass, z-fail (capped), or automatic (z-fail "
                       "only for instances whose volume can reach the eye)",
                       kCountingLabels, kAutomatic, ANTUMBRA_PARAM_SWEEP, kCountingSweep),
    plugin::param_enum(kOutputId, "output",
                       "What the output texture receives: the visibility, or (debugging, the viewer) the unsure "
                       "mask, 1 where the volumes decide and 0 where the map does",
                       kOutputLabels, kVisibility),
    plugin::param_enum(kClassifyId, "classify",
                       "Whether a light's pixels are classified by the map: auto (per light, by the measured cost "
                       "of each path: plain volumes where the map and the classification cost more than the fill "
                       "they save, re-measured now and then), always_classify, or never_classify (plain volumes "
                       "over the viewport, no map). Exact either way; the choice is reported by the extension "
                       "antumbra.hybrid_path/1",
                       kClassifyLabels, kAuto, ANTUMBRA_PARAM_SWEEP, kClassifySweep),
};

// Scissor rectangles: each re-submits the volume geometry, so more rectangles trade fill
// for vertex work. Per frame the cover with the least estimated cost wins: vertices times
// kVertexWeight plus covered pixels (docs/hybrid.md, "Choosing the saving").
constexpr size_t kRectChoices[] = {1, 2, 4, 8, 16};
constexpr double kVertexWeight = 4.0;

// The stencil split. The count needs the run of granted bits from bit 0 (counts are kept
// modulo 2^k; at least bit 0). The unsure mark is one more bit above the count, so an
// increment never carries into it: the highest granted bit above the run, or, when the
// run is all there is and has 4 bits or more, its top bit. With fewer bits there is no
// mark: the volumes then count on every pixel of the scissored tiles (still exact; only
// the stencil test's rejection of the sure pixels is lost).
struct StencilSplit {
    uint32_t unsure = 0;
    uint32_t count = 0;
};
StencilSplit split_stencil(uint32_t granted) {
    StencilSplit s;
    const uint32_t run = counting_bits(granted);
    const uint32_t above = granted & ~run & 0xFFu;
    if (above) {
        for (int bit = 7; bit >= 0 && !s.unsure; --bit)
            if (above & (1u << bit)) s.unsure = 1u << bit;
    } else if (run >= 0x0Fu) {
        s.unsure = (run + 1u) >> 1;  // the run's top bit
    }
    s.count = run & ~s.unsure;
    return s;
}

class Hybrid final : public VolumeTechnique {
public:
    using VolumeTechnique::VolumeTechnique;

protected:
    antumbra_status render(const antumbra_call& call) override {
        collect_timings();
        const hybrid::PathChooser::Decision decision = planned_path(call);
        const bool timed = self_timed(call);
        if (timed) timer_.begin(gl());
        in_render_ = true;
        antumbra_hybrid_path_info info{};
        info.light_id = call.light->id;
        const antumbra_status st = render_path(call, decision, info);
        in_render_ = false;
        if (st != ANTUMBRA_OK) {
            timer_.cancel();
            return st;
        }
        // Only a call that ran what the chooser asked for counts towards its comparison.
        const bool chosen = plugin::param(call, kClassifyId) == kAuto && info.reason == uint32_t(decision.reason) &&
                            info.path == uint32_t(decision.path);
        if (chosen) {
            LightPaths& light = paths_for(call);
            light.chooser.ran();
            const uint64_t tag = (uint64_t(call.light->id) << 8) | (uint64_t(kRenderTag) << 4) | info.path;
            if (timed) timer_.end(gl(), tag);
            if (cost_source_) light.chooser.measured(decision.path, cost_source_(cost_user_, call.light->id, info.path));
        } else {
            timer_.cancel();
        }
        const hybrid::PathChooser& chooser = paths_for(call).chooser;
        info.classify_ms = chooser.cost(hybrid::Path::classify);
        info.volumes_ms = chooser.cost(hybrid::Path::volumes);
        info.calls_until_probe = chooser.calls_until_probe();
        last_call_ = info;
        has_last_call_ = true;
        return ANTUMBRA_OK;
    }

    antumbra_status render_path(const antumbra_call& call, const hybrid::PathChooser::Decision& decision,
                                antumbra_hybrid_path_info& info) {
        bool issued = false;
        if (antumbra_status st = update(call, issued)) return st;
        const antumbra_plugin_frame& frame = *call.frame;
        const StencilSplit stencil = split_stencil(frame.stencil_mask);
        if (!stencil.count)
            return fail(ANTUMBRA_ERROR_MISSING_TARGET,
                        "hybrid: frame->stencil_mask 0x" + hex(frame.stencil_mask) +
                            " does not grant bit 0: the hybrid counts shadow volumes in the granted run of stencil "
                            "bits from bit 0 (1 bit at least, counts modulo 2; 8 bits give counts modulo 128 "
                            "and a bit that confines counting to the unsure pixels)");
        const DepthConvention depth = depth_convention(frame);
        const bool mask_output = plugin::param(call, kOutputId) == kUnsureMask;
        if (antumbra_status st = bind_output(frame, false)) return st;
        std::string error;
        if (!volumes_.light_reach_pass(gl(), profiler(), frame, call.light->desc, error))
            return fail(ANTUMBRA_ERROR_MISSING_TARGET, "hybrid: " + error);
        if (call.light->desc.flags & ANTUMBRA_LIGHT_NO_SHADOWS) return nothing_casts(mask_output);
        const std::vector<InstancePlan> plans =
            volumes_.plan(gl(), call, depth, kSilhouette, plugin::param(call, kCountingId));
        if (plans.empty()) return nothing_casts(mask_output);

        if (antumbra_status st = bind_output(frame, true)) return st;
        const hybrid::ClassifierSettings settings = classifier_settings(call);
        std::vector<std::array<GLint, 4>> scissors;
        bool marked = stencil.unsure != 0;
        const bool classifying = mask_output || decision.path == hybrid::Path::classify;
        if (classifying && (classifier_.has_map() || mask_output)) {
            info.path = ANTUMBRA_HYBRID_PATH_CLASSIFY;
            info.reason = uint32_t(decision.reason);
            const std::vector<uint32_t>& tiles = classifier_.classify(gl(), profiler(), call, settings, depth);
            if (mask_output) {
                gl().Disable(GL_STENCIL_TEST);
                classifier_.draw_unsure(gl(), frame, true);
                return ANTUMBRA_OK;
            }
            const std::vector<hybrid::TileRect> rects = cheapest_cover(tiles, plans, settings.tile_size);
            if (rects.empty()) return ANTUMBRA_OK;
            scissors = to_scissors(rects, frame, settings.tile_size);
        } else {
            // Plain volumes over the whole viewport, unmarked, as the volumes plugin counts:
            // chosen (the classification would cost more than it saves), or there is no map
            // (a point light: no cube map here yet; no caster in the light's view), where every
            // surface pixel is unsure and classifying would only confirm it.
            info.path = ANTUMBRA_HYBRID_PATH_VOLUMES;
            info.reason = classifying ? uint32_t(ANTUMBRA_HYBRID_REASON_NO_MAP) : uint32_t(decision.reason);
            scissors.push_back({frame.viewport[0], frame.viewport[1], frame.viewport[2], frame.viewport[3]});
            marked = false;
        }

        // Zero the counts and mark the unsure pixels, inside the rectangles only.
        profiler().begin_pass("mark");
        gl().ColorMaski(0, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        gl().Enable(GL_STENCIL_TEST);
        gl().StencilFunc(GL_ALWAYS, int(stencil.unsure), stencil.unsure);
        gl().StencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
        const GLint zero = 0;
        for (const auto& r : scissors) {
            gl().ScissorIndexed(0, r[0], r[1], r[2], r[3]);
            gl().StencilMask(stencil.unsure | stencil.count);
            gl().ClearBufferiv(GL_STENCIL, 0, &zero);
            profiler().count_draw();
            if (!marked) continue;
            gl().StencilMask(stencil.unsure);
            classifier_.draw_unsure(gl(), frame, false);
            profiler().count_draw(1);
        }
        profiler().end_pass();

        volumes_.begin_volumes(gl(), depth);
        profiler().begin_pass("volumes");
        gl().StencilMask(stencil.count);
        if (marked)
            gl().StencilFunc(GL_EQUAL, int(stencil.unsure), stencil.unsure);  // count only where unsure
        else
            gl().StencilFunc(GL_ALWAYS, 0, stencil.count);
        for (const auto& r : scissors) {
            gl().ScissorIndexed(0, r[0], r[1], r[2], r[3]);
            volumes_.draw(gl(), profiler(), call, plans, depth, false);
        }
        profiler().end_pass();

        volumes_.fill_probe_pass(gl(), profiler(), call, plans, depth, scissors);

        profiler().begin_pass("resolve");
        for (const auto& r : scissors) {
            gl().ScissorIndexed(0, r[0], r[1], r[2], r[3]);
            volumes_.resolve(gl(), profiler(), depth, stencil.count);
        }
        profiler().end_pass();
        return ANTUMBRA_OK;
    }

    uint64_t gpu_memory() const override { return volumes_.gpu_bytes() + classifier_.gpu_bytes(); }

private:
    static std::string hex(uint32_t v) {
        char buf[16];
        std::snprintf(buf, sizeof buf, "%02X", v);
        return buf;
    }

    static hybrid::ClassifierSettings classifier_settings(const antumbra_call& call) {
        hybrid::ClassifierSettings s;
        s.resolution = plugin::param(call, kResolutionId);
        s.tile_size = std::max(1, plugin::param(call, kTileSizeId));
        s.margin = plugin::param(call, kMarginId);
        return s;
    }

    antumbra_status update(const antumbra_call& call, bool& issued) override {
        std::string error;
        if (!volumes_.ensure_resources(gl(), error)) return fail(ANTUMBRA_ERROR_GL, "hybrid: " + error);
        if (!classifier_.ensure_programs(gl(), error)) return fail(ANTUMBRA_ERROR_GL, "hybrid: " + error);
        if (call.light->desc.flags & ANTUMBRA_LIGHT_NO_SHADOWS) return ANTUMBRA_OK;
        // A prepare's map work belongs to the next render of its light: timed apart and added.
        const bool time_prepare = !in_render_ && self_timed(call);
        if (time_prepare) {
            collect_timings();
            timer_.begin(gl());
        }
        volumes_.prepare(gl(), profiler(), call, kSilhouette, issued);
        // The map is what plain volumes save: not drawn when this call will not classify.
        const bool classifying = plugin::param(call, kOutputId) == kUnsureMask ||
                                 planned_path(call).path == hybrid::Path::classify;
        const bool ok = !classifying || classifier_.update(gl(), profiler(), call, classifier_settings(call),
                                                           volumes_.silhouettes(), issued, error);
        if (time_prepare) timer_.end(gl(), (uint64_t(call.light->id) << 8) | (uint64_t(kPrepareTag) << 4));
        if (!ok) return fail(ANTUMBRA_ERROR_GL, "hybrid: " + error);
        return ANTUMBRA_OK;
    }

    // The path the next render of the call's light takes (before the map and the scene
    // tell whether there is anything to classify).
    hybrid::PathChooser::Decision planned_path(const antumbra_call& call) {
        switch (plugin::param(call, kClassifyId)) {
        case kAlwaysClassify: return {hybrid::Path::classify, hybrid::Reason::forced};
        case kNeverClassify: return {hybrid::Path::volumes, hybrid::Reason::forced};
        case kAuto: break;
        }
        return paths_for(call).chooser.next();
    }

    // The chooser of the call's light, started afresh when the viewport's size changes (a
    // new target: the costs measured before say nothing about it).
    struct LightPaths {
        hybrid::PathChooser chooser;
        int width = 0, height = 0;
    };
    LightPaths& paths_for(const antumbra_call& call) {
        // A host that makes and drops lights without end must not grow this without end.
        if (lights_.size() > kMaxLightsTracked && !lights_.count(call.light->id)) lights_.clear();
        LightPaths& light = lights_[call.light->id];
        const int w = call.frame->viewport[2], h = call.frame->viewport[3];
        if (light.width != w || light.height != h) light = LightPaths{hybrid::PathChooser{}, w, h};
        return light;
    }

    bool self_timed(const antumbra_call& call) const {
        return !cost_source_ && plugin::param(call, kClassifyId) == kAuto &&
               plugin::param(call, kOutputId) == kVisibility;
    }

    // Hands the finished timer intervals to their lights' choosers (never waits).
    void collect_timings() {
        timer_.collect(gl(), [this](uint64_t tag, double ms) {
            const uint32_t light_id = uint32_t(tag >> 8);
            const auto found = lights_.find(light_id);
            if (found == lights_.end()) return;
            double& before = prepare_ms_[light_id];
            if (((tag >> 4) & 0xF) == kPrepareTag) {
                before += ms;
                return;
            }
            found->second.chooser.measured(hybrid::Path(tag & 0xF), ms + before);
            before = 0.0;
        });
    }

    // antumbra.hybrid_path/1
    const void* extension(const char* id) override {
        static const antumbra_ext_hybrid_path kExtension = {&Hybrid::ext_last_call, &Hybrid::ext_set_cost_source};
        if (std::strcmp(id, ANTUMBRA_EXT_HYBRID_PATH) == 0) return &kExtension;
        return nullptr;
    }
    static Hybrid* self(void* instance) { return static_cast<Hybrid*>(static_cast<plugin::Technique*>(instance)); }
    static antumbra_status ext_last_call(void* instance, antumbra_hybrid_path_info* out) {
        if (!instance || !out) return ANTUMBRA_ERROR_INVALID_ARGUMENT;
        const Hybrid* h = self(instance);
        if (!h->has_last_call_) return ANTUMBRA_ERROR_INVALID_STATE;
        *out = h->last_call_;
        return ANTUMBRA_OK;
    }
    static antumbra_status ext_set_cost_source(void* instance, antumbra_hybrid_cost_fn cost, void* user) {
        if (!instance) return ANTUMBRA_ERROR_INVALID_ARGUMENT;
        Hybrid* h = self(instance);
        h->cost_source_ = cost;
        h->cost_user_ = user;
        h->lights_.clear();
        h->prepare_ms_.clear();
        return ANTUMBRA_OK;
    }

    // No shadow anywhere: the light pass's visibility stands, and the mask is empty.
    antumbra_status nothing_casts(bool mask_output) {
        if (mask_output) {
            const GLfloat none[4] = {0.0f, 0.0f, 0.0f, 0.0f};
            gl().ClearBufferfv(GL_COLOR, 0, none);
        }
        return ANTUMBRA_OK;
    }

    // The volume vertices one draw of every plan submits (read back from the extraction's
    // indirect commands; the tile flags' read-back already waited for the GPU).
    uint64_t volume_vertices(const std::vector<InstancePlan>& plans) {
        uint64_t total = 0;
        for (const InstancePlan& p : plans) {
            if (!p.volume) continue;
            GLuint sides = 0, caps = 0;
            gl().GetNamedBufferSubData(p.volume->commands.get(), kSixVerticesCommand, sizeof sides, &sides);
            total += sides;
            if (p.z_fail) {
                gl().GetNamedBufferSubData(p.volume->commands.get(), kCapsCommand, sizeof caps, &caps);
                total += uint64_t(caps) * 2u;
            }
        }
        return total;
    }

    std::vector<hybrid::TileRect> cheapest_cover(const std::vector<uint32_t>& tiles,
                                                 const std::vector<InstancePlan>& plans, int tile) {
        const double vertices = double(volume_vertices(plans));
        std::vector<hybrid::TileRect> best;
        double best_cost = 0.0;
        for (size_t n : kRectChoices) {
            std::vector<hybrid::TileRect> rects =
                hybrid::cover_flagged_tiles(tiles, classifier_.tiles_x(), classifier_.tiles_y(), n);
            double area = 0.0;
            for (const hybrid::TileRect& r : rects) area += double(r.x1 - r.x0) * double(r.y1 - r.y0) * tile * tile;
            const double cost = double(rects.size()) * vertices * kVertexWeight + area;
            if (best.empty() || cost < best_cost) {
                best_cost = cost;
                best = std::move(rects);
            }
            if (best.empty()) break;  // nothing unsure
        }
        return best;
    }

    // Tile rectangles as window-space scissor boxes clipped to the viewport.
    static std::vector<std::array<GLint, 4>> to_scissors(const std::vector<hybrid::TileRect>& rects,
                                                         const antumbra_plugin_frame& frame, int tile) {
        std::vector<std::array<GLint, 4>> out;
        const GLint vx = frame.viewport[0], vy = frame.viewport[1], vw = frame.viewport[2], vh = frame.viewport[3];
        for (const hybrid::TileRect& r : rects) {
            const GLint x0 = r.x0 * tile, y0 = r.y0 * tile;
            const GLint x1 = std::min(vw, r.x1 * tile), y1 = std::min(vh, r.y1 * tile);
            if (x1 > x0 && y1 > y0) out.push_back({vx + x0, vy + y0, x1 - x0, y1 - y0});
        }
        return out;
    }

    hybrid::LightClassifier classifier_;

    // The path choice: per light, its chooser and the prepare-stage cost waiting for its
    // render's; the timer of this instance's calls, or the host's cost source.
    static constexpr uint32_t kRenderTag = 0, kPrepareTag = 1;
    static constexpr size_t kMaxLightsTracked = 4096;
    std::unordered_map<uint32_t, LightPaths> lights_;
    std::unordered_map<uint32_t, double> prepare_ms_;
    gl::DeferredTimer timer_;
    antumbra_hybrid_cost_fn cost_source_ = nullptr;
    void* cost_user_ = nullptr;
    bool in_render_ = false;
    antumbra_hybrid_path_info last_call_{};
    bool has_last_call_ = false;
};

const plugin::Description kDescription = {
    "hybrid",
    "Exact hard shadows: a shadow map decides where it can be trusted, shadow volumes count (scissored to "
    "unsure tiles, stencil-masked) where it cannot.",
    "1.0.0",
    ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_DIRECTIONAL) | ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_SPOT) |
        ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_POINT),
    ANTUMBRA_OUTPUT_VISIBILITY,
    ANTUMBRA_TECHNIQUE_EXACT | ANTUMBRA_TECHNIQUE_NEEDS_STENCIL,
    kParams,
};

}  // namespace

ANTUMBRA_PLUGIN(Hybrid, kDescription)
