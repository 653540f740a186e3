#include "shaders.hpp"

namespace ssao {

const char* const kGridTexel = R"(
// The AO grid's texel (R32UI): view depth in the high 20 bits (its float's bits 30..11:
// the exponent and 12 mantissa bits, 2.4e-4 relative, far below the 1 % depth tolerance
// of the blur and the resolve; the sign is 0 for a surface in front of the camera) and
// accessibility in the low 12 (over [-0.5, 1.5] in steps of 0.0005). 0 is the background.
// One texel holds both so the upsample reads a 2x2 with one gather. Accessibility stays
// unclamped here: per-pixel estimates scatter about the true value (a horizon's few slices
// read above 1 on tilted planes as often as below), and clamping them before the blur
// would bias the mean, so only the pass that writes the host's output clamps.
layout(binding = 3) uniform usampler2D u_grid;

uint pack_grid(float a, float z) {
    if (!(z >= 0.0)) return 0u;
    uint depth_bits = floatBitsToUint(max(z, 1e-30)) >> 11;
    uint a_bits = uint(clamp((a + 0.5) * 0.5, 0.0, 1.0) * 4095.0 + 0.5);
    return (depth_bits << 12) | a_bits;
}
// The dropped mantissa bits come back as half their range, so rounding is unbiased.
vec4 grid_depth4(uvec4 t) {
    vec4 z = uintBitsToFloat(((t >> 12u) << 11u) | 0x400u);
    return mix(z, vec4(-1.0), equal(t, uvec4(0u)));
}
float grid_depth(uint t) { return grid_depth4(uvec4(t)).x; }
vec4 grid_accessibility4(uvec4 t) { return vec4(t & 0xFFFu) * (2.0 / 4095.0) - 0.5; }

// GRID_OUTPUT 1: the pass writes the grid; 0: the host's output, accessibility clamped
// to [0, 1] in every channel (the host reads red).
#if GRID_OUTPUT
out uint o_grid;
void write_result(float a, float z) { o_grid = pack_grid(a, z); }
#else
out vec4 o_visibility;
void write_result(float a, float z) { o_visibility = vec4(clamp(a, 0.0, 1.0)); }
#endif
)";

const char* const kReceiverNormal = R"(
// The receiver's normal. With the host's normals the program is built without the
// reconstruction from depth: a shader runs both sides of a branch on a SIMD rasterizer
// (and on a GPU wherever a warp diverges), so a fallback left in costs its fetches at
// every pixel. A texel the host left without a normal faces the camera.
vec3 normal_at(ivec2 px, vec3 p) {
#if HOST_NORMALS
    vec3 t = texelFetch(u_scene_normals, px, 0).xyz;
    if (u_normal_source == 2) t = t * 2.0 - 1.0;
    vec3 n = u_world_to_view * t;
    if (!(dot(n, n) > 1e-6)) n = towards_camera(p);
    return facing_camera(n, p);
#else
    return receiver_normal(px, p);
#endif
}

)";

const char* const kOcclusionPass = R"(
layout(binding = 2) uniform sampler2D u_second_layer;  // per grid pixel (HALO 3): next front face, back face
uniform mat4 u_view_to_clip;        // frame.projection
uniform int u_scale;                // 1 full resolution, 2 half (the outline pass: 1)
uniform int u_layer_scale;          // the second layer's grid: the AO grid's, also in the outline pass
uniform ivec2 u_grid_size;
uniform ivec2 u_target_origin;      // the window position of grid pixel (0, 0) in this target
uniform float u_radius;             // view units (the world's for a rigid view)
uniform float u_pixels_per_unit;    // window pixels per view unit at view depth 1 (orthographic: everywhere)
uniform int u_samples;
uniform vec3 u_kernel[64];          // crytek: unit ball; hemisphere: +z half ball; disc: unit disc (xy)

const float kPi = 3.14159265358979;

ivec2 host_pixel(ivec2 g) { return u_viewport.xy + g * u_scale; }

bool grid_pixel(vec2 window_xy, out ivec2 g) {
    g = ivec2(floor((window_xy - vec2(u_viewport.xy)) / float(u_scale)));
    return all(greaterThanEqual(g, ivec2(0))) && all(lessThan(g, u_grid_size));
}

// The window position of a view-space point; false behind the camera.
bool project(vec3 p, out vec2 window_xy) {
    vec4 c = u_view_to_clip * vec4(p, 1.0);
    window_xy = vec2(0.0);
    if (!(c.w > 1e-7)) return false;
    window_xy = vec2(u_viewport.xy) + (c.xy / c.w * 0.5 + 0.5) * vec2(u_viewport.zw);
    return true;
}

float pixels_per_unit(vec3 p) {
    return u_camera_orthographic != 0 ? u_pixels_per_unit : u_pixels_per_unit / max(-p.z, 1e-7);
}

