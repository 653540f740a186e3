// `shadowmap`: 2D shadow maps for directional and spot lights (Williams 1978).
//
// Two passes (lib/shadow/map_technique.hpp). The map pass fits the light's frustum
// (directional: to what the camera sees of the receivers and the casters that can shadow
// it; spot: the cone), and draws the casters' depth into the map unless the light, the
// casters, the map settings and the fitted matrix are all as they were (then it issues
// nothing and reports stats->cached = 1). The resolve is the screen pass
// (resolve_pass.hpp). Everything a cube-map, hybrid or area-light technique would share
// lives in lib/shadow.
#include "resolve_pass.hpp"

#include "shadow/caster_cull.hpp"
#include "shadow/caster_reach.hpp"
#include "plugin/frame_math.hpp"
#include "shadow/glsl.hpp"
#include "shadow/layered_maps.hpp"
#include "shadow/light_fit.hpp"
#include "shadow/map_export.hpp"
#include "shadow/map_inputs.hpp"
#include "shadow/params.hpp"
#include "shadow/shadow_map_2d.hpp"

#include "shadow/map_technique.hpp"

#include "plugin/negotiation.hpp"

#include <cstring>
#include <vector>

namespace {

using namespace antumbra;

// The map is reused while its inputs and the fitted frustum are as they were.
struct MapKey {
    shadow::MapInputs inputs;
    glm::dmat4 view_proj{0.0};
    uint64_t casters = 0;  // shadow::casters_in_reach
    uint64_t drawn = 0;    // which casters may shadow a receiver (caster_cull), as bits
    shadow::LightSpace fitted;  // what view_proj came from (not compared: view_proj says it)
    bool operator==(const MapKey& o) const {
        return inputs == o.inputs && casters == o.casters && drawn == o.drawn &&
               std::memcmp(&view_proj, &o.view_proj, sizeof view_proj) == 0;
    }
};

using ShadowMapTechniqueBase = shadow::MapTechniqueOf<shadow::ShadowMap2D, shadow::LightSpace, MapKey>;

class ShadowMapTechnique final : public ShadowMapTechniqueBase {
public:
    explicit ShadowMapTechnique(const antumbra_host& host)
        : MapTechniqueOf(host, shadowmap::kResolveSurface, shadowmap::kResolveLightUniforms) {}

protected:
    std::optional<MapKey> fit(const shadow::MapFitInputs& in) override {
        exported_ = false;  // until this call's map is known good
        const antumbra_call& call = in.call;
        // A directional light keeps the frustum its cached map was drawn with while that
        // still covers what the camera sees (fit_directional's hysteresis).
        const MapKey* cached = cached_key(call.light->id);
        light_ = shadow::fit_map_light(call, in.scene, shadow::map_layout(in.settings),
                                       shadow::depth_format_info(in.settings.format).min_near_ratio,
                                       cached ? &cached->fitted : nullptr);
        if (light_.empty) return std::nullopt;
        // Keyed on the casters in this light's reach, not the whole scene's generation: an
        // instance that moves elsewhere keeps the map.
        shadow::MapInputs inputs = shadow::MapInputs::of(call, in.settings);
        inputs.geometry_generation = 0;
        // A spot's map leaves out the casters that cannot shadow any receiver from the
        // light's position (a ground under everything: most of the map's texels). Which
        // those are is in the key: a receiver that moves behind one brings it back.
        may_cast_.clear();
        if (call.light->desc.type == ANTUMBRA_LIGHT_SPOT && plugin::param(call, shadow::kParamCasterCulling)) {
            const antumbra_plugin_light_desc& d = call.light->desc;
            shadow::Box at;
            at.add(glm::dvec3(d.position[0], d.position[1], d.position[2]));
            may_cast_ = shadow::casters_that_may_shadow(in.scene, at);
        }
        return MapKey{inputs, light_.view_proj, shadow::casters_in_reach(*call.scene, *call.light, light_),
                      shadow::flags_signature(may_cast_), light_};
    }

    void set_resolve_uniforms(GLuint program, const antumbra_call& call, const shadow::MapSettings&) override {
        shadowmap::set_resolve_uniforms(gl(), program, call, light_, has_map_ ? current_map() : nullptr);
    }
    void set_batch_uniforms(GLuint program, const antumbra_call& call, const shadow::MapSettings&, int index) override {
        shadowmap::set_resolve_uniforms(gl(), program, call, light_, has_map_ ? current_map() : nullptr, index);
    }

