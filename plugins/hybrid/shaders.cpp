#include "shaders.hpp"

namespace antumbra::hybrid::shaders {

// One quad per silhouette record of lib/volumes' extraction: the edge's light-space segment
// grown by u_half_width texels on every side (a rectangle holding every point within that
// distance of the segment), so each texel whose centre is that near an edge is marked. A
// perspective map first cuts the edge where it passes behind the light's near region.
const char* const kEdgeVertex = R"(
layout(std430, binding = 0) readonly buffer MeshPositions { float mesh_positions[]; };
layout(std430, binding = 4) readonly buffer MeshEdges { uvec4 mesh_edges[]; };
layout(std430, binding = 7) readonly buffer Records { uint records[]; };
layout(location = 0) uniform mat4 u_clip_from_object;
layout(location = 1) uniform float u_half_width;
layout(location = 2) uniform int u_resolution;
layout(location = 3) uniform float u_min_w;

vec4 clip_of(uint v) {
    vec3 p = vec3(mesh_positions[3u * v], mesh_positions[3u * v + 1u], mesh_positions[3u * v + 2u]);
    return u_clip_from_object * vec4(p, 1.0);
}

// x: -1 at the segment's start, +1 at its end; y: the side.
const vec2 kCorner[6] = vec2[6](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(-1, 1));

void main() {
    uint v = uint(gl_VertexID);
    uvec4 edge = mesh_edges[records[v / 6u] >> 1u];
    vec4 a = clip_of(edge.x), b = clip_of(edge.y);
    if (a.w < u_min_w && b.w < u_min_w) {  // wholly behind the light: a point, no area
        gl_Position = vec4(-2.0, -2.0, 0.0, 1.0);
        return;
    }
    if (a.w < u_min_w) a = mix(a, b, (u_min_w - a.w) / (b.w - a.w));
    if (b.w < u_min_w) b = mix(b, a, (u_min_w - b.w) / (a.w - b.w));
    float half_size = 0.5 * float(u_resolution);
    vec2 ta = a.xy / a.w * half_size, tb = b.xy / b.w * half_size;  // texels from the centre
    vec2 along = tb - ta;
    float len = length(along);
    along = len > 1e-6 ? along / len : vec2(1.0, 0.0);
    vec2 across = vec2(-along.y, along.x);
    vec2 c = kCorner[v % 6u];
    vec2 t = (c.x < 0.0 ? ta : tb) + (along * c.x + across * c.y) * u_half_width;
    gl_Position = vec4(t / half_size, 0.0, 1.0);
}
)";

const char* const kEdgeFragment = R"(
layout(location = 0) out vec4 o_edge;
void main() { o_edge = vec4(1.0); }
)";

// The map's depth on the linear scale every tolerance is stated on (after the program's
// PERSPECTIVE, CUBE and REVERSED defines and, for CUBE, before u_cube_store is used). Shared
// by the cell-bound pass and the classification, so both read a texel as the same number.
const char* const kLinearDepth = R"(
layout(location = 21) uniform vec2 u_near_far;  // the map's near and far planes (perspective)
#if CUBE
layout(location = 24) uniform vec2 u_cube_store;  // stored = distance / far * x + y
#endif
// Map depth as distance from the light over the far distance (perspective), or as the
// fraction of the depth range towards far (orthographic): one linear scale, 0 at the
// light's side, on which every tolerance below is stated. A perspective map's window depth
// crowds near 0 (reversed) or 1, where absolute tolerances would swallow whole distances.
// PERSPECTIVE and REVERSED are compile-time (one program per map projection): a CPU
// rasterizer runs both sides of a branch.
float linear_depth(float z) {
#if CUBE
    return (z - u_cube_store.y) / u_cube_store.x;
#elif PERSPECTIVE
    float n = u_near_far.x, f = u_near_far.y;
#if REVERSED
    return n / (z * (f - n) + n);
#else
    return n / (f - z * (f - n));
#endif
#else
#if REVERSED
    return 1.0 - z;
#else
    return z;
#endif
#endif
}

)";

