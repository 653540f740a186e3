// `hybrid`: exact hard shadows at shadow-map cost where the map can be trusted. A shadow
// map (2D, or a point light's cube) and an edge map of the silhouettes' light-space
// footprint sort every pixel into lit, shadowed and unsure; shadow volumes (lib/volumes)
// are rasterized only over the screen tiles holding unsure pixels, scissored, and count
// only where the stencil marks a pixel unsure. The output equals the volumes'. docs/hybrid.md gives the argument for why
// the unsure set covers every pixel the map can get wrong, and the measured cost.
#include "light_classifier.hpp"
#include "path_selector.hpp"
#include "unsure_region.hpp"

#include "volumes/volume_renderer.hpp"

#include "plugin/negotiation.hpp"
#include "plugin/passes.hpp"
#include "plugin/technique_base.hpp"

#include <antumbra/ext/hybrid_path.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <string>
#include <functional>
#include <vector>

namespace {

using namespace antumbra;
using namespace antumbra::volumes;

enum Output { kVisibility = 0, kUnsureMask = 1 };
// Stable parameter ids (the get/set keys), with the type each is read as.
constexpr plugin::Param<int> kResolutionId{1};
constexpr plugin::Param<int> kTileSizeId{2};
constexpr plugin::Param<double> kMarginId{3};
constexpr plugin::Param<Counting> kCountingId{4};
constexpr plugin::Param<Output> kOutputId{5};
constexpr plugin::Param<int> kClassifyId{6};  // a hybrid::ClassifyMode

const char* const kCountingLabels[] = {"z_pass", "z_fail", "automatic"};
const char* const kOutputLabels[] = {"visibility", "unsure_mask"};
const char* const kClassifyLabels[] = {"auto", "always_classify", "never_classify"};
const double kResolutionSweep[] = {512, 1024, 2048, 4096};
const double kTileSweep[] = {8, 16, 32, 64};
const double kMarginSweep[] = {1.0, 2.0};
const double kCountingSweep[] = {kZPass, kZFail, kAutomatic};
// never_classify is the volumes plugin's own path: the sweep compares auto with the forced
// classification, and the volumes plugin stands for the rest.
const double kClassifySweep[] = {double(hybrid::ClassifyMode::automatic), double(hybrid::ClassifyMode::always)};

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
                       kOutputLabels, kVisibility, ANTUMBRA_PARAM_DEBUG_VIEW),
    plugin::param_enum(kClassifyId, "classify",
                       "Whether a light's pixels are classified by the map: auto (per light, by the measured cost "
                       "of each path: plain volumes where the map and the classification cost more than the fill "
                       "they save, re-measured now and then), always_classify, or never_classify (plain volumes "
                       "over the viewport, no map). Exact either way; the choice is reported by the extension "
                       "antumbra.hybrid_path/1",
                       kClassifyLabels, double(hybrid::ClassifyMode::automatic), ANTUMBRA_PARAM_SWEEP, kClassifySweep),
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

