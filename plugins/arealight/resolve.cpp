#include "resolve.hpp"
#include "unsure_region.hpp"

#include "shadow/area_light.hpp"
#include "shadow/bias.hpp"
#include "plugin/frame_math.hpp"
#include "shadow/glsl.hpp"

#include "gl/shader.hpp"

namespace antumbra::arealight {

namespace {

const char* const kGlslSphereEstimate = R"(
// A sphere's samples that do not face p stand in for its cap only where none does (few
// samples, or p close to the sphere): each one's segment to p enters the sphere at a point
// p sees, so its visibility is that point's. (lit, faced) are the facing samples', (stand_in_lit,
// stand_ins) the others'; a rect's or disc's samples behind it never count.
float sphere_estimate(vec4 s) {
    if (s.g > 0.0) return s.r / s.g;
    return s.a > 0.0 ? s.b / s.a : 0.0;
}

)";

// What both the resolve and its sort pass read of the light.
const char* const kGlslLightConditions = R"(
uniform int u_sphere;         // the denominator is the samples facing the pixel
uniform float u_range;        // 0 = unlimited
uniform vec4 u_light_ball;    // view space: the light's centre, and the radius holding it
uniform vec3 u_light_normal;  // view space, rect and disc: the side they emit to

// Every sample of the light meets its conditions at p (in front of a rect or disc, the whole
// light above p's horizon, all of it in range; with a little margin for float), so where no
// caster can come between, p sees all of it: 1 exactly, without a loop.
bool sees_whole_light(vec3 p, vec3 n) {
    vec3 v = u_light_ball.xyz - p;
    float L = length(v), R = u_light_ball.w, margin = 1e-5 * (L + R);
    if (u_sphere == 0 && !(dot(u_light_normal, -v) > margin)) return false;
    if (!(dot(n, v) > R + margin)) return false;
    return u_range <= 0.0 || L + R < u_range - margin;
}
)";

const char* const kResolveMain = R"(
layout(location = 0) out vec4 o_result;
uniform int u_first_layer;
uniform int u_layer_count;
uniform float u_total_samples;
uniform int u_has_maps;
uniform int u_accumulate;
uniform int u_coarse;         // adaptive: layers of the coarse estimate, 0 = off
uniform int u_whole_tiles;    // refine: every pixel of the listed tiles, not only the flagged


vec4 row(mat4 m, int r) { return vec4(m[0][r], m[1][r], m[2][r], m[3][r]); }

// Per sample, the reference's conditions (docs/accuracy.md): it emits towards p, it is
// above p's horizon, within range, and its map sees p unoccluded.
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
#if STAGE == 2
    // The classify pass's value stands. Volumes refine whole listed tiles (their counts
    // cover the tiles anyway): pixels beside a flagged one that the coarse samples
    // wrongly settled are then refined too.
    if (u_whole_tiles != 0 ? !in_listed_tile(px) : !is_unsure(px)) discard;
#elif STAGE == 1
    set_unsure(px, 0u);