// The curvature bound of the 4x4 texel block (i0-1, j0-1) .. (i0+2, j0+2) around the cell
// whose corners are texel centres (i0, j0) .. (i0+1, j0+1): the largest second difference on
// the linear scale along its rows and columns, and the cell's cross term (docs/hybrid.md,
// point 4). Read in four gathers of 2x2: a gather at the corner shared by texels (i, j) ..
// (i+1, j+1) returns them as (i, j+1), (i+1, j+1), (i+1, j), (i, j). After kLinearDepth,
// with MAP_AT(uv) the map's coordinates (a cube face: its layer).
const char* const kBlockCurvature = R"(
float block_curvature(ivec2 i0, int layer) {
    float z[16];
    vec2 inv = vec2(1.0 / float(u_resolution));
    for (int gj = 0; gj < 2; ++gj) {
        for (int gi = 0; gi < 2; ++gi) {
            vec4 g = textureGather(u_map, MAP_AT(vec2(i0 + ivec2(2 * gi, 2 * gj)) * inv));
            int base = (2 * gj) * 4 + 2 * gi;
            z[base] = linear_depth(g.w);
            z[base + 1] = linear_depth(g.z);
            z[base + 4] = linear_depth(g.x);
            z[base + 5] = linear_depth(g.y);
        }
    }
    float curvature = abs(z[10] - z[6] - z[9] + z[5]);
    for (int k = 0; k < 4; ++k) {
        for (int m = 1; m < 3; ++m) {
            curvature = max(curvature, abs(z[k * 4 + m - 1] - 2.0 * z[k * 4 + m] + z[k * 4 + m + 1]));
            curvature = max(curvature, abs(z[(m - 1) * 4 + k] - 2.0 * z[m * 4 + k] + z[(m + 1) * 4 + k]));
        }
    }
    return curvature;
}
)";

// The map's declarations for the cell-bound pass and the classification.
const char* const kMapDeclarations = R"(
#if CUBE
layout(binding = 2) uniform sampler2DArray u_map;
#define MAP_AT(uv) vec3(uv, float(layer))
#define TEXEL_AT(t) ivec3(t, layer)
#else
layout(binding = 2) uniform sampler2D u_map;
#define MAP_AT(uv) (uv)
#define TEXEL_AT(t) (t)
#endif
layout(location = 11) uniform int u_resolution;
)";

// One fragment per map cell (drawn into the cell-bound texture, a cube face's layer at a
// time): block_curvature of the cell, the bound the classification would form per pixel,
// formed once per map (docs/hybrid.md, "The cell bounds"). A fragment pass, not a compute
// pass: llvmpipe runs fragments in its tiled SIMD path, a 16-texel compute loop (with or
// without shared memory) measured 2-4x slower. Border cells read clamped texels; the
// classification never trusts a block that leaves the map.
const char* const kCellBoundsFragment = R"(
layout(location = 25) uniform int u_layer;
layout(location = 0) out vec4 o_bound;
void main() {
    int layer = u_layer;
    o_bound = vec4(block_curvature(ivec2(gl_FragCoord.xy), layer));
}
)";

// The classification (docs/hybrid.md, "Why the unsure set is enough"). A pixel's surface
// point P lands in the map at texel position uv and depth d. Unless a silhouette edge of a
// caster passes within reach of uv (the edge map), the map's first surface is one
// continuous sheet over the 2x2 texel centres around uv, so its depth at uv is their
// bilinear value zp up to the interpolation error, which the block's second differences
// bound. P is shadowed when it lies behind zp by more than every uncertainty (tol), lit
// when in front by more, lit when it is that surface itself (within tol and the sheet
// smooth), and unsure otherwise: near silhouettes, off the map, where the host depth's
// quantum moves P by a texel's fraction, and in creases and contacts (the bias zones).
const char* const kClassifyFragment = R"(
// The depth test (background pixels fail it) runs before the shader, despite its stores.
layout(early_fragment_tests) in;

// CUBE: a point light's cube map, read face by face as a 2D array (layer = face), its
// values distance / far; otherwise one 2D map (PERSPECTIVE: a spot's, else orthographic).
#if CUBE
layout(binding = 3) uniform sampler2DArray u_edges;
layout(binding = 4) uniform sampler2DArray u_cells;
layout(location = 23) uniform int u_valid_faces;  // bit f: face f's map and edge map hold every caster
#else
layout(binding = 3) uniform sampler2D u_edges;
layout(binding = 4) uniform sampler2D u_cells;
#endif
layout(r8ui, binding = 0) uniform writeonly uimage2D u_class;
layout(std430, binding = 0) buffer Tiles { uint tiles[]; };
layout(location = 10) uniform mat4 u_light_from_clip;
layout(location = 22) uniform vec4 u_view_w_row;  // row 3 of inverse(projection): camera-view w of (ndc, 1)
layout(location = 14) uniform float u_margin;
layout(location = 15) uniform float u_depth_ulp_abs;
layout(location = 16) uniform float u_depth_ulp_rel;
layout(location = 17) uniform int u_tile_size;
layout(location = 18) uniform int u_tiles_x;
layout(location = 19) uniform int u_outside_is_lit;
layout(location = 20) uniform int u_no_map;
layout(location = 0) out vec4 o_visibility;

