#include "shadow/glsl.hpp"

namespace antumbra::shadow {

const char* const kGlslVisibilityMain = R"(
layout(location = 0) out vec4 o_visibility;
LIGHT_UNIFORM int u_has_map;
// The technique's: visibility of the surface the host drew at `px`, of window depth `depth`.
float surface_visibility(ivec2 px, float depth);
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    float depth = scene_depth(px);
    o_visibility = vec4(is_background(depth) ? 1.0 : surface_visibility(px, depth), 0.0, 0.0, 1.0);
}
)";

const char* const kGlslVisibilitySortMain = R"(
layout(location = 0) out vec4 o_visibility;
LIGHT_UNIFORM int u_has_map;
// The technique's: false only where surface_visibility() surely returns 0.
bool surface_in_reach(ivec2 px, float depth);
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    float depth = scene_depth(px);
    bool background = is_background(depth);
    o_visibility = vec4(background ? 1.0 : 0.0, 0.0, 0.0, 1.0);
    mark_full_shading(!background && surface_in_reach(px, depth));
}
)";

const char* const kGlslReceiverOffset = R"(
// Uniforms that belong to one light: plain uniforms, or (in a batch) globals that main
// loads from per-light arrays before each light (batch_resolve.hpp).
#ifndef LIGHT_UNIFORM
#define LIGHT_UNIFORM uniform
#endif
// Receiver planes steeper than this (depth per texel over texel size: lit at under 1.2
// degrees) are treated as this steep by receiver-plane depth.
const float kMaxReceiverSlope = 50.0;
uniform float u_offset_towards_light;  // texels
uniform float u_offset_along_normal;   // texels, times sin(angle to the light)

// The normal the offset moves along, read only when there is such an offset.
vec3 offset_normal(ivec2 px, vec3 p) { return u_offset_along_normal > 0.0 ? receiver_normal(px, p) : vec3(0.0); }
// The same, given the pixel's geometric normal: without host normals the receiver normal is
// that same reconstruction (screen frame), so it is not rebuilt from depth a second time.
vec3 offset_normal_given(ivec2 px, vec3 p, vec3 geometric) {
    if (!(u_offset_along_normal > 0.0)) return vec3(0.0);
    return u_normal_source == 0 ? geometric : receiver_normal(px, p);
}

vec3 offset_receiver(vec3 p, vec3 n, vec3 to_light, float texel_world) {
    float cos_l = clamp(dot(n, to_light), -1.0, 1.0);
    float sin_l = sqrt(max(1.0 - cos_l * cos_l, 0.0));
    return p + to_light * (u_offset_towards_light * texel_world) + n * (u_offset_along_normal * sin_l * texel_world);
}
)";

const char* const kGlslFilterKernels = R"(
// One bilinear depth comparison at a position in texel units (texel centres at i + 0.5).
float shadow_tap(vec2 texel_position);

#if defined(SHADOW_PCF_RADIUS)
// The K x K average (K = 2 r + 1) of bilinear comparisons one texel apart covers K + 1
// texels per axis with weights (1 - f, 1, ..., 1, f). Adjacent texels pair up into one
// bilinear comparison placed between them at the fraction w1 / (w0 + w1): r + 1 taps per
// axis reproduce the sum exactly.
float shadow_filter(vec2 center) {
    const int r = SHADOW_PCF_RADIUS;
    vec2 c = center - 0.5;
    vec2 b = floor(c);
    vec2 f = c - b;
    vec2 pos[r + 1];
    vec2 weight[r + 1];
    for (int j = 0; j <= r; ++j) {
        vec2 w0 = j == 0 ? 1.0 - f : vec2(1.0);
        vec2 w1 = j == r ? f : vec2(1.0);
        weight[j] = w0 + w1;
        pos[j] = b + float(2 * j - r) + 0.5 + w1 / weight[j];
    }
    float sum = 0.0;
    for (int j = 0; j <= r; ++j)
        for (int i = 0; i <= r; ++i)
            sum += weight[i].x * weight[j].y * shadow_tap(vec2(pos[i].x, pos[j].y));
    return sum / float((2 * r + 1) * (2 * r + 1));
}
#elif defined(SHADOW_POISSON_SAMPLES)
uniform vec2 u_poisson[SHADOW_POISSON_SAMPLES];
uniform float u_filter_radius;  // texels
float shadow_filter(vec2 center) {
    float a = 6.28318531 * viewport_pixel_noise(gl_FragCoord.xy);
    mat2 rot = mat2(cos(a), sin(a), -sin(a), cos(a));
    float sum = 0.0;
    for (int i = 0; i < SHADOW_POISSON_SAMPLES; ++i)
        sum += shadow_tap(center + rot * u_poisson[i] * u_filter_radius);
    return sum / float(SHADOW_POISSON_SAMPLES);
}
#else
#error "define SHADOW_PCF_RADIUS or SHADOW_POISSON_SAMPLES"
#endif
)";

