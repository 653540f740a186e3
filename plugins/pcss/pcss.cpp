// `pcss`: percentage-closer soft shadows (Fernando 2005) of rect, disc and sphere lights
// from one shadow map seen from the light's centre: what engines ship instead of many
// maps. Approximate by construction (one viewpoint: no light seen around a caster, a
// mean blocker distance per pixel); docs/arealight.md shows how far from the reference
// it is beside `arealight`, and at what cost.
//
// The map is one layer of a lib/shadow ShadowMapArray (the same storage, frustum fit and
// lookups as arealight's samples), read both by comparison and as stored depth.
#include "pcss_resolve.hpp"

#include "shadow/area_light.hpp"
#include "shadow/area_technique.hpp"
#include "shadow/bias.hpp"
#include "shadow/caster_cull.hpp"
#include "shadow/array_lookup.hpp"
#include "plugin/frame_math.hpp"
#include "shadow/map_inputs.hpp"
#include "shadow/params.hpp"
#include "shadow/shadow_map_array.hpp"

#include "plugin/negotiation.hpp"
#include "plugin/technique_base.hpp"

#include <algorithm>
#include <cstring>
#include <optional>

namespace {

using namespace antumbra;

constexpr plugin::Param<int> kParamBlockerSamples{shadow::kFirstPluginParamId};
constexpr plugin::Param<int> kParamFilterSamples{shadow::kFirstPluginParamId + 1};
constexpr plugin::Param<double> kParamMaxFilter{shadow::kFirstPluginParamId + 2};

struct MapKey {
    shadow::MapInputs inputs;
    glm::dmat4 view_proj{0.0};
    bool operator==(const MapKey& o) const {
        return inputs == o.inputs && std::memcmp(&view_proj, &o.view_proj, sizeof view_proj) == 0;
    }
};

class PcssTechnique final : public plugin::Technique {
public:
    using Technique::Technique;

protected:
    antumbra_status prepare(const antumbra_call& call) override { return update_map(call); }

    antumbra_status render(const antumbra_call& call) override {
        if (antumbra_status st = update_map(call)) return st;
        if (antumbra_status st = bind_output(*call.frame, false)) return st;
        pcss::PcssSettings pcss;
        pcss.blocker_samples = plugin::param(call, kParamBlockerSamples);
        pcss.filter_samples = plugin::param(call, kParamFilterSamples);
        pcss.max_filter_texels = plugin::param(call, kParamMaxFilter);
        layers_.upload(gl(), {layer_}, plugin::to_dmat4(call.frame->view));
        layers_.bind(gl());
        if (has_map_) map_.bind_for_lookup(gl(), shadow::kUnitShadowArray, shadow::kUnitShadowArrayDepth);
        profiler().begin_pass("resolve");
        std::string error;
        // The map looks from the centre: its texel grows 2 tan_half / resolution per unit
        // distance, times the receiver offset in texels.
        shadow::CasterReach reach;
        const shadow::AreaLight light = shadow::AreaLight::from(call.light->desc);
        const shadow::ReceiverOffset offset = shadow::receiver_offset(settings_.bias);
        reach.light_centre = light.centre;
        reach.light_radius = light.extent();
        reach.offset_per_distance =
            (offset.towards_light + offset.along_normal) * 2.0 * layer_.light.tan_half / settings_.resolution;
        const bool ok = resolve_.draw(gl(), call, settings_, pcss, has_map_, reach, may_cast_, error);
        for (int i = 0; i < resolve_.draws(); ++i) profiler().count_draw(1);
        profiler().end_pass();
        if (!ok) return fail(ANTUMBRA_ERROR_GL, error);
        return ANTUMBRA_OK;
    }