// The host's surface at window position w (not snapped to a pixel): its depth
// interpolated bilinearly between the four pixel centres around w. On a plane that is
// exact (window depth is affine in window position), so a sample lies on the line it was
// taken along; snapping it to a pixel centre instead moves it off that line by up to half
// a pixel, which raises horizons and darkens planes seen at grazing angles. Across a
// figure's outline, though, interpolation invents a surface in the gap between the figure
// and the wall behind it, and that phantom occludes receivers near it (a dark fringe
// around the figure). Where the four depths spread over more than half the radius, one
// more pixel beyond them along the axis of the spread tells the two apart: on a plane it
// continues the four affinely, across an outline it does not, and there the sample takes
// the nearest pixel's own surface. Where one of the four is background, the sample sees
// no surface: an outline against the sky occludes little.
bool first_layer(vec2 w, out vec3 q) {
    q = vec3(0.0);
    ivec2 lo = u_viewport.xy, hi = u_viewport.xy + u_viewport.zw - 1;
#if METHOD == 2
    // The disc needs a surface point near w, not one on a given line: the pixel's own
    // point is exact on a plane (it lies on it, so it occludes nothing there) and invents
    // nothing across an outline, with one texel read instead of a gather and the outline
    // test's fetch (disc_occlusion puts w at a pixel centre).
    ivec2 px = clamp(ivec2(floor(w)), lo, hi);
    float depth = scene_depth(px);
    if (is_background(depth)) return false;
    q = view_position(vec2(px) + 0.5, depth);
    return true;
#else
    vec2 t = w - 0.5;
    ivec2 b = clamp(ivec2(floor(t)), lo, max(hi - 1, lo));
    vec2 f = clamp(t - vec2(b), 0.0, 1.0);
    // textureGather's order: (0, 1), (1, 1), (1, 0), (0, 0) about the centre it is given.
    vec4 d = textureGather(u_scene_depth, (vec2(b) + 1.0) / vec2(textureSize(u_scene_depth, 0)), 0);
    if (is_background(d.x) || is_background(d.y) || is_background(d.z) || is_background(d.w)) return false;
    // View depth is monotonic in window depth: the spread is that of the extremes.
    float spread = abs(view_position(w, max(max(d.x, d.y), max(d.z, d.w))).z -
                       view_position(w, min(min(d.x, d.y), min(d.z, d.w))).z);
    bool planar = true;
    if (spread > 0.5 * u_radius) {
        // Window depth steps across the columns (x) and rows (y) of the four.
        vec2 step_xy = vec2(d.y + d.z - d.x - d.w, d.x + d.y - d.z - d.w) * 0.5;
        bool along_x = abs(step_xy.x) >= abs(step_xy.y);
        // The pixel past the far column (row), in the nearer row (column) of w.
        int across = along_x ? int(f.y >= 0.5) : int(f.x >= 0.5);
        ivec2 beyond = along_x ? ivec2(b.x + 2, b.y + across) : ivec2(b.x + across, b.y + 2);
        float near_edge = along_x ? (across == 1 ? d.x : d.w) : (across == 1 ? d.z : d.w);
        float far_edge = along_x ? (across == 1 ? d.y : d.z) : (across == 1 ? d.y : d.x);
        if (all(lessThanEqual(beyond, hi))) {
            float d3 = scene_depth(beyond);
            float step = far_edge - near_edge;
            // Half a step, or a few units of the depth buffer's precision, allows for rounding.
            // Past the surface's end (background) there is nothing to tell: keep the four.
            planar = is_background(d3) || abs(d3 - (far_edge + step)) <= 0.5 * abs(step) + 1e-6;
        }
    }
    if (planar) {
        q = view_position(w, mix(mix(d.w, d.z, f.x), mix(d.x, d.y, f.x), f.y));
    } else {
        bvec2 upper = greaterThanEqual(f, vec2(0.5));
        float nearest = upper.y ? (upper.x ? d.y : d.x) : (upper.x ? d.z : d.w);
        q = view_position(vec2(b + ivec2(upper)) + 0.5, nearest);
    }
    return true;
#endif
}

// How much a surface at distance `dist` from the receiver may occlude it.
float range_weight(float dist) {
#if HALO == 0
    return 1.0;                                            // every surface in front counts
#elif HALO == 1
    return smoothstep(0.0, 1.0, u_radius / max(dist, 1e-30));  // fades past the radius
#else
    return dist <= u_radius ? 1.0 : 0.0;                   // nothing past the radius
#endif
}

#if HALO == 3
// What the second layer says lies behind the first surface along the ray of window
// position w (read at w's layer pixel, put on w's own ray at the same depth): `back`, where
// the first surface's solid ends (its back faces), and `next`, the next front-facing
// surface. A back depth that is not behind `first` (the grid pixel saw another surface)
// says nothing.
void layers_behind(vec2 w, vec3 first, out bool has_back, out vec3 back, out bool has_next, out vec3 next) {
    ivec2 layer_pixel = ivec2(floor((w - vec2(u_viewport.xy)) / float(u_layer_scale)));
    vec2 d = texelFetch(u_second_layer, layer_pixel, 0).rg;
    back = view_position(w, d.g);
    next = view_position(w, d.r);
    has_back = !is_background(d.g) && back.z < first.z;
    has_next = !is_background(d.r) && next.z < first.z;
}