const char* const kGlslLookup2D = R"(
#if defined(SHADOW_LAYER_ARRAY)
// A batch whose maps are layers of one array, read by a per-pixel light list
// (batch_resolve.hpp): main sets g_layer with the other LIGHT_UNIFORMs.
layout(binding = 2) uniform sampler2DArrayShadow u_shadow_array;
float g_layer;
#elif defined(SHADOW_BATCH_LIGHTS)
// A batch (batch_resolve.hpp): light i's map on unit 2 + i; main sets g_light and the
// LIGHT_UNIFORM globals before each light's surface_visibility().
layout(binding = 2) uniform sampler2DShadow u_shadow_maps[SHADOW_BATCH_LIGHTS];
int g_light;
#define u_shadow_map u_shadow_maps[g_light]
#else
layout(binding = 2) uniform sampler2DShadow u_shadow_map;
#endif
LIGHT_UNIFORM mat4 u_view_to_light_clip;   // light view_proj * inverse(frame.view), formed in double
LIGHT_UNIFORM float u_map_resolution;
LIGHT_UNIFORM float u_texel_scale;         // texel world size = u_texel_scale * light clip w
LIGHT_UNIFORM float u_depth_towards_light; // -1: depth grows away from the light; +1 reversed

// The receiver being filtered: texel position and depth, and d depth / d texel of its plane.
vec3 g_receiver;
vec2 g_depth_gradient;

vec4 light_clip(vec3 p) { return u_view_to_light_clip * vec4(p, 1.0); }
vec3 map_position(vec4 clip) {
    vec3 s = clip.xyz / clip.w;
    return vec3((s.xy * 0.5 + 0.5) * u_map_resolution, s.z);
}
float texel_world_size(vec4 clip) { return u_texel_scale * clip.w; }

// Receiver-plane depth: on a plane, window depth is affine in map position (for
// orthographic and perspective maps alike), so two tangent steps give its gradient.
// Clamped where the plane turns edge-on to the light (kMaxReceiverSlope).
vec2 receiver_depth_gradient(vec3 p, vec3 n, vec3 to_light, float texel_world) {
    vec3 t1 = normalize(cross(n, abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0)));
    vec3 t2 = cross(n, t1);
    vec3 s0 = map_position(light_clip(p));
    vec3 d1 = map_position(light_clip(p + t1 * texel_world)) - s0;
    vec3 d2 = map_position(light_clip(p + t2 * texel_world)) - s0;
    float det = d1.x * d2.y - d1.y * d2.x;
    if (abs(det) < 1e-12) return vec2(0.0);
    vec2 g = vec2(d1.z * d2.y - d2.z * d1.y, d1.x * d2.z - d2.x * d1.z) / det;
    float depth_per_texel = abs(map_position(light_clip(p + to_light * texel_world)).z - s0.z);
    float limit = kMaxReceiverSlope * depth_per_texel;
    float len = length(g);
    return len > limit ? g * (limit / len) : g;
}

// Taps follow the receiver's plane only where it comes nearer the light than the centre
// (which is where a sloped receiver would shadow itself); where the plane recedes, they
// keep the centre's depth: on concave receivers (a bowl, a room's corner, a faceted
// sphere seen from inside) the tangent plane runs behind the surface and would put false
// shadow there. Away from contact with a caster the two agree on what is lit.
float shadow_tap(vec2 texel_position) {
    float delta = dot(g_depth_gradient, texel_position - g_receiver.xy);
    float ref = clamp(g_receiver.z + (u_depth_towards_light * delta > 0.0 ? delta : 0.0), 0.0, 1.0);
#ifdef SHADOW_LAYER_ARRAY
    return texture(u_shadow_array, vec4(texel_position / u_map_resolution, g_layer, ref));
#else
    return texture(u_shadow_map, vec3(texel_position / u_map_resolution, ref));
#endif
}
)";