#endif
    float depth = scene_depth(px);
    if (is_background(depth)) {
        // Accumulating, the normalize pass writes the background itself.
        if (u_accumulate != 0) discard;
        o_result = vec4(1.0, 0.0, 0.0, 1.0);
        return;
    }
    vec3 p = view_position(gl_FragCoord.xy, depth);
    vec3 n = geometric_normal(px, p);
    vec4 sums = vec4(0.0);  // (lit, faced, stand_in_lit, stand_ins)
    // Out of every caster's reach, p's samples count by their conditions alone.
    bool read_maps = u_has_maps != 0 && in_casters_reach(p);
    // The receiver offset's normal, only where maps are read (most pixels are out of reach).
    vec3 bias_normal = read_maps ? offset_normal_given(px, p, n) : vec3(0.0);
    if (!read_maps && u_accumulate == 0 && sees_whole_light(p, n)) {
        o_result = vec4(1.0, 0.0, 0.0, 1.0);
        return;
    }
    // Behind a rect or disc no sample counts: 0 whatever the rest says.
    if (u_sphere == 0 && u_accumulate == 0 && !(dot(u_light_normal, p - u_light_ball.xyz) > 0.0)) {
        o_result = vec4(0.0, 0.0, 0.0, 1.0);
        return;
    }
    int count = u_coarse > 0 ? u_coarse : u_layer_count;
    // Adaptive: where p's horizon plane cuts the light's ball, part of the light is below it
    // and which part the coarse samples see is chance (near a curved receiver's terminator
    // all 16 may fall on one side while a denser set straddles it). The horizon is known
    // exactly, so agreement there is not trusted: such a pixel is always refined.
    bool horizon_cuts_light = false;
    if (u_coarse > 0) {
        vec3 v = u_light_ball.xyz - p;
        horizon_cuts_light = abs(dot(n, v)) <= u_light_ball.w;
    }
    for (int k = 0; k < u_layer_count; ++k) {
        // Adaptive: past the coarse prefix, stop where it agreed.
        if (k == count) {
            bool stand_in = u_sphere != 0 && sums.g == 0.0;
            float lit = stand_in ? sums.b : sums.r;
            float seen = u_sphere != 0 ? (stand_in ? sums.a : sums.g) : float(count);
            if ((lit == 0.0 || lit == seen) && !horizon_cuts_light && !stand_in) {
                o_result = vec4(seen > 0.0 ? lit / seen : 0.0, 0.0, 0.0, 1.0);
                return;
            }
#if STAGE == 1
            // The refine pass overwrites this; the region's bounds fit its maps.
            flag_unsure(px, p, read_maps);
            o_result = vec4(seen > 0.0 ? lit / seen : 0.0, 0.0, 0.0, 1.0);
            return;
#endif
            count = u_layer_count;
        }
        int i = u_first_layer + k;
        vec3 d = p - u_map_layers[i].origin.xyz;
        bool faces = dot(u_map_layers[i].facing.xyz, d) > 0.0;
        if (!faces && u_sphere == 0) continue;
        if (faces) sums.g += 1.0; else sums.a += 1.0;
        if (!(dot(n, d) < 0.0)) continue;
        float dist = length(d);
        if (u_range > 0.0 && dist > u_range) continue;
        float lit = 1.0;
        if (read_maps) {
            // The texel size at p needs only the clip w: one row, not the whole matrix.
            vec4 w_only = vec4(0.0, 0.0, 0.0, dot(vec4(p, 1.0), row(u_map_layers[i].view_to_clip, 3)));
            vec3 q = offset_receiver(p, bias_normal, -d / dist, layer_texel_world(i, w_only));
            vec4 clip = layer_clip(i, q);
            if (clip.w > 0.0) {
                vec3 m = layer_map_position(i, clip);
                lit = layer_compare(k, m.xy, m.z);  // the array holds this range from slot 0
            }
        }
        if (faces) sums.r += lit; else sums.b += lit;
    }
    if (u_accumulate != 0) {
        o_result = sums;
        return;
    }
    float v = u_sphere != 0 ? sphere_estimate(sums) : sums.r / u_total_samples;
    o_result = vec4(v, 0.0, 0.0, 1.0);
}
)";

// The sort pass of a split resolve (plugin/screen_split.hpp), the whole stage without
// accumulation: the pixels kResolveMain decides before its sample loop get the
// same value here (the background, a whole light seen out of every caster's reach, the back
// of a rect or disc); the rest are marked for kResolveMain. On llvmpipe the loop costs its
// every layer's lookups at each pixel the pass covers, whatever the pixel takes.
const char* const kSortMain = R"(
layout(location = 0) out vec4 o_result;
uniform int u_has_maps;
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    float depth = scene_depth(px);
    bool full = false;
    float value = 1.0;
    if (!is_background(depth)) {
        vec3 p = view_position(gl_FragCoord.xy, depth);
        vec3 n = geometric_normal(px, p);
        bool read_maps = u_has_maps != 0 && in_casters_reach(p);
        if (read_maps || !sees_whole_light(p, n)) {
            value = 0.0;
            full = u_sphere != 0 || dot(u_light_normal, p - u_light_ball.xyz) > 0.0;
        }
    }
    o_result = vec4(value, 0.0, 0.0, 1.0);
    mark_full_shading(full);
}
)";

const char* const kNormalizeMain = R"(
layout(binding = 4) uniform sampler2D u_accumulated;
layout(location = 0) out vec4 o_visibility;
uniform float u_total_samples;
uniform float u_coarse_samples;  // adaptive: the samples an unflagged pixel summed
uniform int u_sphere;
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    if (is_background(scene_depth(px))) {
        o_visibility = vec4(1.0, 0.0, 0.0, 1.0);
        return;
    }
    vec4 s = texelFetch(u_accumulated, px, 0);
    float samples = u_total_samples;
#if ADAPTIVE
    if (!in_listed_tile(px)) samples = u_coarse_samples;  // as the refinement drew
#endif
    o_visibility = vec4(u_sphere != 0 ? sphere_estimate(s) : s.r / samples, 0.0, 0.0, 1.0);
}
)";