class Hybrid final : public plugin::PassTechnique {
public:
    using PassTechnique::PassTechnique;

protected:
    // The passes of docs/hybrid.md, in order. Each call starts with `path` (what this call
    // runs, and its timer) and ends with `path_end` (what it ran, for the chooser and the
    // report); between them the map, the light's reach, the classification, the mark, the
    // count and the resolve, each skipped when an earlier one left nothing for it.
    std::vector<plugin::Pass> assemble() override {
        using plugin::Pass;
        using plugin::PassStage;
        using plugin::PassProfiling;
        std::vector<Pass> passes;
        auto add = [&](std::string name, plugin::Resources reads, plugin::Resources writes, PassStage stage,
                       PassProfiling profiling, std::function<plugin::PassPlan(plugin::PassContext&)> plan,
                       std::function<antumbra_status(plugin::PassContext&)> run) {
            Pass p = plugin::make_pass(std::move(name), reads, writes, std::move(run));
            p.stage = stage;
            p.profiling = profiling;
            p.plan = std::move(plan);
            passes.push_back(std::move(p));
        };
        const auto both = PassStage::prepare_and_render, render = PassStage::render_only;
        const auto own = PassProfiling::own_passes, one = PassProfiling::one_pass;
        using plugin::kHostDepth;
        using plugin::kHostStencil;
        using plugin::kOutput;
        using plugin::kPluginTarget;
        using plugin::kShadowMap;
        using plugin::kVolumeGeometry;
        add("path", 0, 0, both, own, {}, [this](plugin::PassContext& c) { return begin_call(c); });
        add("update", 0, kShadowMap | kVolumeGeometry, both, own, {},
            [this](plugin::PassContext& c) { return update(c); });
        add("light", kHostDepth, kOutput, render, own, [this](plugin::PassContext& c) { return check_stencil(c); },
            [this](plugin::PassContext& c) { return light(c); });
        // The classification reads the host's depth attachment too (its depth test), so it
        // runs with the host's depth-stencil bound.
        add("classify", kHostDepth | kHostStencil | kShadowMap | kVolumeGeometry, kOutput | kPluginTarget, render,
            own, [this](plugin::PassContext& c) { return plan_classify(c); },
            [this](plugin::PassContext& c) { return classify(c); });
        add("mark", kPluginTarget, kHostStencil, render, one, running(),
            [this](plugin::PassContext& c) { return mark(c); });
        add("volumes", kVolumeGeometry | kHostStencil, kHostStencil, render, one, running(),
            [this](plugin::PassContext& c) { return count(c); });
        add("volume_fill", kVolumeGeometry, 0, render, own, running(), [this](plugin::PassContext& c) {
            volumes_.fill_probe_pass(gl(), profiler(), c.call, call_.plans, call_.depth, call_.scissors);
            return ANTUMBRA_OK;
        });
        add("resolve", kHostStencil, kOutput, render, one, running(), [this](plugin::PassContext& c) {
            for (const auto& r : call_.scissors) {
                gl().ScissorIndexed(0, r[0], r[1], r[2], r[3]);
                volumes_.resolve(gl(), profiler(), call_.depth, call_.stencil.count);
            }
            (void)c;
            return ANTUMBRA_OK;
        });
        add("path_end", 0, 0, both, own, {}, [this](plugin::PassContext& c) {
            paths_.end_call(gl(), c.call, mode(c.call), c.rendering, call_.decision, call_.info);
            return ANTUMBRA_OK;
        });
        return passes;
    }

    uint64_t gpu_memory() const override { return volumes_.gpu_bytes() + classifier_.gpu_bytes(); }

    // antumbra.hybrid_path/1
    const void* extension(const char* id) override {
        static const antumbra_ext_hybrid_path kExtension = {&Hybrid::ext_last_call, &Hybrid::ext_set_cost_source};
        if (std::strcmp(id, ANTUMBRA_EXT_HYBRID_PATH) == 0) return &kExtension;
        return nullptr;
    }

private:
    // What the passes of one call hand on to each other.
    struct CallState {
        hybrid::PathChooser::Decision decision{hybrid::Path::classify, hybrid::Reason::forced};
        antumbra_hybrid_path_info info{};  // what the call ran (path NONE until a path runs)
        StencilSplit stencil;
        DepthConvention depth;
        bool mask_output = false;
        bool done = false;  // nothing left to draw (no shadow, no unsure tile, the mask written)
        bool marked = false;
        std::vector<InstancePlan> plans;
        std::vector<std::array<GLint, 4>> scissors;
    };

    static std::function<plugin::PassPlan(plugin::PassContext&)> running_of(const CallState& state) {
        return [&state](plugin::PassContext&) { return plugin::PassPlan{ANTUMBRA_OK, !state.done}; };
    }
    std::function<plugin::PassPlan(plugin::PassContext&)> running() const { return running_of(call_); }