// The point of the segment a..b (both on one eye ray) within the radius of p whose
// direction from p has the largest cosine to `towards`; false when none is in reach.
// Along a line the angle seen from p is monotonic, so the best point is an end of the
// part inside the sphere.
bool best_in_reach(vec3 a, vec3 b, vec3 p, vec3 towards, inout float best_cos, inout vec3 best) {
    vec3 d = b - a, m = a - p;
    float dd = max(dot(d, d), 1e-30), md = dot(m, d);
    float disc = md * md - dd * (dot(m, m) - u_radius * u_radius);
    if (disc < 0.0) return false;
    float root = sqrt(disc);
    float t0 = max((-md - root) / dd, 0.0), t1 = min((-md + root) / dd, 1.0);
    if (t0 > t1) return false;
    bool found = false;
    for (int k = 0; k < 2; ++k) {
        vec3 x = a + (k == 0 ? t0 : t1) * d;
        vec3 v = x - p;
        float len = length(v);
        if (!(len > 1e-6 * u_radius)) continue;
        float c = dot(v / len, towards);
        if (c > best_cos) { best_cos = c; best = x; found = true; }
    }
    return found;
}
#endif

#if HALO == 3
// Whether the eye ray through x meets the sphere of reach about p, above p's tangent
// plane (normal n), only beyond x: then the layers known on that ray end in front of the
// reach, and what lies within it there is hidden from both layers (a third surface: the
// figure's far legs in front of the floor behind them). Below the plane nothing occludes.
bool reach_beyond(vec3 x, vec3 p, vec3 n) {
    vec3 dir = u_camera_orthographic != 0 ? vec3(0.0, 0.0, -1.0) : normalize(x);
    vec3 m = x - p;
    float b = dot(m, dir);
    float disc = b * b - (dot(m, m) - u_radius * u_radius);
    if (disc < 0.0) return false;
    float root = sqrt(disc);
    float t_in = max(-b - root, 0.0), t_out = -b + root;
    if (t_out <= 0.0) return false;                       // the chord lies in front of x: seen
    return dot(m + t_in * dir, n) > 0.0 || dot(m + t_out * dir, n) > 0.0;
}
#endif

// The surface seen along window position w that may occlude the receiver p (normal n),
// and its weight. With two layers, the occluders there are the first surface's solid
// (from it to its back faces, where the layer has them; the first surface alone where
// not) and the next surface behind it, each where it lies within the radius; of those, the
// point whose direction has the largest cosine to `towards` (the view vector for
// horizons, the normal for the disc), which is the one that raises a horizon most or
// occludes most. `hidden` (two layers only): nothing within reach was found because both
// layers on this ray end in front of the reach, so the sample tells neither open nor
// occluded.
bool occluder(vec2 w, vec3 p, vec3 n, vec3 towards, out vec3 q, out float weight, out bool hidden) {
    weight = 0.0;
    hidden = false;
    ivec2 g;
    if (!grid_pixel(w, g) || !first_layer(w, q)) return false;
#if HALO == 3
    bool has_back, has_next;
    vec3 back, next;
    layers_behind(w, q, has_back, back, has_next, next);
    float best_cos = -2.0;
    vec3 best = q;
    bool found = best_in_reach(q, has_back ? back : q, p, towards, best_cos, best);
    if (has_next) found = best_in_reach(next, next, p, towards, best_cos, best) || found;
    hidden = !found && reach_beyond(has_next ? next : has_back ? back : q, p, n);
    q = best;
    weight = found ? 1.0 : 0.0;
#else
    weight = range_weight(distance(q, p));
#endif
    return weight > 0.0;
}

// Whether the kernel point s is inside what the depth buffer shows at its projection w:
// behind the first surface seen there (by `bias`), and, with two layers, in front of that
// surface's back faces (inside its solid) or behind the next surface; without them, the
// surface counts (with its range weight) as a solid reaching to infinity.
float occluded_weight(vec2 w, vec3 p, vec3 s, float bias) {
    ivec2 g;
    vec3 q;
    if (!grid_pixel(w, g) || !first_layer(w, q)) return 0.0;
#if HALO == 3
    bool has_back, has_next;
    vec3 back, next;
    layers_behind(w, q, has_back, back, has_next, next);
    bool inside_first = s.z <= q.z - bias && (has_back ? s.z >= back.z : distance(q, p) <= u_radius);
    bool behind_next = has_next && s.z <= next.z - bias && distance(next, p) <= u_radius;
    return inside_first || behind_next ? 1.0 : 0.0;
#else
    return q.z >= s.z + bias ? range_weight(distance(q, p)) : 0.0;
#endif
}

// Two orthonormal vectors perpendicular to unit `axis`, turned by `angle` about it.
void tangent_frame(vec3 axis, float angle, out vec3 t, out vec3 b) {
    vec3 t0 = normalize(cross(axis, abs(axis.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0)));
    vec3 b0 = cross(axis, t0);
    t = cos(angle) * t0 + sin(angle) * b0;
    b = cross(axis, t);
}

