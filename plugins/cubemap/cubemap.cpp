// `cubemap`: omnidirectional shadow maps for point lights.
//
// prepare fits near and far to the light's range and the scene and fills the six faces of
// a cube map of distance to the light (cube_shadow_map.hpp: three fill methods with the
// same result), unless light, casters and settings are unchanged (stats->cached = 1).
// render prepares if needed and runs the screen pass (cube_resolve.hpp). Bias modes and
// filters are lib/shadow's, shared with the shadowmap plugin.
#include "cube_resolve.hpp"
#include "cube_shadow_map.hpp"

#include "shadow/params.hpp"

#include "plugin/negotiation.hpp"
#include "plugin/technique_base.hpp"

#include <vector>

namespace {

using namespace antumbra;

constexpr uint32_t kParamFillMethod = shadow::kFirstPluginParamId;

struct MapKey {
    uint64_t scene_uid = 0, geometry_generation = 0;
    uint32_t light_id = 0;
    uint64_t light_generation = 0;
    int resolution = 0;
    shadow::DepthFormat format = shadow::DepthFormat::depth32f;
    shadow::BiasMode bias_mode = shadow::BiasMode::constant;
    double slope_factor = 0.0;
    cubemap::FillMethod method = cubemap::FillMethod::six_passes;
    double near_plane = 0.0, far_plane = 0.0;

    bool operator==(const MapKey& o) const {
        return scene_uid == o.scene_uid && geometry_generation == o.geometry_generation && light_id == o.light_id &&
               light_generation == o.light_generation && resolution == o.resolution && format == o.format &&
               bias_mode == o.bias_mode && slope_factor == o.slope_factor && method == o.method &&
               near_plane == o.near_plane && far_plane == o.far_plane;
    }
};

class CubeMapTechnique final : public plugin::Technique {
public:
    using Technique::Technique;

protected:
    antumbra_status prepare(const antumbra_call& call) override { return update_map(call); }

    antumbra_status render(const antumbra_call& call) override {
        if (antumbra_status st = update_map(call)) return st;
        if (antumbra_status st = bind_output(*call.frame, false)) return st;
        profiler().begin_pass("resolve");
        std::string error;
        const bool ok = resolve_.draw(gl(), call, shadow::read_settings(call.params), light_,
                                      has_map_ ? &map_ : nullptr, error);
        profiler().count_draw(1);
        profiler().end_pass();
        if (!ok) return fail(ANTUMBRA_ERROR_GL, error);
        return ANTUMBRA_OK;
    }

    uint64_t gpu_memory() const override { return map_.memory_bytes(); }

private:
    antumbra_status update_map(const antumbra_call& call) {
        const shadow::MapSettings settings = shadow::read_settings(call.params);
        const auto method = cubemap::FillMethod(int(call.params[shadow::kCommonParamCount]));
        const antumbra_light_data& light = *call.light;
        const shadow::ShadowScene scene = shadow::shadow_scene_from(*call.scene);
        const glm::dvec3 position(light.desc.position[0], light.desc.position[1], light.desc.position[2]);
        light_.position = position;
        // The map stores distance, so the near plane only clips: it may come as close to the
        // light as float clip coordinates allow.
        light_.range = shadow::fit_point(scene, position, light.desc.range, 1e-6);
        has_map_ = !(light.desc.flags & ANTUMBRA_LIGHT_NO_SHADOWS) && !scene.casters.empty() && !light_.range.empty;
        if (!has_map_) return ANTUMBRA_OK;

        MapKey key;
        key.scene_uid = call.scene->uid;
        key.geometry_generation = call.scene->geometry_generation;
        key.light_id = light.id;
        key.light_generation = light.generation;
        key.resolution = settings.resolution;
        key.format = settings.format;
        key.bias_mode = settings.bias.mode;
        key.slope_factor = settings.bias.slope_factor;
        key.method = method;
        key.near_plane = light_.range.near_plane;
        key.far_plane = light_.range.far_plane;
        if (map_.allocated() && key_valid_ && key == key_) {
            if (call.stats) call.stats->cached = 1;
            return ANTUMBRA_OK;
        }
        key_valid_ = false;
        std::string error;
        if (!map_.ensure(gl(), settings.resolution, settings.format, error)) return fail(ANTUMBRA_ERROR_GL, error);
        map_.render(gl(), *call.scene, light_, settings.bias, method, profiler());
        key_ = key;
        key_valid_ = true;
        return ANTUMBRA_OK;
    }

    cubemap::CubeShadowMap map_;
    cubemap::CubeResolve resolve_;
    cubemap::CubeLight light_;
    bool has_map_ = false;
    MapKey key_;
    bool key_valid_ = false;
};

const double kResolutionSweep[] = {256, 512, 1024, 2048};
const char* const kFillLabels[] = {"six_passes", "geometry_fanout", "geometry_invocations"};
const double kFillSweep[] = {0, 1, 2};

const std::vector<antumbra_param_info>& params() {
    static const std::vector<antumbra_param_info> p = [] {
        shadow::ParamDefaults d;
        d.resolution = 1024;
        d.resolution_sweep = kResolutionSweep;
        d.resolution_sweep_count = uint32_t(std::size(kResolutionSweep));
        std::vector<antumbra_param_info> v = shadow::common_params(d);
        v.push_back(plugin::param_enum(
            kParamFillMethod, "fill_method",
            "How the six faces are drawn: six passes with per-face culling, one pass with a fan-out geometry "
            "shader, or one pass with geometry-shader invocations. All give the same image.",
            kFillLabels, 3, 0, ANTUMBRA_PARAM_SWEEP, kFillSweep, 3));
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
            params().data(),
            uint32_t(params().size())};
}

}  // namespace

ANTUMBRA_PLUGIN(CubeMapTechnique, description())