    // The unsure mask is a classification: forced, and never timed.
    static hybrid::ClassifyMode mode(const antumbra_call& call) {
        if (plugin::param(call, kOutputId) == kUnsureMask) return hybrid::ClassifyMode::always;
        return hybrid::ClassifyMode(plugin::param(call, kClassifyId));
    }
    bool classifying() const { return call_.mask_output || call_.decision.path == hybrid::Path::classify; }

    antumbra_status begin_call(plugin::PassContext& c) {
        const antumbra_call& call = c.call;
        call_ = CallState{};
        call_.mask_output = plugin::param(call, kOutputId) == kUnsureMask;
        call_.decision = paths_.planned(call, mode(call));
        call_.stencil = split_stencil(call.frame->stencil_mask);
        call_.depth = depth_convention(*call.frame);
        paths_.begin_call(gl(), call, mode(call), c.rendering);
        return ANTUMBRA_OK;
    }

    antumbra_status update(plugin::PassContext& c) {
        const antumbra_call& call = c.call;
        std::string error;
        if (!volumes_.ensure_resources(gl(), error)) return fail(ANTUMBRA_ERROR_GL, "hybrid: " + error);
        if (!classifier_.ensure_programs(gl(), error)) return fail(ANTUMBRA_ERROR_GL, "hybrid: " + error);
        if (call.light->desc.flags & ANTUMBRA_LIGHT_NO_SHADOWS) return ANTUMBRA_OK;
        bool issued = false;
        volumes_.prepare(gl(), profiler(), call, kSilhouette, issued);
        // The map is what plain volumes save: not drawn when this call will not classify.
        if (classifying() && !classifier_.update(gl(), profiler(), call, classifier_settings(call),
                                                 volumes_.silhouettes(), issued, error))
            return fail(ANTUMBRA_ERROR_GL, "hybrid: " + error);
        if (!c.rendering && !issued && call.stats) call.stats->cached = 1;
        return ANTUMBRA_OK;
    }

    plugin::PassPlan check_stencil(plugin::PassContext& c) {
        const antumbra_plugin_frame& frame = *c.call.frame;
        if (call_.stencil.count) return {};
        return {fail(ANTUMBRA_ERROR_MISSING_TARGET,
                     "hybrid: frame->stencil_mask 0x" + hex(frame.stencil_mask) +
                         " does not grant bit 0: the hybrid counts shadow volumes in the granted run of stencil "
                         "bits from bit 0 (1 bit at least, counts modulo 2; 8 bits give counts modulo 128 "
                         "and a bit that confines counting to the unsure pixels)"),
                false};
    }

    antumbra_status light(plugin::PassContext& c) {
        const antumbra_call& call = c.call;
        std::string error;
        if (!volumes_.light_reach_pass(gl(), profiler(), *call.frame, call.light->desc, error))
            return fail(ANTUMBRA_ERROR_MISSING_TARGET, "hybrid: " + error);
        if (!(call.light->desc.flags & ANTUMBRA_LIGHT_NO_SHADOWS))
            call_.plans = volumes_.plan(gl(), call, call_.depth, kSilhouette, plugin::param(call, kCountingId));
        if (call_.plans.empty()) {
            // No shadow anywhere: the light pass's visibility stands, and the mask is empty.
            call_.done = true;
            if (call_.mask_output) {
                const GLfloat none[4] = {0.0f, 0.0f, 0.0f, 0.0f};
                gl().ClearBufferfv(GL_COLOR, 0, none);
            }
        }
        return ANTUMBRA_OK;
    }