// Crytek (sphere about p) and normal-oriented hemisphere: the fraction of kernel points
// that lie behind the depth buffer's surface.
float volume_occlusion(vec3 p, vec3 n, float noise) {
#if METHOD == 0
    vec3 axis = vec3(0.0, 0.0, 1.0);   // the sphere is isotropic: turn it about the view axis
#else
    vec3 axis = n;
#endif
    vec3 t, b;
    tangent_frame(axis, 2.0 * kPi * noise, t, b);
    float bias = 0.02 * u_radius;
    float occluded = 0.0;
    for (int i = 0; i < u_samples; ++i) {
        vec3 k = u_kernel[i];
        vec3 s = p + u_radius * (t * k.x + b * k.y + axis * k.z);
        vec2 w;
        if (project(s, w)) occluded += occluded_weight(w, p, s, bias);
    }
    return 1.0 - occluded / float(u_samples);
}

// The thesis's variant: points of a screen-space disc of the projected radius, each
// surface point weighted by the cosine between the normal and the direction to it. Over
// directions spread evenly on the hemisphere, 1 - 2 E[cos * occluded] is the cosine-
// weighted accessibility; the disc's points stand in for those directions.
float disc_occlusion(vec3 p, vec3 n, vec2 centre, float noise) {
    float r_px = u_radius * pixels_per_unit(p);
    float a = 2.0 * kPi * noise;
    mat2 turn = mat2(cos(a), sin(a), -sin(a), cos(a));
    const float kAngleBias = 0.05;   // faceted and smooth-normal surfaces: no self-occlusion
    float occlusion = 0.0, counted = 0.0;
    for (int i = 0; i < u_samples; ++i) {
        // At the centre of the pixel it falls in, so the second layer's depths (two_layer)
        // are put on the ray of the first layer's point.
        vec2 w = floor(centre + turn * u_kernel[i].xy * r_px) + 0.5;
        vec3 q;
        float weight;
        bool hidden;
        bool found = occluder(w, p, n, n, q, weight, hidden);
        // A hidden sample is left out of the mean rather than counted open: the directions
        // seen stand for it. Counted open, it leaves a white halo where a figure hides the
        // crease or the floor behind it.
        if (!hidden) counted += 1.0;
        if (!found) continue;
        vec3 v = q - p;
        float len = length(v);
        if (!(len > 1e-6 * u_radius)) continue;
        occlusion += weight * max(0.0, (dot(n, v) / len - kAngleBias) / (1.0 - kAngleBias));
    }
    return 1.0 - 2.0 * occlusion / max(counted, 1.0);
}

#if HALO >= 2
// The visibility bitmask (Therrien et al. 2023, "Screen Space Indirect Lighting with
// Visibility Bitmasks"): a slice's hemisphere about the projected normal is cut into 32
// sectors of equal cosine-weighted measure (the bounds are GTAO's analytic inner integral,
// so a sector stands for one 32nd of the open slice's accessibility), and each step marks
// the sectors that the surface it finds covers within the radius, from its front point to
// its back. A horizon maximum instead closes every direction below the highest step, which
// takes the open space under an overhang (the torus's underside, a figure's belly) as
// occluded where the reference (binary visibility within r) counts it open.
uniform float u_thickness;          // the solid's depth behind a surface without known back faces, view units
const int kSectors = 32;

struct Slice {
    vec3 v, ortho;        // the view vector, and the slice's direction perpendicular to it
    float n, cos_n, sin_n;
    float start, total;   // the measure at the hemisphere's edge n - pi/2, and the open slice's
};

// atan(y, x) within 1e-5 rad, in a few multiplies (a sector is 0.1 rad wide). With the
// library's atan and cos per sector position, and the arc to the previous step clipped
// on its own, horizon range_discard at 4 samples cost 2.89x none on llvmpipe; with this,
// cos(2h - n) from the direction's components and each step's front position reused,
// 1.97x (docs/ssao.md, "Session 7").
float fast_atan2(float y, float x) {
    float ax = abs(x), ay = abs(y);
    float a = min(ax, ay) / max(max(ax, ay), 1e-30);
    float s = a * a;
    float r = ((-0.0464964749 * s + 0.15931422) * s - 0.327622764) * s * a + a;
    if (ay > ax) r = 0.5 * kPi - r;
    if (x < 0.0) r = kPi - r;
    return y < 0.0 ? -r : r;
}

// Where direction d (from p, in the slice plane) falls in the slice's sectors: 0 at the
// hemisphere's edge n - pi/2, 1 at n + pi/2, in equal steps of cosine-weighted measure.
// The measure from the view vector to the signed angle h (positive towards `ortho`) is
// GTAO's inner integral of cos(h - n) |sin h|, sign(h) (cos n - cos(2h - n) + 2 h sin n) / 4,
// with cos(2h - n) taken from d's components instead of from h.
float sector_position(vec3 d, Slice sl) {
    float y = dot(d, sl.ortho), x = dot(d, sl.v);
    float h = fast_atan2(y, x);
    if (h <= sl.n - 0.5 * kPi) return 0.0;
    if (h >= sl.n + 0.5 * kPi) return 1.0;
    float cos_2h_n = ((x * x - y * y) * sl.cos_n + 2.0 * x * y * sl.sin_n) / max(x * x + y * y, 1e-30);
    float measure = sign(h) * 0.25 * (sl.cos_n - cos_2h_n + 2.0 * h * sl.sin_n);
    return (measure - sl.start) / sl.total;
}