// Adaptive with volumes: the float target holds the coarse samples' sums (exact visibility
// each); where they are unanimous (and p's horizon does not cut the light, the same rule
// as the maps' classify stage) they stand, elsewhere the pixel is flagged for the rest.
const char* const kClassifySumsMain = R"(
layout(binding = 4) uniform sampler2D u_accumulated;
uniform float u_coarse_samples;
uniform int u_sphere;
uniform vec4 u_light_ball;  // view space: the light's centre, and the radius holding it
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    set_unsure(px, 0u);
    float depth = scene_depth(px);
    if (is_background(depth)) return;
    vec4 s = texelFetch(u_accumulated, px, 0);
    bool stand_in = u_sphere != 0 && s.g == 0.0;
    float lit = stand_in ? s.b : s.r;
    float seen = u_sphere != 0 ? (stand_in ? s.a : s.g) : u_coarse_samples;
    vec3 p = view_position(gl_FragCoord.xy, depth);
    vec3 n = geometric_normal(px, p);
    bool horizon_cuts_light = abs(dot(n, u_light_ball.xyz - p)) <= u_light_ball.w;
    if ((lit == 0.0 || lit == seen) && !horizon_cuts_light && !stand_in) return;
    flag_unsure(px, p, false);
}
)";

void set_light_ball(const GladGLContext& gl, GLuint program, const antumbra_call& call) {
    const shadow::AreaLight light = shadow::AreaLight::from(call.light->desc);
    const glm::dvec3 centre = glm::dvec3(plugin::to_dmat4(call.frame->view) * glm::dvec4(light.centre, 1.0));
    const GLint ball = gl.GetUniformLocation(program, "u_light_ball");
    gl.ProgramUniform4f(program, ball, float(centre.x), float(centre.y), float(centre.z), float(light.extent() * 1.0001));
}

}  // namespace

void Resolve::draw_fullscreen(const GladGLContext& gl) {
    if (!empty_vao_) empty_vao_ = gl::make_vertex_array(gl);
    gl.BindVertexArray(empty_vao_.get());
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
}

bool Resolve::draw(const GladGLContext& gl, const antumbra_call& call, const shadow::MapSettings& settings,
                   const ResolveRange& range, const shadow::CasterReach& reach, const std::vector<bool>& may_cast,
                   std::string& error, UnsureRegionBuffer* unsure) {
    using plugin::set_uniform;
    const int stage = int(range.stage);
    const bool adaptive = range.stage != ResolveRange::Stage::whole;
    const std::string shared = std::string(plugin::kGlslScreenFrame) + shadow::kGlslReceiverOffset +
                               shadow::kGlslLookupArray + shadow::kGlslCasterReach + kGlslSphereEstimate +
                               (adaptive ? kGlslUnsureRegion : "") + kGlslLightConditions;
    const std::string defines =
        "#define STAGE " + std::to_string(stage) + "\n" + (adaptive ? unsure_region_defines() : std::string());
    gl::Program& built = resolve_[stage];
    if (!built) {
        // The refinement draws the flagged tiles only (unsure_region.hpp), the rest the screen.
        const std::string vertex = range.stage == ResolveRange::Stage::refine
                                       ? std::string(kGlslUnsureRegion) + kGlslUnsureTileVertex
                                       : std::string(gl::kFullscreenVertexShader);
        built = gl::build_program(gl, {{GL_VERTEX_SHADER, vertex}, {GL_FRAGMENT_SHADER, shared + kResolveMain}},
                                  defines, error);
        if (!built) return false;
    }
    // The whole resolve without accumulation is split (plugin/screen_split.hpp): the pixels
    // decided before the sample loop never run it. Adaptive's classify is not: its sort
    // pass would clear the pixel flags and need a storage barrier before the classify
    // draw, and measured slower (docs/screen_pass.md).
    const bool split = !range.accumulate && range.stage == ResolveRange::Stage::whole &&
                       plugin::param(call, shadow::kParamScreenSplit);
    if (split && !sort_) {
        sort_ = gl::build_program(gl,
                                         {{GL_VERTEX_SHADER, gl::kFullscreenVertexShader},
                                          {GL_FRAGMENT_SHADER, shared + plugin::kGlslScreenSplit + kSortMain}},
                                         defines, error);
        if (!sort_) return false;
    }
    const shadow::ReceiverOffset offset = shadow::receiver_offset(settings.bias);
    const glm::dmat4 view = plugin::to_dmat4(call.frame->view);
    auto set_uniforms = [&](GLuint program) {
        frame_.bind(gl, program, *call.frame);
        set_uniform(gl, program, "u_offset_towards_light", offset.towards_light);
        set_uniform(gl, program, "u_offset_along_normal", offset.along_normal);
        set_uniform(gl, program, "u_map_resolution", double(settings.resolution));
        set_uniform(gl, program, "u_first_layer", range.first_layer);
        set_uniform(gl, program, "u_layer_count", range.layer_count);
        set_uniform(gl, program, "u_total_samples", double(range.total_samples));
        set_uniform(gl, program, "u_sphere", call.light->desc.type == ANTUMBRA_LIGHT_AREA_SPHERE ? 1 : 0);
        set_uniform(gl, program, "u_has_maps", range.has_maps ? 1 : 0);
        set_uniform(gl, program, "u_accumulate", range.accumulate ? 1 : 0);
        set_uniform(gl, program, "u_range", call.light->desc.range);
        set_uniform(gl, program, "u_coarse",
                    range.accumulate || range.stage == ResolveRange::Stage::refine ? 0 : range.coarse);
        if (range.stage != ResolveRange::Stage::whole) set_unsure_uniforms(gl, program, call.frame->viewport);
        if (range.stage == ResolveRange::Stage::refine)
            set_uniform(gl, program, "u_whole_tiles", range.whole_tiles ? 1 : 0);
        set_light_ball(gl, program, call);
        set_uniform(gl, program, "u_light_normal", glm::dmat3(view) * shadow::AreaLight::from(call.light->desc).normal);
        if (range.has_maps) shadow::set_caster_reach(gl, program, *call.scene, may_cast, reach, view);
    };
    const GLuint program = built.get();
    set_uniforms(program);
    draws_ = 1;
    if (range.stage == ResolveRange::Stage::refine) {
        gl.UseProgram(program);
        unsure->draw_flagged_tiles(gl);
        return true;
    }
    const bool sorted = split && split_.begin_sort(gl, *call.frame);
    if (sorted) {
        set_uniforms(sort_.get());
        gl.UseProgram(sort_.get());
        draw_fullscreen(gl);
        split_.begin_full(gl);
        draws_ = 2;
    }
    gl.UseProgram(program);
    draw_fullscreen(gl);
    if (sorted) split_.end(gl);
    return true;
}