    // Classify when this call does and there is a map; otherwise plain volumes over the
    // whole viewport, unmarked, as the volumes plugin counts: chosen (the classification
    // would cost more than it saves), or there is no map (no caster in the light's view),
    // where every surface pixel is unsure and classifying would only confirm it.
    plugin::PassPlan plan_classify(plugin::PassContext& c) {
        if (call_.done) return {ANTUMBRA_OK, false};
        const antumbra_plugin_frame& frame = *c.call.frame;
        if (classifying() && (classifier_.has_map() || call_.mask_output)) {
            call_.info.path = ANTUMBRA_HYBRID_PATH_CLASSIFY;
            call_.info.reason = uint32_t(call_.decision.reason);
            call_.marked = call_.stencil.unsure != 0;
            return {};
        }
        call_.info.path = ANTUMBRA_HYBRID_PATH_VOLUMES;
        call_.info.reason = classifying() ? uint32_t(ANTUMBRA_HYBRID_REASON_NO_MAP) : uint32_t(call_.decision.reason);
        call_.scissors.push_back({frame.viewport[0], frame.viewport[1], frame.viewport[2], frame.viewport[3]});
        call_.marked = false;
        return {ANTUMBRA_OK, false};
    }

    antumbra_status classify(plugin::PassContext& c) {
        const antumbra_call& call = c.call;
        const hybrid::ClassifierSettings settings = classifier_settings(call);
        const std::vector<uint32_t>& tiles = classifier_.classify(gl(), profiler(), call, settings, call_.depth);
        if (call_.mask_output) {
            gl().Disable(GL_STENCIL_TEST);
            classifier_.draw_unsure(gl(), *call.frame, true);
            call_.done = true;
            return ANTUMBRA_OK;
        }
        const std::vector<hybrid::TileRect> rects = cheapest_cover(tiles, call_.plans, settings.tile_size);
        call_.scissors = to_scissors(rects, *call.frame, settings.tile_size);
        call_.done = call_.scissors.empty();  // nothing unsure: the map decided every pixel
        return ANTUMBRA_OK;
    }

    // Zero the counts and mark the unsure pixels, inside the rectangles only.
    antumbra_status mark(plugin::PassContext& c) {
        const StencilSplit& stencil = call_.stencil;
        gl().ColorMaski(0, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        gl().Enable(GL_STENCIL_TEST);
        gl().StencilFunc(GL_ALWAYS, int(stencil.unsure), stencil.unsure);
        gl().StencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
        const GLint zero = 0;
        for (const auto& r : call_.scissors) {
            gl().ScissorIndexed(0, r[0], r[1], r[2], r[3]);
            gl().StencilMask(stencil.unsure | stencil.count);
            gl().ClearBufferiv(GL_STENCIL, 0, &zero);
            profiler().count_draw();
            if (!call_.marked) continue;
            gl().StencilMask(stencil.unsure);
            classifier_.draw_unsure(gl(), *c.call.frame, false);
            profiler().count_draw(1);
        }
        return ANTUMBRA_OK;
    }

    antumbra_status count(plugin::PassContext& c) {
        const StencilSplit& stencil = call_.stencil;
        volumes_.begin_volumes(gl(), call_.depth);
        gl().StencilMask(stencil.count);
        if (call_.marked)
            gl().StencilFunc(GL_EQUAL, int(stencil.unsure), stencil.unsure);  // count only where unsure
        else
            gl().StencilFunc(GL_ALWAYS, 0, stencil.count);
        for (const auto& r : call_.scissors) {
            gl().ScissorIndexed(0, r[0], r[1], r[2], r[3]);
            volumes_.draw(gl(), profiler(), c.call, call_.plans, call_.depth, false);
        }
        return ANTUMBRA_OK;
    }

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

    static Hybrid* self(void* instance) { return static_cast<Hybrid*>(static_cast<plugin::Technique*>(instance)); }
    static antumbra_status ext_last_call(void* instance, antumbra_hybrid_path_info* out) {
        if (!instance) return ANTUMBRA_ERROR_INVALID_ARGUMENT;
        return self(instance)->paths_.last_call(out);
    }
    static antumbra_status ext_set_cost_source(void* instance, antumbra_hybrid_cost_fn cost, void* user) {
        if (!instance) return ANTUMBRA_ERROR_INVALID_ARGUMENT;
        self(instance)->paths_.set_cost_source(cost, user);
        return ANTUMBRA_OK;
    }

    VolumeRenderer volumes_;
    hybrid::LightClassifier classifier_;
    hybrid::PathSelector paths_;
    CallState call_;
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