const uint kLit = 0u, kShadowed = 1u, kUnsure = 2u;
// Float rounding of a map depth and of P's light depth, plus the map pass's polygon offset
// (2 units of a float depth buffer): all below 1e-6 of the [0, 1] depth range.
const float kDepthEps = 1e-6;
// Depth (in map units) within which two smooth sheets count as one surface: contact the
// reference cannot resolve either (docs/hybrid.md, "Limits").
const float kCoincident = 2e-5;

// A pixel's point in the map from its window position and depth in one product:
// u_light_from_clip is the light's clip from the camera's clip (formed in double on the
// CPU), so light clip = M * (ndc, 1) up to a common factor, which the division removes.
// The camera-view w (row 3 of inverse(projection)) tells whether the point lies on the
// light's side of a perspective map (the factor's sign). Per-pixel arithmetic is what a
// CPU rasterizer pays for most (docs/hybrid.md, "Cost"): one matrix, not four.
vec4 clip_of(vec2 window_xy, float depth) {
    vec2 ndc = (window_xy - vec2(u_viewport.xy)) / vec2(u_viewport.zw) * 2.0 - 1.0;
    float z = u_depth_zero_to_one != 0 ? depth : depth * 2.0 - 1.0;
    return vec4(ndc, z, 1.0);
}

