// `shadowmap`: 2D shadow maps for directional and spot lights (Williams 1978).
//
// prepare fits the light's frustum (directional: to what the camera sees of the receivers
// and the casters that can shadow it; spot: the cone), and draws the casters' depth into
// the map unless the light, the casters, the map settings and the fitted matrix are all
// as they were (then it issues nothing and reports stats->cached = 1). render prepares if
// needed and runs the screen pass (resolve_pass.hpp). Everything a cube-map, hybrid or
// area-light technique would share lives in lib/shadow.
#include "resolve_pass.hpp"

#include "shadow/frame_math.hpp"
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
    bool operator==(const MapKey& o) const {
        return inputs == o.inputs && std::memcmp(&view_proj, &o.view_proj, sizeof view_proj) == 0;
    }
};

using ShadowMapTechniqueBase =
    shadow::MapTechniqueOf<shadow::ShadowMap2D, shadowmap::ResolvePass, shadow::LightSpace, MapKey>;

class ShadowMapTechnique final : public ShadowMapTechniqueBase {
public:
    using ShadowMapTechniqueBase::ShadowMapTechniqueBase;

protected:
    antumbra_status update_map(const antumbra_call& call) override {
        const shadow::MapSettings settings = shadow::read_settings(call);
        const antumbra_plugin_light& light = *call.light;
        const shadow::ShadowScene scene = shadow::shadow_scene_from(*call.scene);
        light_ = fit(call, settings, scene);
        // Nothing to draw: the light casts no shadow, nothing casts, or no receiver is lit.
        has_map_ = shadow::needs_map(light, scene) && !light_.empty;
        if (!has_map_) return ANTUMBRA_OK;

        const MapKey key{shadow::MapInputs::of(call, settings), light_.view_proj};
        return draw_unless_cached(key, call, settings, [&] {
            profiler().begin_pass("shadow_map");
            map_.render(gl(), *call.scene, light_, settings.bias, profiler());
            profiler().end_pass();
        });
    }

private:
    shadow::LightSpace fit(const antumbra_call& call, const shadow::MapSettings& settings,
                           const shadow::ShadowScene& scene) const {
        const antumbra_plugin_light_desc& d = call.light->desc;
        const shadow::DepthFormatInfo& format = shadow::depth_format_info(settings.format);
        const shadow::MapLayout layout = shadow::map_layout(settings);
        const glm::dvec3 direction(d.direction[0], d.direction[1], d.direction[2]);
        if (d.type == ANTUMBRA_LIGHT_DIRECTIONAL) {
            shadow::CameraFrustum camera;
            camera.view = shadow::to_dmat4(call.frame->view);
            camera.projection = shadow::to_dmat4(call.frame->projection);
            camera.zero_to_one = call.frame->depth_range == ANTUMBRA_DEPTH_ZERO_TO_ONE;
            return shadow::fit_directional(scene, direction, camera, layout);
        }
        const glm::dvec3 position(d.position[0], d.position[1], d.position[2]);
        return shadow::fit_spot(scene, position, direction, d.spot_angle, d.range, layout, format.min_near_ratio);
    }
};

const double kResolutionSweep[] = {256, 512, 1024, 2048, 4096, 8192};

const std::vector<antumbra_param_info>& params() {
    static const std::vector<antumbra_param_info> p = [] {
        shadow::ParamDefaults d;
        d.resolution = 2048;
        d.resolution_sweep = kResolutionSweep;
        return shadow::common_params(d);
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