const char* const kGlslLookupCube = R"(
// Nearest, not comparing: texel_test compares each texel against its own reference.
#if defined(SHADOW_LAYER_ARRAY)
// A batch whose cube maps are cubes of one cube-map array, read by a per-pixel light list
// (batch_resolve.hpp): main sets g_layer with the other LIGHT_UNIFORMs. The same texel as
// a samplerCube of that cube along the same direction (nearest: no filtering to differ).
layout(binding = 2) uniform samplerCubeArray u_shadow_cube_array;
float g_layer;
float cube_stored(vec3 d) { return texture(u_shadow_cube_array, vec4(d, g_layer)).r; }
#else
#ifdef SHADOW_BATCH_LIGHTS
// A batch (batch_resolve.hpp): light i's cube map on unit 2 + i, as for kGlslLookup2D.
layout(binding = 2) uniform samplerCube u_shadow_cubes[SHADOW_BATCH_LIGHTS];
int g_light;
#define u_shadow_cube u_shadow_cubes[g_light]
#else
layout(binding = 2) uniform samplerCube u_shadow_cube;
#endif
float cube_stored(vec3 d) { return texture(u_shadow_cube, d).r; }
#endif
LIGHT_UNIFORM mat4 u_view_to_light;        // frame view space -> world space relative to the light
LIGHT_UNIFORM float u_map_resolution;      // per face
LIGHT_UNIFORM float u_far_distance;        // stored value = distance / far

// The receiver being filtered, in light-relative world space: the face's axes (major,
// s, t, as unit vectors with GL's signs), its plane, and its own reference.
vec3 g_face_m, g_face_s, g_face_t;
vec3 g_plane_normal;
float g_plane_offset;                // dot(normal, receiver)
float g_center_ref;
vec2 g_center;

// Picks the face a light-relative direction falls on, and its position on the face grid.
vec2 cube_face_position(vec3 d) {
    vec3 a = abs(d);
    if (a.x >= a.y && a.x >= a.z) {
        g_face_m = vec3(sign(d.x), 0.0, 0.0);
        g_face_s = vec3(0.0, 0.0, -sign(d.x));
        g_face_t = vec3(0.0, -1.0, 0.0);
    } else if (a.y >= a.z) {
        g_face_m = vec3(0.0, sign(d.y), 0.0);
        g_face_s = vec3(1.0, 0.0, 0.0);
        g_face_t = vec3(0.0, 0.0, sign(d.y));
    } else {
        g_face_m = vec3(0.0, 0.0, sign(d.z));
        g_face_s = vec3(sign(d.z), 0.0, 0.0);
        g_face_t = vec3(0.0, -1.0, 0.0);
    }
    float ma = dot(d, g_face_m);
    return (vec2(dot(d, g_face_s), dot(d, g_face_t)) / ma + 1.0) * 0.5 * u_map_resolution;
}


// The horizon band (horizon_band.hpp): a finer sampling of the directions near the
// horizon of a receiving plane the light hangs just above, compiled in only for a map that
// has one (SHADOW_HORIZON_BAND, kGlslHorizonBandVariant): every other light runs the cube's
// code alone. Never in a batch's program: a light with a band is resolved alone
// (map_technique.hpp, resolve_alone).
#ifdef SHADOW_HORIZON_BAND
layout(binding = 4) uniform sampler2DArray u_band_map;  // nearest, no comparison
uniform vec3 u_band_normal, u_band_u, u_band_v;  // the plane's normal (towards the light), tangents
uniform float u_band_half_tan;                   // tan of the band's half-extent at a layer's centre
uniform float u_band_columns;
const float kBandRows = 257.0;  // horizon_band.hpp
// Rows a filter may reach past the receiver's own: the band is used only where all of
// them lie inside it (else the cube alone, so no kernel straddles the band's edge).
const float kBandMarginRows = 6.0;
#endif
bool g_band;    // the receiver being filtered reads the band
vec2 g_grid;    // texels of its grid (the cube face's, or the band layer's) per axis

#ifdef SHADOW_HORIZON_BAND
// Layer k of the band looks along R^k u, its side axis R^k v (R a quarter turn about the
// normal); d's layer is the one its tangential part points into most.
void band_layer_axes(vec3 d, out vec3 forward, out vec3 side, out int layer) {
    float du = dot(d, u_band_u), dv = dot(d, u_band_v);
    if (abs(du) >= abs(dv)) {
        layer = du >= 0.0 ? 0 : 2;
        forward = du >= 0.0 ? u_band_u : -u_band_u;
        side = du >= 0.0 ? u_band_v : -u_band_v;
    } else {
        layer = dv >= 0.0 ? 1 : 3;
        forward = dv >= 0.0 ? u_band_v : -u_band_v;
        side = dv >= 0.0 ? -u_band_u : u_band_u;
    }
}

// d's position (s, t) on its band layer, t = 1 at the band's upper edge.
vec2 band_st(vec3 d, vec3 forward, vec3 side) {
    float a = dot(d, forward);
    return vec2(dot(d, side), dot(d, u_band_normal) / u_band_half_tan) / a;
}

