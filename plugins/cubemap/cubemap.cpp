// `cubemap`: omnidirectional shadow maps for point lights.
//
// Two passes (lib/shadow/map_technique.hpp). The map pass fits near and far to the light's
// range and the scene and fills the six faces of a cube map of distance to the light
// (lib/shadow/shadow_map_cube.hpp: three fill methods with the same result), unless light,
// casters and settings are unchanged (stats->cached = 1). The resolve is the screen pass
// (cube_resolve.hpp). Bias modes and filters are lib/shadow's, shared with shadowmap.
#include "cube_resolve.hpp"

#include "shadow/caster_cull.hpp"
#include "shadow/cube_batch_maps.hpp"
#include "shadow/cube_face_culling.hpp"
#include "shadow/glsl.hpp"
#include "shadow/map_inputs.hpp"
#include "shadow/params.hpp"
#include "shadow/shadow_map_cube.hpp"

#include "shadow/map_technique.hpp"

#include "plugin/negotiation.hpp"

#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace {

using namespace antumbra;

constexpr plugin::Param<shadow::CubeFillMethod> kParamFillMethod{shadow::kFirstPluginParamId};
constexpr plugin::Param<bool> kParamFaceCulling{shadow::kFirstPluginParamId + 1};

// The map is reused while its inputs, the fill method and near/far are as they were and it
// holds every face this call needs.
struct MapKey {
    shadow::MapInputs inputs;
    shadow::CubeFillMethod method = shadow::CubeFillMethod::six_passes;
    double near_plane = 0.0, far_plane = 0.0;
    shadow::CubeFaceMask faces = shadow::kAllCubeFaces;  // drawn; the others cleared
    uint64_t drawn = 0;  // which casters may shadow a receiver (caster_cull), as bits
    bool same_texels_drawn(const MapKey& o) const {
        return inputs == o.inputs && method == o.method && near_plane == o.near_plane && far_plane == o.far_plane &&
               drawn == o.drawn;
    }
    bool operator==(const MapKey& o) const { return same_texels_drawn(o) && faces == o.faces; }
};

class CubeMapTechnique final : public shadow::MapTechniqueOf<shadow::CubeShadowMap, shadow::CubeLight, MapKey> {
public:
    explicit CubeMapTechnique(const antumbra_host& host)
        : MapTechniqueOf(host, cubemap::kCubeResolveSurface, cubemap::kCubeResolveLightUniforms) {}

protected:
    std::optional<MapKey> fit(const shadow::MapFitInputs& in) override {
        light_ = shadow::fit_cube_light(*in.call.light, in.scene);
        if (light_.range.empty) return std::nullopt;
        faces_ = plugin::param(in.call, kParamFaceCulling)
                     ? shadow::cube_faces_needed(in.call, in.scene, light_, in.settings)
                     : shadow::kAllCubeFaces;
        // Casters that cannot shadow any receiver from the light (a ground under everything)
        // are left out; which ones is in the key (the parameter may change between calls).
        may_cast_.clear();
        if (plugin::param(in.call, shadow::kParamCasterCulling)) {
            shadow::Box at;
            at.add(light_.position);
            may_cast_ = shadow::casters_that_may_shadow(in.scene, at);
        }
        band_ = horizon_plane(in.call, in.settings);
        return MapKey{shadow::MapInputs::of(in.call, in.settings), plugin::param(in.call, kParamFillMethod),
                      light_.range.near_plane, light_.range.far_plane, faces_, shadow::flags_signature(may_cast_)};
    }

    // Faces drawn for the same texels stay valid: a camera needing only those reuses the map,
    // one needing another face redraws the union (so a camera moving round a static light
    // redraws it at most a few times, never back and forth).
    MapKey key_given_cached(const MapKey& cached, const MapKey& wanted) override {
        MapKey key = wanted;
        if (cached.same_texels_drawn(wanted) && (wanted.faces & ~cached.faces) == 0) key.faces = cached.faces;
        else if (cached.same_texels_drawn(wanted)) key.faces |= cached.faces;
        faces_ = key.faces;
        return key;
    }

    void draw_map(const antumbra_call& call, const shadow::MapSettings& settings) override {
        map().render(gl(), *call.scene, light_, settings.bias, plugin::param(call, kParamFillMethod), profiler(),
                     faces_, may_cast_.empty() ? nullptr : &may_cast_, band_ ? &*band_ : nullptr);
    }

    void set_resolve_uniforms(GLuint program, const antumbra_call& call,
                              const shadow::MapSettings& settings) override {
        cubemap::set_cube_resolve_uniforms(gl(), program, call, settings, light_, has_map_ ? current_map() : nullptr);
    }
    // The resolve returns 0 outside the light's range (cube_resolve.cpp).
    bool resolve_within_reach() const override { return true; }
    bool resolve_split_by_reach() const override { return true; }

    void set_batch_uniforms(GLuint program, const antumbra_call& call, const shadow::MapSettings& settings,
                            int index) override {
        cubemap::set_cube_resolve_uniforms(gl(), program, call, settings, light_, has_map_ ? current_map() : nullptr,
                                           index);
    }

    // The cube map names its own passes: one per face, or one for the geometry-shader fill.
    const char* map_pass_name() const override { return nullptr; }

