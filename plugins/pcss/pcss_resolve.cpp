#include "pcss_resolve.hpp"

#include "shadow/array_lookup.hpp"
#include "shadow/bias.hpp"
#include "shadow/caster_spheres.hpp"
#include "shadow/filter.hpp"
#include "plugin/frame_math.hpp"
#include "shadow/glsl.hpp"

#include "gl/shader.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <cmath>

namespace antumbra::pcss {

namespace {

const char* const kPcssMain = R"(
layout(location = 0) out vec4 o_visibility;
uniform vec2 u_blocker_disc[BLOCKER_SAMPLES];
uniform vec2 u_filter_disc[FILTER_SAMPLES];
uniform int u_has_map;
uniform int u_one_sided;         // rect, disc: nothing behind the emitting plane is lit
uniform vec3 u_light_centre;     // view space
uniform vec3 u_light_normal;     // view space (rect, disc)
uniform float u_light_radius;    // world radius the penumbra is scaled by
uniform float u_range;
uniform float u_max_filter_texels;

// kMaxReceiverSlope comes from kGlslReceiverOffset.
vec3 g_receiver;                 // texel position and depth of the receiver
vec2 g_gradient;                 // d depth / d texel of its plane

// The receiver's plane in the map (as kGlslLookup2D's receiver_depth_gradient).
vec2 depth_gradient(vec3 p, vec3 n, vec3 to_light, float texel_world) {
    vec3 t1 = normalize(cross(n, abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0)));
    vec3 t2 = cross(n, t1);
    vec3 s0 = layer_map_position(0, layer_clip(0, p));
    vec3 d1 = layer_map_position(0, layer_clip(0, p + t1 * texel_world)) - s0;
    vec3 d2 = layer_map_position(0, layer_clip(0, p + t2 * texel_world)) - s0;
    float det = d1.x * d2.y - d1.y * d2.x;
    if (abs(det) < 1e-12) return vec2(0.0);
    vec2 g = vec2(d1.z * d2.y - d2.z * d1.y, d1.x * d2.z - d2.x * d1.z) / det;
    float per_texel = abs(layer_map_position(0, layer_clip(0, p + to_light * texel_world)).z - s0.z);
    float len = length(g), limit = kMaxReceiverSlope * per_texel;
    return len > limit ? g * (limit / len) : g;
}

// The receiver's depth at a tap: its plane where that comes nearer the light, else its own.
float tap_reference(vec2 texel) {
    float delta = dot(g_gradient, texel - g_receiver.xy);
    bool reversed = u_map_layers[0].depth.z > 0.0;
    return g_receiver.z + ((reversed ? delta : -delta) > 0.0 ? delta : 0.0);
}

// What the pixel's visibility is before any map read: false with `value` set where that
// decides it (the background, the back of the light, beyond its range, out of every
// caster's reach), true where the blocker search must run. Shared by the resolve and its
// sort pass (plugin/screen_split.hpp), so both decide alike.
bool needs_search(ivec2 px, out float value, out vec3 p, out vec3 n, out vec3 d, out float dist) {
    float depth = scene_depth(px);
    value = 1.0;
    p = vec3(0.0); n = vec3(0.0); d = vec3(0.0); dist = 0.0;
    if (is_background(depth)) return false;
    p = view_position(gl_FragCoord.xy, depth);
    n = geometric_normal(px, p);
    d = p - u_light_centre;
    dist = length(d);
    value = 0.0;
    if (u_one_sided != 0 && !(dot(u_light_normal, d) > 0.0)) return false;
    if (!(dot(n, d) < 0.0)) return false;
    if (u_range > 0.0 && dist > u_range) return false;
    // Out of every drawn caster's reach nothing can block: no search (it finds none, or
    // only the map's own acne).
    value = 1.0;
    return u_has_map != 0 && in_casters_reach(p);
}

float visibility() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    float value, dist;
    vec3 p, n, d;
    if (!needs_search(px, value, p, n, d, dist)) return value;
    vec3 to_light = -d / dist;
    vec4 c = layer_clip(0, p);
    float texel = layer_texel_world(0, c);
    vec3 q = offset_receiver(p, offset_normal(px, p), to_light, texel);
    vec4 clip = layer_clip(0, q);
    if (!(clip.w > 0.0)) return 1.0;
    g_receiver = layer_map_position(0, clip);
    g_gradient = depth_gradient(q, n, to_light, texel);
    float d_r = clip.w;                              // distance along the map's axis
    float texel_angle = u_map_layers[0].origin.w;    // texel size per unit distance
    float near_plane = u_map_layers[0].depth.x;
    bool reversed = u_map_layers[0].depth.z > 0.0;

    float a = 6.28318531 * viewport_pixel_noise(gl_FragCoord.xy);
    mat2 rot = mat2(cos(a), sin(a), -sin(a), cos(a));
    // 1. Blockers: the map region through which p sees the light, as far as the near plane.
    float search = min(u_light_radius * (d_r - near_plane) / (near_plane * d_r * texel_angle), u_max_filter_texels);
    float blocker_sum = 0.0, blockers = 0.0;
    for (int i = 0; i < BLOCKER_SAMPLES; ++i) {
        vec2 t = g_receiver.xy + rot * u_blocker_disc[i] * search;
        float stored = layer_stored_depth(0, t);
        bool nearer = reversed ? stored > tap_reference(t) : stored < tap_reference(t);
        if (nearer) {
            blocker_sum += layer_distance(0, stored);
            blockers += 1.0;
        }
    }
    if (blockers == 0.0) return 1.0;
    float d_b = max(blocker_sum / blockers, near_plane);
    // 2. Penumbra: the light seen through the blocker plane, in texels at the receiver.
    float radius = clamp(u_light_radius * (d_r - d_b) / (d_b * d_r * texel_angle), 0.5, u_max_filter_texels);
    // 3. Percentage-closer filtering over it.
    float sum = 0.0;
    for (int i = 0; i < FILTER_SAMPLES; ++i) {
        vec2 t = g_receiver.xy + rot * u_filter_disc[i] * radius;
        sum += layer_compare(0, t, tap_reference(t));
    }
    return sum / float(FILTER_SAMPLES);
}