void Resolve::use_reading_sums(const GladGLContext& gl, GLuint program, const antumbra_call& call,
                               GLuint accumulated) {
    gl.UseProgram(program);
    frame_.bind(gl, program, *call.frame);
    gl.BindTextureUnit(4, accumulated);
    gl.BindSampler(4, 0);
    plugin::set_uniform(gl, program, "u_sphere", call.light->desc.type == ANTUMBRA_LIGHT_AREA_SPHERE ? 1 : 0);
}

bool Resolve::normalize(const GladGLContext& gl, const antumbra_call& call, GLuint accumulated, int total_samples,
                        std::string& error, int coarse_samples) {
    using plugin::set_uniform;
    const bool adaptive = coarse_samples > 0;
    gl::Program& built = normalize_[adaptive ? 1 : 0];
    if (!built) {
        const std::string fragment = std::string(plugin::kGlslScreenFrame) + kGlslSphereEstimate +
                                     (adaptive ? kGlslUnsureRegion : "") + kNormalizeMain;
        built = gl::build_program(gl, {{GL_VERTEX_SHADER, gl::kFullscreenVertexShader}, {GL_FRAGMENT_SHADER, fragment}},
                                  std::string("#define ADAPTIVE ") + (adaptive ? "1\n" : "0\n") +
                                      (adaptive ? unsure_region_defines() : std::string()),
                                  error);
        if (!built) return false;
    }
    const GLuint program = built.get();
    use_reading_sums(gl, program, call, accumulated);
    set_uniform(gl, program, "u_total_samples", double(total_samples));
    if (adaptive) {
        set_uniform(gl, program, "u_coarse_samples", double(coarse_samples));
        set_unsure_uniforms(gl, program, call.frame->viewport);
    }
    draw_fullscreen(gl);
    return true;
}

bool Resolve::classify_sums(const GladGLContext& gl, const antumbra_call& call, GLuint accumulated,
                            int coarse_samples, std::string& error) {
    using plugin::set_uniform;
    if (!classify_sums_) {
        const std::string fragment = std::string(plugin::kGlslScreenFrame) + kGlslUnsureRegion + kClassifySumsMain;
        classify_sums_ = gl::build_program(
            gl, {{GL_VERTEX_SHADER, gl::kFullscreenVertexShader}, {GL_FRAGMENT_SHADER, fragment}},
            unsure_region_defines(), error);
        if (!classify_sums_) return false;
    }
    const GLuint program = classify_sums_.get();
    use_reading_sums(gl, program, call, accumulated);
    set_uniform(gl, program, "u_coarse_samples", double(coarse_samples));
    set_light_ball(gl, program, call);
    set_unsure_uniforms(gl, program, call.frame->viewport);
    draw_fullscreen(gl);
    return true;
}

}  // namespace antumbra::arealight