uint classify(ivec2 px, float depth) {
    if (is_background(depth)) return kLit;
    if (u_no_map != 0) return kUnsure;
    vec4 n = clip_of(vec2(px) + 0.5, depth);
    // Where P can be, given the host depth's quantum: the texel's projected size decides.
    // (First order: the step to depth + quantum, taken both ways; a window-depth step moves
    // clip z by it, or twice it for a [-1, 1] depth range.)
    float ulp = (u_depth_ulp_abs + u_depth_ulp_rel * abs(depth)) * (u_depth_zero_to_one != 0 ? 1.0 : 2.0);
    float half_res = 0.5 * float(u_resolution);
    int layer = 0;
    vec2 l_uv, h_uv;    // P and P moved by the quantum, in texels of the map (of P's face)
    float p_depth;      // P's depth on the linear scale
    float depth_shift;  // how far the quantum moves it there
#if CUBE
    // u_light_from_clip: the light-relative world position from the camera's clip. P's face
    // is its major axis; a 4x4 block that leaves the face (below) makes P unsure, so the
    // face is one perspective map like a spot's, seams and corners left to the volumes.
    vec4 q = u_light_from_clip * n, q_hi = q + ulp * u_light_from_clip[2];
    vec3 p = q.xyz / q.w, p_hi = q_hi.xyz / q_hi.w;
    layer = cube_face_of(p);
    if (((u_valid_faces >> layer) & 1) == 0) return kUnsure;
    vec3 fc = cube_face_coords(p, layer), fh = cube_face_coords(p_hi, layer);
    // The near plane clips: a point nearer the light along the face's axis is not in the
    // map, nor is anything between it and the light. (The fit puts the plane at half the
    // nearest instance's distance, or at the float limit when the light is inside an
    // instance's bounds; docs/hybrid.md, "Limits".)
    if (!(fc.z > 1.01 * u_near_far.x) || !(fh.z > 1.01 * u_near_far.x)) return kUnsure;
    l_uv = (fc.xy / fc.z + 1.0) * half_res;
    h_uv = (fh.xy / fh.z + 1.0) * half_res;
    p_depth = length(p) / u_near_far.y;
    depth_shift = 1.01 * abs(length(p_hi) - length(p)) / u_near_far.y;
    if (!(p_depth <= 1.0)) return kUnsure;  // beyond the far distance (or not a number)
#else
    vec4 c = u_light_from_clip * n;
    float view_w = dot(u_view_w_row, n);
    vec4 c_hi = c + ulp * u_light_from_clip[2];
    float w_hi = view_w + ulp * u_view_w_row.z;
    if (PERSPECTIVE != 0 && !(c.w * view_w > 0.0)) return u_outside_is_lit != 0 ? kLit : kUnsure;
    if (PERSPECTIVE != 0 && !(c_hi.w * w_hi > 0.0)) return kUnsure;
    vec3 l = c.xyz / c.w, h = c_hi.xyz / c_hi.w;
    l_uv = (l.xy + 1.0) * half_res;
    h_uv = (h.xy + 1.0) * half_res;
    float l_d = l.z;  // GL_ZERO_TO_ONE clip depth: the window depth the map stores
    p_depth = linear_depth(l_d);
    depth_shift = 1.01 * abs(linear_depth(h.z) - p_depth);
#endif
    float shift = 1.01 * length(h_uv - l_uv);

    vec2 t = l_uv - 0.5;
    ivec2 i0 = ivec2(floor(t));
    vec2 f = t - vec2(i0);
    if (any(lessThan(i0, ivec2(1))) || any(greaterThan(i0, ivec2(u_resolution - 3))))
        return u_outside_is_lit != 0 ? kLit : kUnsure;
#if !CUBE
    if (!(l_d >= 0.0 && l_d <= 1.0)) return kUnsure;
#endif
    if (shift > 0.25) return kUnsure;
    if (texelFetch(u_edges, TEXEL_AT(ivec2(floor(l_uv))), 0).r > 0.0) return kUnsure;

    // The cell's four texel centres (i0, j0) .. (i0+1, j0+1) in one gather at their shared
    // corner (returned as (i, j+1), (i+1, j+1), (i+1, j), (i, j)), and the curvature bound of
    // the 4x4 block around them: precomputed per cell once the map is reused (CELL_BOUNDS),
    // else formed here from the block's 16 texels (a map drawn for this call only).
    vec4 g = textureGather(u_map, MAP_AT(vec2(i0 + 1) / float(u_resolution)));
    float z00 = linear_depth(g.w), z10 = linear_depth(g.z), z01 = linear_depth(g.x), z11 = linear_depth(g.y);
#if CELL_BOUNDS
    float curvature = texelFetch(u_cells, TEXEL_AT(i0), 0).r;
#else
    float curvature = block_curvature(i0, layer);
#endif
    float zp = mix(mix(z00, z10, f.x), mix(z01, z11, f.x), f.y);
    float slope = length(vec2(z10 - z00 + z11 - z01, z01 - z00 + z11 - z10) * 0.5);
    float tol = u_margin * (2.0 * depth_shift + curvature + slope * (shift + 0.01) + kDepthEps);
    float behind = p_depth - zp;  // > 0: P lies behind the first surface
    if (behind > tol) return kShadowed;
    if (behind < -tol) return kLit;
    // P is on the first surface, unless that surface creases here (a contact or a crossing
    // of two sheets, where the one in front of P may be the other).
    if (curvature <= u_margin * (0.05 * slope + 2.0 * depth_shift + kDepthEps + kCoincident)) return kLit;
    return kUnsure;
}

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    ivec2 local = px - u_viewport.xy;
    uint c = classify(px, scene_depth(px));
    imageStore(u_class, local, uvec4(c));
    if (c == kUnsure) tiles[(local.y / u_tile_size) * u_tiles_x + local.x / u_tile_size] = 1u;
    if (c != kShadowed) discard;  // lit and unsure keep what the light pass wrote
    o_visibility = vec4(0.0);
}
)";

const char* const kMarkFragment = R"(
layout(r8ui, binding = 0) uniform readonly uimage2D u_class;
layout(location = 0) uniform ivec2 u_origin;  // the viewport's corner
void main() {
    if (imageLoad(u_class, ivec2(gl_FragCoord.xy) - u_origin).r != 2u) discard;
}
)";

const char* const kMaskFragment = R"(
layout(r8ui, binding = 0) uniform readonly uimage2D u_class;
layout(location = 0) uniform ivec2 u_origin;
layout(location = 0) out vec4 o_mask;
void main() {
    o_mask = vec4(imageLoad(u_class, ivec2(gl_FragCoord.xy) - u_origin).r == 2u ? 1.0 : 0.0);
}
)";

}  // namespace antumbra::hybrid::shaders