#ifdef PCSS_SORT
void main() {
    float value, dist;
    vec3 p, n, d;
    bool full = needs_search(ivec2(gl_FragCoord.xy), value, p, n, d, dist);
    o_visibility = vec4(value, 0.0, 0.0, 1.0);
    mark_full_shading(full);
}
#else
void main() { o_visibility = vec4(clamp(visibility(), 0.0, 1.0), 0.0, 0.0, 1.0); }
#endif
)";


}  // namespace

bool Resolve::draw(const GladGLContext& gl, const antumbra_call& call, const shadow::MapSettings& map,
                   const PcssSettings& pcss, bool has_map, const shadow::CasterReach& reach,
                   const std::vector<bool>& may_cast, std::string& error) {
    using plugin::set_uniform;
    if (!program_ || program_samples_[0] != pcss.blocker_samples || program_samples_[1] != pcss.filter_samples) {
        const std::string defines = "#define BLOCKER_SAMPLES " + std::to_string(pcss.blocker_samples) +
                                    "\n#define FILTER_SAMPLES " + std::to_string(pcss.filter_samples) + "\n";
        const std::string fragment = std::string(plugin::kGlslScreenFrame) + shadow::kGlslReceiverOffset +
                                     shadow::kGlslLookupArray + shadow::kGlslCasterReach + kPcssMain;
        program_ = gl::build_program(
            gl, {{GL_VERTEX_SHADER, gl::kFullscreenVertexShader}, {GL_FRAGMENT_SHADER, fragment}}, defines, error);
        // The sort pass of the split (plugin/screen_split.hpp): only it writes depth.
        sort_ = gl::build_program(gl,
                                  {{GL_VERTEX_SHADER, gl::kFullscreenVertexShader},
                                   {GL_FRAGMENT_SHADER, std::string(plugin::kGlslScreenSplit) + fragment}},
                                  defines + "#define PCSS_SORT 1\n", error);
        if (!program_ || !sort_) {
            program_ = {};
            sort_ = {};
            return false;
        }
        const GLuint p = program_.get();
        const std::vector<glm::vec2> blocker = shadow::poisson_disc(pcss.blocker_samples);
        const std::vector<glm::vec2> filter = shadow::poisson_disc(pcss.filter_samples);
        gl.ProgramUniform2fv(p, gl.GetUniformLocation(p, "u_blocker_disc"), GLsizei(blocker.size()),
                             glm::value_ptr(blocker[0]));
        gl.ProgramUniform2fv(p, gl.GetUniformLocation(p, "u_filter_disc"), GLsizei(filter.size()),
                             glm::value_ptr(filter[0]));
        program_samples_[0] = pcss.blocker_samples;
        program_samples_[1] = pcss.filter_samples;
    }
    const antumbra_plugin_light_desc& desc = call.light->desc;
    const shadow::AreaLight light = shadow::AreaLight::from(desc);
    const glm::dmat4 view = plugin::to_dmat4(call.frame->view);
    const shadow::ReceiverOffset offset = shadow::receiver_offset(map.bias);
    // One scalar size: the radius of the disc of the same area for a rect.
    const double radius = desc.type == ANTUMBRA_LIGHT_AREA_RECT ? std::sqrt(light.width * light.height / 3.14159265358979)
                                                                : light.radius;
    auto set_uniforms = [&](GLuint program) {
        frame_.bind(gl, program, *call.frame);
        set_uniform(gl, program, "u_offset_towards_light", offset.towards_light);
        set_uniform(gl, program, "u_offset_along_normal", offset.along_normal);
        set_uniform(gl, program, "u_map_resolution", double(map.resolution));
        set_uniform(gl, program, "u_has_map", has_map ? 1 : 0);
        set_uniform(gl, program, "u_one_sided", desc.type == ANTUMBRA_LIGHT_AREA_SPHERE ? 0 : 1);
        set_uniform(gl, program, "u_light_centre", glm::dvec3(view * glm::dvec4(light.centre, 1.0)));
        set_uniform(gl, program, "u_light_normal", glm::dmat3(view) * light.normal);
        set_uniform(gl, program, "u_light_radius", radius);
        set_uniform(gl, program, "u_range", desc.range);
        set_uniform(gl, program, "u_max_filter_texels", pcss.max_filter_texels);
        if (has_map) shadow::set_caster_reach(gl, program, *call.scene, may_cast, reach, view);
    };
    if (!empty_vao_) empty_vao_ = gl::make_vertex_array(gl);
    gl.BindVertexArray(empty_vao_.get());
    // Without a map nothing is searched: one pass.
    const bool sorted = has_map && plugin::param(call, shadow::kParamScreenSplit) && split_.begin_sort(gl, *call.frame);
    draws_ = 1;
    if (sorted) {
        set_uniforms(sort_.get());
        gl.UseProgram(sort_.get());
        gl.DrawArrays(GL_TRIANGLES, 0, 3);
        split_.begin_full(gl);
        draws_ = 2;
    }
    set_uniforms(program_.get());
    gl.UseProgram(program_.get());
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    if (sorted) split_.end(gl);
    return true;
}

}  // namespace antumbra::pcss
