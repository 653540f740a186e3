#include "plugin/screen_frame.hpp"

namespace antumbra::plugin {

const char* const kGlslScreenFrame = R"(
layout(binding = 0) uniform sampler2D u_scene_depth;
layout(binding = 1) uniform sampler2D u_scene_normals;
uniform mat4 u_clip_to_view;          // inverse(frame.projection)
uniform mat3 u_world_to_view;         // inverse transpose of frame.view (for normals)
uniform ivec4 u_viewport;             // x, y, width, height
uniform int u_depth_zero_to_one;      // frame.depth_range
uniform float u_background_depth;     // window depth of the far plane: 1, or 0 reversed
uniform int u_camera_orthographic;
uniform int u_normal_source;          // 0 reconstruct, 1 signed texture, 2 unsigned texture

float scene_depth(ivec2 px) { return texelFetch(u_scene_depth, px, 0).r; }
bool is_background(float depth) { return depth == u_background_depth; }

vec3 view_position(vec2 window_xy, float depth) {
    vec2 ndc = (window_xy - vec2(u_viewport.xy)) / vec2(u_viewport.zw) * 2.0 - 1.0;
    float z = u_depth_zero_to_one != 0 ? depth : depth * 2.0 - 1.0;
    vec4 v = u_clip_to_view * vec4(ndc, z, 1.0);
    return v.xyz / v.w;
}
vec3 view_position_at(ivec2 px) { return view_position(vec2(px) + 0.5, scene_depth(px)); }

vec3 towards_camera(vec3 p) { return u_camera_orthographic != 0 ? vec3(0.0, 0.0, 1.0) : -p; }

// One side of px along `step`, each depth read once (this runs for every pixel of every
// screen pass that needs a normal): `used` when the neighbour is in the viewport and has a
// surface; `position` its view-space position and `depth` its window depth; `error` how
// far the line through the two pixels beyond px misses px's depth (window depth is affine
// across a plane, so on the centre's face this is 0 up to rounding), -1 when the second
// is off the viewport or background (unknown).
struct SurfaceSide {
    bool used;
    vec3 position;
    float depth;
    float error;
};
SurfaceSide surface_side(ivec2 px, ivec2 step, float centre_depth) {
    ivec2 lo = u_viewport.xy, hi = u_viewport.xy + u_viewport.zw - 1;
    SurfaceSide side = SurfaceSide(false, vec3(0.0), 0.0, -1.0);
    ivec2 s1 = clamp(px + step, lo, hi);
    if (s1 == px) return side;
    side.depth = scene_depth(s1);
    if (is_background(side.depth)) return side;
    side.used = true;
    side.position = view_position(vec2(s1) + 0.5, side.depth);
    ivec2 s2 = px + 2 * step;
    if (any(lessThan(s2, lo)) || any(greaterThan(s2, hi))) return side;
    float d2 = scene_depth(s2);
    if (!is_background(d2)) side.error = abs(d2 - 2.0 * side.depth + centre_depth);
    return side;
}

// The one-sided difference along `step` that stays on the centre's surface: of the two
// neighbours, the side whose depth continues the centre's plane (a top face seen edge-on
// next to a front face: the smaller depth step would pick the front); where that is
// unknown, the smaller view-depth step. Zero when neither neighbour has a surface. w is 1
// where the side taken was seen to continue the centre's plane (to 2 % of its step, or a
// few depth quanta), 0 where the centre may have no neighbour of its own on this axis.
// `centre` is px's window depth, read once by the caller for both axes.
vec4 checked_surface_difference(ivec2 px, vec3 p, ivec2 step, float centre) {
    SurfaceSide a = surface_side(px, step, centre), b = surface_side(px, -step, centre);
    vec3 da = a.used ? a.position - p : vec3(0.0);
    vec3 db = b.used ? p - b.position : vec3(0.0);
    bool take_a;
    if (a.used && b.used)
        take_a = a.error >= 0.0 && b.error >= 0.0 && a.error != b.error ? a.error < b.error : abs(da.z) <= abs(db.z);
    else
        take_a = a.used;
    float e = take_a ? a.error : b.error;
    float depth_step = abs((take_a ? a.depth : b.depth) - centre);
    bool continues = (a.used || b.used) && e >= 0.0 && e <= 0.02 * depth_step + 1e-6;
    return vec4(take_a ? da : db, continues ? 1.0 : 0.0);
}
vec3 reconstructed_normal(ivec2 px, vec3 p) {
    float centre = scene_depth(px);
    return cross(checked_surface_difference(px, p, ivec2(1, 0), centre).xyz,
                 checked_surface_difference(px, p, ivec2(0, 1), centre).xyz);
}

vec3 facing_camera(vec3 n, vec3 p) {
    n = normalize(n);
    return dot(n, towards_camera(p)) < 0.0 ? -n : n;
}

// The host's normal in view space, or 0 when it gave none.
vec3 host_normal(ivec2 px) {
    if (u_normal_source == 0) return vec3(0.0);
    vec3 t = texelFetch(u_scene_normals, px, 0).xyz;
    if (u_normal_source == 2) t = t * 2.0 - 1.0;
    return u_world_to_view * t;
}

// The normal of the surface as rasterised (a mesh's facet), from the depth around the
// pixel: what receiver-plane depth extrapolates along, since the map stores the facets,
// and whose horizon the reference tests. A face one or two pixels tall (a block's top seen
// from the front) may have no neighbour of its own to difference with: where an axis's
// difference was not seen to continue the centre's plane, a host normal more than 10
// degrees off the reconstruction stands in. Where both were, the facet is trusted.
vec3 geometric_normal_of(ivec2 px, vec3 p) {
    float centre = scene_depth(px);
    vec4 dx = checked_surface_difference(px, p, ivec2(1, 0), centre);
    vec4 dy = checked_surface_difference(px, p, ivec2(0, 1), centre);
    vec3 n = cross(dx.xyz, dy.xyz);
    if (!(dot(n, n) > 1e-20)) n = towards_camera(p);
    n = facing_camera(n, p);
    vec3 h = host_normal(px);
    if (!(dx.w > 0.0 && dy.w > 0.0) && dot(h, h) > 1e-6) {
        h = facing_camera(h, p);
        if (dot(n, h) < 0.985) n = h;
    }
    return n;
}

// Unit view-space normal facing the camera: the host's (smooth) normal when it gave one,
// else the geometric one. The bias's normal offset moves along it.
vec3 receiver_normal_of(ivec2 px, vec3 p) {
    vec3 n = host_normal(px);
    if (!(dot(n, n) > 1e-6)) n = reconstructed_normal(px, p);
    if (!(dot(n, n) > 1e-20)) n = towards_camera(p);
    return facing_camera(n, p);
}

#ifdef SCREEN_FRAME_ONE_SURFACE
// Every call in this invocation asks about the pixel's own surface (a screen pass that
// resolves many lights per pixel): each normal is computed once, with the same result.
vec3 g_geometric_normal, g_receiver_normal;
bool g_has_geometric_normal = false, g_has_receiver_normal = false;
vec3 geometric_normal(ivec2 px, vec3 p) {
    if (!g_has_geometric_normal) g_geometric_normal = geometric_normal_of(px, p);
    g_has_geometric_normal = true;
    return g_geometric_normal;
}
vec3 receiver_normal(ivec2 px, vec3 p) {
    if (!g_has_receiver_normal) g_receiver_normal = receiver_normal_of(px, p);
    g_has_receiver_normal = true;
    return g_receiver_normal;
}
#else
vec3 geometric_normal(ivec2 px, vec3 p) { return geometric_normal_of(px, p); }
vec3 receiver_normal(ivec2 px, vec3 p) { return receiver_normal_of(px, p); }
#endif

// Jimenez's interleaved gradient noise: a per-pixel value in [0, 1), the same every run.
float interleaved_gradient_noise(vec2 window_xy) {
    return fract(52.9829189 * fract(dot(floor(window_xy), vec2(0.06711056, 0.00583715))));
}
// The noise of a window position's pixel counted from the viewport's corner, so that a
// view keeps its pattern (and its filtered values) wherever the host places the viewport.
// (Takes the position: compute shaders include this file and have no gl_FragCoord.)
float viewport_pixel_noise(vec2 window_xy) {
    return interleaved_gradient_noise(window_xy - vec2(u_viewport.xy));
}
)";

}  // namespace antumbra::plugin