// The sectors between positions u0 and u1. The ends are rounded to the nearest sector
// boundary, so an end on the hemisphere's edge (a plane's own steps) marks nothing.
uint sectors_between(float u0, float u1) {
    ivec2 bit = clamp(ivec2(floor(vec2(min(u0, u1), max(u0, u1)) * float(kSectors) + 0.5)), ivec2(0), ivec2(kSectors));
    uint below_hi = bit.y >= kSectors ? 0xFFFFFFFFu : (1u << uint(bit.y)) - 1u;
    uint below_lo = bit.x >= kSectors ? 0xFFFFFFFFu : (1u << uint(bit.x)) - 1u;
    return below_hi & ~below_lo;
}

// The sectors covered by the segment a..b (on one eye ray) where it lies within the
// radius of p, and the sector position of a (`front`; meaningful when a is in reach).
// Along a line the angle seen from p is monotonic, so the covered arc is the one between
// the ends of the part inside the sphere.
uint covered_sectors(vec3 a, vec3 b, vec3 p, Slice sl, out float front) {
    vec3 d = b - a, m = a - p;
    float dd = max(dot(d, d), 1e-30), md = dot(m, d);
    float disc = md * md - dd * (dot(m, m) - u_radius * u_radius);
    float root = sqrt(max(disc, 0.0));
    float t0 = max((-md - root) / dd, 0.0), t1 = min((-md + root) / dd, 1.0);
    front = sector_position(m + t0 * d, sl);
    return disc < 0.0 || t0 > t1 ? 0u : sectors_between(front, sector_position(m + t1 * d, sl));
}

// One side of a slice: the sectors its steps' surfaces cover. Each surface found covers
// its own interval, from its front to its back: with two layers the first surface's solid
// to its back faces (the layer's own thickness, Mara et al. 2016) and the next surface
// behind it; a surface whose back is not known gets the constant thickness. And two
// consecutive steps in reach and closer together than the thickness are taken as one
// surface, which covers the arc between them (from the hemisphere's edge for the first
// step, whose neighbour is p): a wall or a crease reached by a few steps occludes as a
// height field, while the open space between a receiver and an overhang farther away
// than the thickness stays open. `edge`: the sector position of the hemisphere's edge on
// this side (0 or 1).
uint side_sectors(vec3 p, vec2 centre, vec2 direction, float r_px, float jitter, int steps, float edge, Slice sl) {
    uint bits = 0u;
    vec3 previous = p;
    float previous_position = edge;
    bool joined = true;    // whether `previous` is a surface point in reach (p itself at first)
    for (int j = 0; j < steps; ++j) {
        float t = (float(j) + jitter) / float(steps);
        vec2 w = centre + max(t * t * r_px, float((j + 1) * u_scale)) * direction;
        ivec2 g;
        vec3 q;
        if (!grid_pixel(w, g) || !first_layer(w, q)) {
            joined = false;
            continue;
        }
        vec3 away = u_camera_orthographic != 0 ? vec3(0.0, 0.0, -1.0) : normalize(q);
        float position, unused;
#if HALO == 3
        bool has_back, has_next;
        vec3 back, next;
        layers_behind(w, q, has_back, back, has_next, next);
        bits |= covered_sectors(q, has_back ? back : q + u_thickness * away, p, sl, position);
        if (has_next) bits |= covered_sectors(next, next + u_thickness * away, p, sl, unused);
#else
        bits |= covered_sectors(q, q + u_thickness * away, p, sl, position);
#endif
        bool in_reach = distance(q, p) <= u_radius;
        if (joined && in_reach && distance(previous, q) <= u_thickness) bits |= sectors_between(previous_position, position);
        previous = q;
        previous_position = position;
        joined = in_reach;
    }
    return bits;
}
#endif