// What the band stores along d, where d lies inside it; else the cube's.
float band_stored(vec3 d) {
    vec3 forward, side;
    int layer;
    band_layer_axes(d, forward, side, layer);
    vec2 st = band_st(d, forward, side);
    if (!(abs(st.y) < 1.0)) return texture(u_shadow_cube, d).r;
    vec2 size = vec2(u_band_columns, kBandRows);
    ivec2 texel = clamp(ivec2(floor((st + 1.0) * 0.5 * size)), ivec2(0), ivec2(size) - 1);
    return texelFetch(u_band_map, ivec3(texel, layer), 0).r;
}
#endif

// The receiver plane's normal `n` (light-relative), replaced by the band plane's exact
// normal (found from the geometry in double) where the two agree to within a G-buffer
// normal's precision: a 16-bit float normal of a floor turned off the axes is off by some
// 2e-4 rad, which at 5 units moves the plane by 1e-3 at the light, ten times a light 1e-4
// above it, so half of every tap's texels would compare against a plane passing above
// the light. Unchanged where there is no band.
vec3 band_receiver_normal(vec3 n) {
#ifdef SHADOW_HORIZON_BAND
    const float kBandNormalAgreement = 0.9999905;  // cos 0.25 degree: 8-bit normals are within it
    float c = dot(n, u_band_normal);
    if (abs(c) > kBandNormalAgreement) return c > 0.0 ? u_band_normal : -u_band_normal;
#endif
    return n;
}

// Picks the grid a light-relative direction is filtered on and its position there: the
// band layer when d lies inside the band by more than a filter's reach, else the cube face.
vec2 lookup_position(vec3 d) {
    g_band = false;
#ifdef SHADOW_HORIZON_BAND
    vec3 forward, side;
    int layer;
    band_layer_axes(d, forward, side, layer);
    vec2 st = band_st(d, forward, side);
    if (abs(st.y) < 1.0 - 2.0 * kBandMarginRows / kBandRows) {
        g_band = true;
        g_face_m = forward;
        g_face_s = side;
        g_face_t = u_band_normal * u_band_half_tan;
        g_grid = vec2(u_band_columns, kBandRows);
        return (st + 1.0) * 0.5 * g_grid;
    }
#endif
    g_grid = vec2(u_map_resolution);
    return cube_face_position(d);
}

float texel_world_size_cube(vec3 d) {
    vec3 a = abs(d);
    return 2.0 * max(a.x, max(a.y, a.z)) / u_map_resolution;
}

// The receiver plane's stored value along the light-relative direction d: where the ray
// meets the plane nearer than the centre's own; elsewhere (the plane recedes, or the ray
// misses it) the centre's, as for 2D maps (concave receivers).
float receiver_ref(vec3 d) {
    float ref = g_center_ref;
    float nd = dot(g_plane_normal, d);
    if (abs(nd) > 1e-12) {
        float t = g_plane_offset / nd;  // the ray t * d meets the plane (behind the light if t < 0)
        if (t > 0.0) ref = min(ref, t * length(d) / u_far_distance);
    }
    return clamp(ref, 0.0, 1.0);
}

// One texel of the face grid or the band layer's (its centre at texel_centre, in texel
// units; past the face's or layer's edge the direction lands on the neighbouring one's
// nearest texel): lit when the receiver
// plane, along the ray through this texel's centre, is no farther than what the texel
// stores. Each texel gets its own reference because near grazing incidence the plane's
// distance changes by many times itself across one texel: one reference for a bilinear
// footprint is right for at most one of its texels.
float texel_test(vec2 texel_centre) {
    vec2 st = texel_centre * (2.0 / g_grid) - 1.0;
    vec3 d = g_face_m + st.x * g_face_s + st.y * g_face_t;
#ifdef SHADOW_HORIZON_BAND
    if (g_band) return receiver_ref(d) <= band_stored(d) ? 1.0 : 0.0;
#endif
    return receiver_ref(d) <= cube_stored(d) ? 1.0 : 0.0;
}

// A bilinear comparison at a position on the face's texel grid: the four texels' own tests,
// weighted as GL's bilinear comparison weights them.
float shadow_tap(vec2 texel_position) {
    vec2 c = texel_position - 0.5;
    vec2 t0 = floor(c) + 0.5;
    vec2 f = c - floor(c);
    float lower = mix(texel_test(t0), texel_test(t0 + vec2(1.0, 0.0)), f.x);
    float upper = mix(texel_test(t0 + vec2(0.0, 1.0)), texel_test(t0 + vec2(1.0, 1.0)), f.x);
    return mix(lower, upper, f.y);
}
)";

}  // namespace antumbra::shadow
