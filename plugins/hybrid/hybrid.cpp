// `hybrid`: exact hard shadows at shadow-map cost where the map can be trusted. A 2D
// shadow map (and an edge map of the silhouettes' light-space footprint) sorts every pixel
// into lit, shadowed and unsure; shadow volumes (lib/volumes) are rasterized only over the
// screen tiles holding unsure pixels, scissored, and count only where the stencil marks a
// pixel unsure. The output equals the volumes'. docs/hybrid.md gives the argument for why
// the unsure set covers every pixel the map can get wrong, and the measured cost.
#include "light_classifier.hpp"
#include "unsure_region.hpp"

#include "volumes/volume_technique.hpp"

#include "plugin/negotiation.hpp"
#include "plugin/technique_base.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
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

const char* const kCountingLabels[] = {"z_pass", "z_fail", "automatic"};
const char* const kOutputLabels[] = {"visibility", "unsure_mask"};
const double kResolutionSweep[] = {512, 1024, 2048, 4096};
const double kTileSweep[] = {8, 16, 32, 64};
const double kMarginSweep[] = {1.0, 2.0};
const double kCountingSweep[] = {kZPass, kZFail, kAutomatic};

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
        if (classifier_.has_map() || mask_output) {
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
            // No map (a point light: no cube map here yet): every surface pixel is unsure, so
            // classifying would only confirm it. The volumes count over the whole viewport,
            // unmarked, as the volumes plugin does.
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
        volumes_.prepare(gl(), profiler(), call, kSilhouette, issued);
        if (!classifier_.update(gl(), profiler(), call, classifier_settings(call), volumes_.silhouettes(), issued,
                                error))
            return fail(ANTUMBRA_ERROR_GL, "hybrid: " + error);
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