// Horizon-based, cosine-weighted (Jimenez et al. 2016, "Practical Real-Time Strategies for
// Accurate Indirect Occlusion"; the integration as in XeGTAO): per slice, the visible arc
// about the normal projected into the slice, integrated exactly. With range_discard and
// two_layer the arc is a visibility bitmask of the surfaces' intervals within the radius
// (above); with none and attenuate, the highest horizon on each side (a height field,
// which is what those treatments mean). The estimate is 1 minus the mean of the slices'
// occluded measure: a slice's open measure (projected normal length x (cos n + n sin n))
// averages exactly 1 over slices turned evenly, so it is taken at its mean instead of
// sampled (a control variate). Its scatter about 1 on tilted planes was most of horizon's
// error with few slices (training MAE at 4 samples, blur 0: 0.0163 -> 0.0095), and an
// open plane now reads 1 at every pixel.
float horizon_occlusion(vec3 p, vec3 n, vec2 centre, float noise, float jitter) {
    // Steps a side: two below 16 samples (one slice at 4, two at 8), four from 16 (two
    // slices at 16, four at 32). Training MAE at 4 samples, one slice of two steps against
    // two of one: 0.0094 / 0.0084 against 0.0095 / 0.0095 at blur 0 / 1, and one slice
    // costs half the per-slice trigonometry; at 8, one slice of four loses (0.0094 against
    // 0.0078 at blur 0); at 16, four slices of two steps leave a crease's arc open between
    // them (the closed-form wall beside a floor: 0.044 against 0.024 with two slices of
    // four, in a first version of the bitmask).
    // docs/ssao.md, "Session 7".
    int steps = u_samples >= 16 ? 4 : 2;
    int slices = max(1, u_samples / (2 * steps));
    float r_px = u_radius * pixels_per_unit(p);
    vec3 v = normalize(towards_camera(p));
    // Slices turn evenly about the view vector (not about the view axis: screen-space
    // angles alone under-weight some slices off the image centre, greying grazing planes).
    // Each slice's screen direction is where its tangent moves p's projection; the
    // screen line through p then lies in the slice plane, since it contains the eye ray.
    vec3 t1, t2;
    tangent_frame(v, 0.0, t1, t2);
    float occlusion = 0.0;
    for (int s = 0; s < slices; ++s) {
        float phi = (float(s) + noise) * kPi / float(slices);
        vec3 ortho = cos(phi) * t1 + sin(phi) * t2;
        vec2 moved;
        if (!project(p + ortho * (1e-3 * max(length(p), u_radius)), moved)) continue;
        vec2 omega = moved - centre;
        if (!(dot(omega, omega) > 0.0)) continue;
        omega = normalize(omega);
        vec3 axis = normalize(cross(ortho, v));
        vec3 projected = n - axis * dot(n, axis);
        float projected_length = length(projected);
        if (!(projected_length > 1e-6)) continue;
        float cos_n = clamp(dot(projected, v) / projected_length, -1.0, 1.0);
        float angle_n = (dot(ortho, projected) < 0.0 ? -1.0 : 1.0) * acos(cos_n);
        float sin_n = sin(angle_n);
#if HALO >= 2
        // The measure at the hemisphere's edge n - pi/2, and the open slice's.
        Slice sl = Slice(v, ortho, angle_n, cos_n, sin_n, -0.25 * (2.0 * cos_n + (2.0 * angle_n - kPi) * sin_n),
                         max(cos_n + angle_n * sin_n, 1e-6));
        uint occluded = side_sectors(p, centre, omega, r_px, jitter, steps, 1.0, sl) |
                        side_sectors(p, centre, -omega, r_px, jitter, steps, 0.0, sl);
        occlusion += projected_length * sl.total * float(bitCount(occluded)) / float(kSectors);
#else
        float low0 = cos(angle_n + 0.5 * kPi), low1 = cos(angle_n - 0.5 * kPi);
        float horizon0 = low0, horizon1 = low1;
        for (int j = 0; j < steps; ++j) {
            float t = (float(j) + jitter) / float(steps);
            float offset = max(t * t * r_px, float((j + 1) * u_scale));
            for (int side = 0; side < 2; ++side) {
                vec2 w = centre + (side == 0 ? offset : -offset) * omega;
                vec3 q;
                float weight;
                bool hidden;
                if (!occluder(w, p, n, v, q, weight, hidden)) continue;
                vec3 d = q - p;
                float len = length(d);
                if (!(len > 1e-6 * u_radius)) continue;
                float c = dot(d / len, v);
                if (side == 0) horizon0 = max(horizon0, mix(low0, c, weight));
                else horizon1 = max(horizon1, mix(low1, c, weight));
            }
        }
        float h0 = angle_n + clamp(acos(clamp(horizon0, -1.0, 1.0)) - angle_n, -0.5 * kPi, 0.5 * kPi);
        float h1 = angle_n + clamp(-acos(clamp(horizon1, -1.0, 1.0)) - angle_n, -0.5 * kPi, 0.5 * kPi);
        float arc0 = (cos_n + 2.0 * h0 * sin_n - cos(2.0 * h0 - angle_n)) * 0.25;
        float arc1 = (cos_n + 2.0 * h1 * sin_n - cos(2.0 * h1 - angle_n)) * 0.25;
        occlusion += projected_length * (cos_n + angle_n * sin_n - arc0 - arc1);
#endif
    }
    return 1.0 - occlusion / float(slices);
}

uniform int u_quad_filter;          // 1: average each 2x2 quad of the grid here (half resolution, no blur pass)

// The occlusion at grid pixel g and its view depth z (-1: background). With the quad filter
// the pattern's rotation turns a quarter between the four pixels of each 2x2 quad (the
// noise is drawn per quad), so the quad's average holds four rotations. The outline pass
// takes the mean of u_rotations turns at each pixel it computes again: those pixels get
// neither the blur nor the quad filter that their neighbours had, and alone one turn's
// noise stood out there (horizon, 16 samples, corner: halo MAE 0.0463 with one turn).
uniform int u_rotations;            // the outline pass: the mean of this many turns of the pattern, else 1