    uint64_t gpu_memory() const override { return map_.memory_bytes() + layers_.gpu_bytes() + resolve_.gpu_bytes(); }

private:
    antumbra_status update_map(const antumbra_call& call) {
        settings_ = shadow::read_map_settings(call);
        const shadow::ShadowScene scene = shadow::shadow_scene_from(*call.scene);
        const shadow::AreaLight light = shadow::AreaLight::from(call.light->desc);
        // A sphere's centre sees all around; a rect's or disc's the side it emits to.
        const glm::dvec3 facing = light.type == ANTUMBRA_LIGHT_AREA_SPHERE ? glm::dvec3(0.0) : light.normal;
        layer_.origin = light.centre;
        layer_.facing = facing;
        layer_.light = shadow::fit_hemisphere(scene, light.centre, facing, light.range, shadow::map_layout(settings_),
                                              shadow::depth_format_info(settings_.format).min_near_ratio);
        // Casters that shadow no receiver from any point of the light stay out of the map (and
        // out of the blocker search).
        may_cast_ = shadow::casters_that_may_shadow(scene, light.bounds());
        has_map_ = shadow::needs_map(*call.light, scene) && !layer_.light.empty &&
                   std::find(may_cast_.begin(), may_cast_.end(), true) != may_cast_.end();
        if (!has_map_) return ANTUMBRA_OK;
        const MapKey key{shadow::MapInputs::of(call, settings_), layer_.light.view_proj};
        if (map_.allocated() && key_ && *key_ == key) {
            if (call.stats) call.stats->cached = 1;
            return ANTUMBRA_OK;
        }
        key_.reset();
        std::string error;
        if (!map_.ensure(gl(), settings_.resolution, 1, settings_.format, error)) return fail(ANTUMBRA_ERROR_GL, error);
        profiler().begin_pass("shadow_map");
        map_.render(gl(), *call.scene, {layer_.light}, settings_.bias, profiler(), &may_cast_);
        profiler().end_pass();
        key_ = key;
        return ANTUMBRA_OK;
    }

    shadow::MapSettings settings_;
    shadow::MapLayerInfo layer_;
    bool has_map_ = false;
    std::vector<bool> may_cast_;  // per scene instance (caster_cull.hpp)
    shadow::ShadowMapArray map_;
    shadow::MapLayerBuffer layers_;
    pcss::Resolve resolve_;
    std::optional<MapKey> key_;
};

const double kResolutionSweep[] = {512, 1024, 2048};
const double kFilterSweep[] = {8, 16, 32, 64};

const std::vector<antumbra_param_info>& params() {
    static const std::vector<antumbra_param_info> p = [] {
        shadow::ParamDefaults d;
        d.resolution = 1024;
        d.resolution_sweep = kResolutionSweep;
        std::vector<antumbra_param_info> all = shadow::area_map_params(d);
        all.push_back(shadow::screen_split_param());
        using namespace antumbra::plugin;
        const pcss::PcssSettings def;
        all.push_back(param_int(kParamBlockerSamples, "blocker_samples",
                                "Depth reads of the blocker search (a Poisson disc over the region through which "
                                "the receiver sees the light).",
                                4, 64, def.blocker_samples));
        all.push_back(param_int(kParamFilterSamples, "filter_samples",
                                "Depth comparisons of the penumbra filter (a rotated Poisson disc).", 4, 64,
                                def.filter_samples, ANTUMBRA_PARAM_SWEEP, kFilterSweep));
        all.push_back(param_float(kParamMaxFilter, "max_filter_texels",
                                  "Widest search and filter radius, in texels (bounds the cost of wide penumbrae).",
                                  1.0, 256.0, def.max_filter_texels));
        return all;
    }();
    return p;
}

plugin::Description description() {
    return shadow::area_light_description(
        "pcss",
        "Percentage-closer soft shadows of rect, disc and sphere lights: one map from the light's centre, blocker "
        "search, penumbra estimate, variable-width PCF. Approximate.",
        "1.0.0", params());
}

}  // namespace

ANTUMBRA_PLUGIN(PcssTechnique, description())