    // A batch resolves its point lights by one per-pixel light list (map_technique.hpp)
    // when their cube maps are cubes of one cube-map array: a batch's maps to be re-made
    // are queued, the batch's maps gathered into one array when they are not in one yet
    // (the cached ones copied, the queued ones not), then each queued map is drawn into its
    // cube by its own render (the same texels as a single render's: the fill is the same).
    bool queue_map_draw(const antumbra_call& call, const shadow::MapSettings&) override {
        queued_.push_back({&map(), light_, faces_, may_cast_, band_, plugin::param(call, kParamFillMethod)});
        return true;
    }
    antumbra_status draw_queued_maps(const antumbra_call& call, const shadow::MapSettings& settings,
                                     std::string&) override {
        for (const Queued& q : queued_)
            q.map->render(gl(), *call.scene, q.light, settings.bias, q.method, profiler(), q.faces,
                          q.may_cast.empty() ? nullptr : &q.may_cast, q.band ? &*q.band : nullptr);
        queued_.clear();
        return ANTUMBRA_OK;
    }
    void clear_queued_maps() override { queued_.clear(); }
    bool wants_maps_gathered(const std::vector<const shadow::CubeShadowMap*>& maps) const override {
        return shadow::cube_maps_need_gathering(maps);
    }
    antumbra_status gather_maps_in_array(const std::vector<shadow::CubeShadowMap*>& maps,
                                         const std::vector<bool>& queued, std::string& error) override {
        bool gathered = false;
        std::string why;
        if (!shadow::gather_cube_maps(gl(), maps, queued, profiler(), gathered, why, error)) return ANTUMBRA_ERROR_GL;
        // Without the array the batch is still right: each light over its own rectangle.
        if (!gathered) log(ANTUMBRA_LOG_WARNING, "render_lights: " + why + " (each point light resolved alone)");
        return ANTUMBRA_OK;
    }

    // A batch's program has no horizon band (glsl.cpp): a light whose map has one is
    // resolved by its single render's program, so its mask is the same as alone.
    bool resolve_alone(const shadow::CubeShadowMap& map) const override { return map.has_band(); }
    // The resolve reads the band only in the program built for it: every other light runs
    // the cube lookup's code alone (a CPU driver runs both sides of a per-pixel `if`).
    const char* resolve_variant() const override {
        const shadow::CubeShadowMap* map = has_map_ ? current_map() : nullptr;
        return map && map->has_band() ? shadow::kGlslHorizonBandVariant : "";
    }

private:
    // The receiving plane this call's light hangs just above (horizon_band.hpp), found again
    // only when the light, the scene's geometry or the resolution changed.
    std::optional<shadow::HorizonPlane> horizon_plane(const antumbra_call& call, const shadow::MapSettings& settings) {
        const shadow::MapInputs inputs = shadow::MapInputs::of(call, settings);
        auto it = planes_.find(call.light->id);
        if (it != planes_.end() && it->second.first == inputs) return it->second.second;
        if (planes_.size() > kMaxRememberedPlanes) planes_.clear();
        const std::optional<shadow::HorizonPlane> plane =
            shadow::nearest_grazing_plane(*call.scene, light_.position, call.light->desc.range, settings.resolution);
        planes_[call.light->id] = {inputs, plane};
        return plane;
    }
    static constexpr size_t kMaxRememberedPlanes = 256;
    std::optional<shadow::HorizonPlane> band_;  // of this call's light
    std::map<uint32_t, std::pair<shadow::MapInputs, std::optional<shadow::HorizonPlane>>> planes_;  // by light id

    shadow::CubeFaceMask faces_ = shadow::kAllCubeFaces;  // to draw in this call
    std::vector<bool> may_cast_;  // of this call's light, per scene instance; empty: all
    struct Queued {
        shadow::CubeShadowMap* map;
        shadow::CubeLight light;
        shadow::CubeFaceMask faces;
        std::vector<bool> may_cast;
        std::optional<shadow::HorizonPlane> band;
        shadow::CubeFillMethod method;
    };
    std::vector<Queued> queued_;  // a batch's maps to draw once its maps are gathered
};

const double kResolutionSweep[] = {256, 512, 1024, 2048};
const char* const kFillLabels[] = {"six_passes", "geometry_fanout", "geometry_invocations"};
const double kFillSweep[] = {0, 1, 2};

const std::vector<antumbra_param_info>& params() {
    static const std::vector<antumbra_param_info> p = [] {
        shadow::ParamDefaults d;
        d.resolution = 1024;
        d.max_resolution = 8192;  // six faces: 8192 is already 1.5 GB in 32 bits
        d.resolution_sweep = kResolutionSweep;
        std::vector<antumbra_param_info> v = shadow::common_params(d);
        v.push_back(plugin::param_enum(
            kParamFillMethod, "fill_method",
            "How the six faces are drawn: six passes with per-face culling, one pass with a fan-out geometry "
            "shader, or one pass with geometry-shader invocations. All give the same image.",
            kFillLabels, 0, ANTUMBRA_PARAM_SWEEP, kFillSweep));
        v.push_back(plugin::param_bool(
            kParamFaceCulling, "face_culling",
            "Draw only the faces that hold both a caster and a receiver the camera sees (the others are "
            "cleared to no occluder). The mask is the same as with all six faces.",
            true));
        v.push_back(shadow::reach_bound_param());
        v.push_back(shadow::screen_split_param());
        v.push_back(shadow::caster_culling_param());
        v.push_back(shadow::tile_culling_param());
        return v;
    }();
    return p;
}

plugin::Description description() {
    return {"cubemap",
            "Omnidirectional shadow maps for point lights: a cube map of light distance, three ways to fill it.",
            "1.0.0",
            ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_POINT),
            ANTUMBRA_OUTPUT_VISIBILITY,
            ANTUMBRA_TECHNIQUE_USES_NORMALS | ANTUMBRA_TECHNIQUE_FRACTIONAL,
            params()};
}

}  // namespace

ANTUMBRA_PLUGIN(CubeMapTechnique, description())