float occlusion_at(ivec2 g, out float z) {
    z = -1.0;
    // A quad's helper pixels past the grid's last odd row or column: no depth to read.
    if (any(greaterThanEqual(g, u_grid_size))) return 1.0;
    ivec2 px = host_pixel(g);
    float depth = scene_depth(px);
    if (is_background(depth)) return 1.0;
    vec2 centre = vec2(px) + 0.5;
    vec3 p = view_position(centre, depth);
    vec3 n = normal_at(px, p);
    ivec2 cell = g & 1;
    float quarter = u_quad_filter != 0 ? float((cell.x << 1) | (cell.x ^ cell.y)) * 0.25 : 0.0;
    vec2 seed = u_quad_filter != 0 ? vec2(g >> 1) : vec2(g);
    float sum = 0.0;
    for (int r = 0; r < u_rotations; ++r) {
        float turn = quarter + float(r) / float(u_rotations);
        float noise = fract(interleaved_gradient_noise(seed) + turn);
        float jitter = fract(interleaved_gradient_noise(seed + vec2(37.0, 17.0)) + turn);
#if METHOD <= 1
        float a = volume_occlusion(p, n, noise);
#elif METHOD == 2
        float a = disc_occlusion(p, n, centre, noise);
#else
        float a = horizon_occlusion(p, n, centre, noise, jitter);
#endif
        sum += isnan(a) ? 1.0 : a;
    }
    z = -p.z;
    return sum / float(u_rotations);
}

// A quad neighbour's weight: half the pixel's own, times the resolve's depth similarity
// (compact: a neighbour on another surface counts not at all). Half rather than equal
// keeps the quad's pixels apart (equal weights make 2x2 blocks of one value) at the same
// training MAE.
float quad_weight(float z, float neighbour_z) {
    float x = (z - neighbour_z) / max(0.1 * u_radius, 0.01 * z);
    float similar = max(1.0 - x * x, 0.0);
    return neighbour_z >= 0.0 ? 0.5 * similar * similar : 0.0;
}

void main() {
    ivec2 g = ivec2(gl_FragCoord.xy) - u_target_origin;
    float z;
    float a = occlusion_at(g, z);
    // The quad filter: a blur without a pass. Fine derivatives give each pixel its 2x2
    // quad's other three values and depths (horizontal, vertical, diagonal neighbour);
    // they need uniform control flow, so occlusion_at returns instead of main. On llvmpipe
    // a pass that reads the one before costs about a tenth of a frame by itself.
    if (u_quad_filter != 0) {
        vec2 side = 1.0 - 2.0 * vec2(ivec2(gl_FragCoord.xy) & 1);   // towards the quad's other column, row
        float ah = a + side.x * dFdxFine(a), zh = z + side.x * dFdxFine(z);
        float av = a + side.y * dFdyFine(a), zv = z + side.y * dFdyFine(z);
        float ad = av + side.x * dFdxFine(av), zd = zv + side.x * dFdxFine(zv);
        float wh = quad_weight(z, zh), wv = quad_weight(z, zv), wd = quad_weight(z, zd);
        // A neighbour that counts not at all adds nothing, whatever its value.
        float sum = a + (wh > 0.0 ? wh * ah : 0.0) + (wv > 0.0 ? wv * av : 0.0) + (wd > 0.0 ? wd * ad : 0.0);
        if (z >= 0.0) a = sum / (1.0 + wh + wv + wd);
    }
    write_result(a, z);
}
)";

const char* const kBlurPass = R"(
uniform ivec2 u_grid_size;
uniform ivec2 u_target_origin;
uniform int u_blur_radius;
uniform float u_radius;

// Neighbours on another surface (a depth gap beyond a fraction of the AO radius, or of
// the depth itself far away) are left out, so occlusion does not bleed across edges.
float depth_weight(float a, float b) {
    float tolerance = max(0.1 * u_radius, 0.01 * a);
    float x = (a - b) / tolerance;
    return exp(-x * x);
}

// The (2 b + 1)^2 neighbourhood in one pass, read 2x2 texels per gather of the packed
// grid: (b + 1)^2 gathers, where two separable passes took 2 (2 b + 1) fetches and a
// pass more. On llvmpipe a pass that reads the one before it costs about a tenth of the
// unshadowed frame by itself (docs/ssao.md, "Cost per pass"), so one 2D pass is the
// cheaper for the small radii that tuning picks (b = 1: 4 gathers). It is also the true
// bilateral filter (each neighbour's depth against the centre's), which separable passes
// only approximate.
void main() {
    ivec2 g = ivec2(gl_FragCoord.xy) - u_target_origin;
    uint centre = texelFetch(u_grid, g, 0).r;
    float z = grid_depth(centre);
    if (z < 0.0) {
        write_result(1.0, -1.0);
        return;
    }
    float sigma = 0.5 * float(u_blur_radius) + 0.5;
    float falloff = 1.0 / (2.0 * sigma * sigma);
    vec2 texel = 1.0 / vec2(textureSize(u_grid, 0));
    // Gather order about the corner it is given: (0, 1), (1, 1), (1, 0), (0, 0).
    const ivec2 kCorner[4] = ivec2[4](ivec2(0, 1), ivec2(1, 1), ivec2(1, 0), ivec2(0, 0));
    float sum = 0.0, total = 0.0;
    for (int oy = -u_blur_radius; oy <= u_blur_radius; oy += 2) {
        for (int ox = -u_blur_radius; ox <= u_blur_radius; ox += 2) {
            uvec4 t = textureGather(u_grid, vec2(g + ivec2(ox, oy) + 1) * texel, 0);
            vec4 a = grid_accessibility4(t), d = grid_depth4(t);
            for (int k = 0; k < 4; ++k) {
                ivec2 offset = ivec2(ox, oy) + kCorner[k];
                ivec2 tap = g + offset;
                // The gathers cover 2 b + 2 rows and columns, the last past the radius, and
                // texels past the grid's edge come back clamped: neither counts.
                bool inside = all(lessThanEqual(offset, ivec2(u_blur_radius))) && all(greaterThanEqual(tap, ivec2(0))) &&
                              all(lessThan(tap, u_grid_size)) && d[k] >= 0.0;
                float w = inside ? exp(-float(dot(offset, offset)) * falloff) * depth_weight(z, d[k]) : 0.0;
                sum += w * a[k];
                total += w;
            }
        }
    }
    // The centre is always a tap of its own block, with weight 1.
    write_result(sum / max(total, 1e-6), z);
}
)";