    // The resolve returns 0 outside the light's cone and range (resolve_pass.cpp).
    bool resolve_within_reach() const override { return true; }
    bool resolve_split_by_reach() const override { return true; }

    void draw_map(const antumbra_call& call, const shadow::MapSettings& settings) override {
        map().render(gl(), *call.scene, light_, settings.bias, profiler(), may_cast_.empty() ? nullptr : &may_cast_);
    }

    // In a batch every map to be re-made is queued, then all are drawn by one layered
    // caster pass per projection (layered_maps.hpp), each bit for bit what draw_map draws.
    bool queue_map_draw(const antumbra_call&, const shadow::MapSettings&) override {
        queued_.push_back({&map(), light_, may_cast_});
        return true;
    }
    antumbra_status draw_queued_maps(const antumbra_call& call, const shadow::MapSettings& settings,
                                     std::string& error) override {
        std::vector<shadow::LayeredMapDraw> draws;
        draws.reserve(queued_.size());
        for (const Queued& q : queued_) draws.push_back({q.map, &q.light, q.may_cast.empty() ? nullptr : &q.may_cast});
        const int passes = shadow::render_layered(gl(), *call.scene, draws, settings.bias, profiler(), error);
        queued_.clear();
        return passes < 0 ? ANTUMBRA_ERROR_GL : ANTUMBRA_OK;
    }
    void clear_queued_maps() override { queued_.clear(); }

    void map_ready(const antumbra_call& call, const shadow::MapSettings& settings) override {
        export_ = has_map_ ? shadow::export_2d(&map(), light_, settings, call) : antumbra_shadow_map_export_info{};
        exported_ = true;
    }

    const void* extension(const char* id) override {
        static const antumbra_ext_shadow_map_export kExport = {&ShadowMapTechnique::get_export};
        if (std::strcmp(id, ANTUMBRA_EXT_SHADOW_MAP_EXPORT) == 0) return &kExport;
        return ShadowMapTechniqueBase::extension(id);  // the per-light cache
    }

private:
    static antumbra_status get_export(void* instance, antumbra_shadow_map_export_info* out) {
        const auto* self = static_cast<const ShadowMapTechnique*>(static_cast<plugin::Technique*>(instance));
        if (!self || !out) return ANTUMBRA_ERROR_INVALID_ARGUMENT;
        if (!self->exported_) return ANTUMBRA_ERROR_INVALID_STATE;
        // The budget evicted the map after the call: its texture is gone.
        if (self->export_.has_map && !self->current_map()) return ANTUMBRA_ERROR_INVALID_STATE;
        *out = self->export_;
        return ANTUMBRA_OK;
    }
    antumbra_shadow_map_export_info export_{};
    bool exported_ = false;
    std::vector<bool> may_cast_;  // of this call's light, per scene instance; empty: all
    struct Queued {
        shadow::ShadowMap2D* map;
        shadow::LightSpace light;
        std::vector<bool> may_cast;
    };
    std::vector<Queued> queued_;  // a batch's maps to draw in one layered pass
};

const double kResolutionSweep[] = {256, 512, 1024, 2048, 4096, 8192};

const std::vector<antumbra_param_info>& params() {
    static const std::vector<antumbra_param_info> p = [] {
        shadow::ParamDefaults d;
        d.resolution = 2048;
        d.resolution_sweep = kResolutionSweep;
        std::vector<antumbra_param_info> v = shadow::common_params(d);
        v.push_back(shadow::reach_bound_param());
        v.push_back(shadow::screen_split_param());
        v.push_back(shadow::caster_culling_param());
        v.push_back(shadow::tile_culling_param());
        return v;
    }();
    return p;
}

plugin::Description description() {
    return {"shadowmap",
            "2D shadow maps for directional (fitted to the view) and spot lights, with bias modes and fast PCF.",
            "1.0.0",
            ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_DIRECTIONAL) | ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_SPOT),
            ANTUMBRA_OUTPUT_VISIBILITY,
            ANTUMBRA_TECHNIQUE_USES_NORMALS | ANTUMBRA_TECHNIQUE_FRACTIONAL,
            params()};
}

}  // namespace

ANTUMBRA_PLUGIN(ShadowMapTechnique, description())