const char* const kResolvePass = R"(
uniform ivec2 u_grid_size;
uniform int u_scale;
uniform float u_radius;

// Bilinear weights times depth similarity over the 2x2 grid pixels around the pixel, read
// with one gather of the packed grid (accessibility and view depth in one texel), where
// an RG32F grid took two: on llvmpipe this pass's reads of the grid are most of its cost
// (docs/ssao.md, "Cost per pass"). The similarity
// (1 - x^2)^2 for |x| < 1 has compact support: a grid pixel more than the tolerance away
// in depth is on another surface and counts not at all.
#if OUTLINE_PASS
// The point at view depth z on the eye ray through window position w.
vec3 on_ray(vec2 w, float z) {
    vec3 a = view_position(w, 0.5);
    return u_camera_orthographic != 0 ? vec3(a.xy, -z) : a * (z / max(-a.z, 1e-30));
}

// Whether one of the 2x2 grid pixels (view depths d, grid pixel `base` at gather corner 3)
// lies off the pixel's surface: off its tangent plane by more than the depth tolerance, or
// background. The tangent plane, not the depth gap, so that a plane seen at a grazing
// angle (whose grid pixels two host pixels apart differ in depth by more than the
// tolerance) is no outline, and a figure close in depth to the wall behind it is one.
bool outline(vec3 p, vec3 n, vec2 base, vec4 d, float tolerance) {
    const vec2 kCorner[4] = vec2[4](vec2(0, 1), vec2(1, 1), vec2(1, 0), vec2(0, 0));
    bool off = false;
    for (int k = 0; k < 4; ++k) {
        vec2 host = vec2(u_viewport.xy) + (base + kCorner[k]) * float(u_scale) + 0.5;
        off = off || d[k] < 0.0 || abs(dot(on_ray(host, d[k]) - p, n)) > tolerance;
    }
    return off;
}
#endif

// OUTLINE_PASS 1: also marks the pixels the outline pass computes again, in a depth buffer
// of the plugin's own (window depth 1: computed again, 0: the upsample stands).
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    float depth = scene_depth(px);
#if OUTLINE_PASS
    gl_FragDepth = 0.0;
#endif
    if (is_background(depth)) {
        write_result(1.0, -1.0);
        return;
    }
    vec3 p = view_position(vec2(px) + 0.5, depth);
    float z = -p.z;
    vec2 c = vec2(px - u_viewport.xy) / float(u_scale);   // grid pixel i stands at host pixel s * i
    vec2 base = clamp(floor(c), vec2(0.0), vec2(max(u_grid_size - 2, ivec2(0))));
    vec2 f = clamp(c - base, 0.0, 1.0);
    // Gather order: (0, 1), (1, 1), (1, 0), (0, 0) about the centre given.
    uvec4 t = textureGather(u_grid, (base + 1.0) / vec2(textureSize(u_grid, 0)), 0);
    vec4 a = grid_accessibility4(t), d = grid_depth4(t);
    vec4 bilinear = vec4((1.0 - f.x) * f.y, f.x * f.y, f.x * (1.0 - f.y), (1.0 - f.x) * (1.0 - f.y));
    float tolerance = max(0.1 * u_radius, 0.01 * z);
#if OUTLINE_PASS
    if (outline(p, normal_at(px, p), base, d, tolerance)) gl_FragDepth = 1.0;
#endif
    vec4 x = (d - z) / tolerance;
    vec4 similar = max(1.0 - x * x, 0.0);
    vec4 w = bilinear * similar * similar * vec4(greaterThanEqual(d, vec4(0.0)));
    float total = dot(w, vec4(1.0));
    // No grid neighbour on this pixel's surface (a thin edge): the nearest in depth.
    vec4 gap = abs(d - z) + vec4(lessThan(d, vec4(0.0))) * 1e30;
    float m = min(min(gap.x, gap.y), min(gap.z, gap.w));
    float nearest = gap.x == m ? a.x : gap.y == m ? a.y : gap.z == m ? a.z : a.w;
    write_result(total > 1e-4 ? dot(w, a) / total : nearest, z);
}
)";

}  // namespace ssao
