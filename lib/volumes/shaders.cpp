#include "volumes/shaders.hpp"

namespace antumbra::volumes::shaders {

const char* const kVolumeCommon = R"(
layout(std430, binding = 0) readonly buffer MeshPositions { float mesh_positions[]; };
layout(location = 0) uniform mat4 u_model_view;
layout(location = 1) uniform mat4 u_projection;
layout(location = 2) uniform vec4 u_light;
layout(location = 3) uniform float u_cap_nudge;
layout(location = 4) uniform uint u_all_faces;
layout(location = 5) uniform uint u_vertices_per_record;
layout(location = 6) uniform float u_extrusion;
layout(location = 7) uniform uint u_count;
layout(location = 8) uniform uint u_with_caps;
layout(location = 9) uniform uint u_side_direction;

vec3 mesh_position(uint v) {
    return vec3(mesh_positions[3u * v], mesh_positions[3u * v + 1u], mesh_positions[3u * v + 2u]);
}

// The host's own order of operations (camera-relative model-view first), so volume depths
// match the host depth of the same surfaces as closely as float allows.
vec4 to_clip(vec4 p) { return u_projection * (u_model_view * p); }

bool light_is_directional() { return u_light.w == 0.0; }
// Directional light and infinite extrusion: every vertex goes to the same point at infinity,
// side quads collapse to one triangle and far caps to nothing.
bool extrudes_to_one_point() { return light_is_directional() && u_extrusion == 0.0; }

// A vertex pushed away from the light: the point at infinity in that direction (w = 0), or
// for hosts without a perspective projection a point beyond the whole scene.
vec4 extruded(vec3 p) {
    vec3 away = light_is_directional() ? u_light.xyz : p - u_light.xyz;
    if (u_extrusion > 0.0) return vec4(p + normalize(away) * u_extrusion, 1.0);
    return vec4(away, 0.0);
}

bool faces_light(vec3 a, vec3 b, vec3 c) {
    vec3 to_light = light_is_directional() ? -u_light.xyz : u_light.xyz - a;
    return dot(cross(b - a, c - a), to_light) > 0.0;
}

// Near caps are pushed a little away from the camera: a visible point never lies behind a
// caster's own surface (the caster is in the host depth), so the push can only decide ties
// between a cap and the surface it was made from, and it decides them for "lit".
vec4 near_cap(vec4 clip) {
    clip.z += u_cap_nudge * clip.w;
    return clip;
}

// Corners of the side quad over an edge lo -> hi (kForward) or hi -> lo (kReverse), as
// 0 = lo, 1 = hi, 2 = lo extruded, 3 = hi extruded. Both directions split the quad along the
// same diagonal (hi, lo extruded) and reverse a triangle by swapping its last two corners.
// A silhouette record draws one of them per edge, so nothing has to cancel it; per-triangle
// volumes, where opposite quads of one edge must cancel pixel for pixel, draw both of a pair
// in kForward's order instead (kTriangleGeometry's `side` says why swapping is not enough).
const uint kForward[6] = uint[6](1u, 0u, 2u, 1u, 2u, 3u);
const uint kReverse[6] = uint[6](1u, 2u, 0u, 1u, 3u, 2u);
)";

const char* const kComputeCommon = R"(
layout(local_size_x = 64) in;
// Dispatches wider than the 65535-group limit are spread over y.
uint invocation_index() {
    return gl_GlobalInvocationID.x + gl_GlobalInvocationID.y * gl_NumWorkGroups.x * 64u;
}
)";

const char* const kClassifyCompute = R"(
layout(std430, binding = 1) readonly buffer MeshIndices { uint mesh_indices[]; };
layout(std430, binding = 2) readonly buffer Triangles { uint triangles[]; };
layout(std430, binding = 3) writeonly buffer Facing { uint facing[]; };
// Three DrawArraysIndirectCommand: side quads (6 and 3 vertices per record) and caps.
layout(std430, binding = 6) buffer Commands { uint commands[12]; };
layout(std430, binding = 7) writeonly buffer CapRecords { uint cap_records[]; };

// Once per triangle and light, so every edge and every cap sees the same answer. The
// triangles that cast are listed as caps (z-fail draws them): triangle << 1 | 1 when its
// stored winding faces away from the light.
void main() {
    uint j = invocation_index();
    if (j >= u_count) return;
    uint t = triangles[j];
    vec3 a = mesh_position(mesh_indices[3u * t]);
    vec3 b = mesh_position(mesh_indices[3u * t + 1u]);
    vec3 c = mesh_position(mesh_indices[3u * t + 2u]);
    bool lit = faces_light(a, b, c);
    facing[t] = lit ? 1u : 0u;
    if (!lit && u_all_faces == 0u) return;
    uint slot = atomicAdd(commands[8], 3u) / 3u;
    cap_records[slot] = (t << 1u) | (lit ? 0u : 1u);
}
)";

const char* const kSilhouetteCompute = R"(
layout(std430, binding = 3) readonly buffer Facing { uint facing[]; };
layout(std430, binding = 4) readonly buffer MeshEdges { uvec4 mesh_edges[]; };
layout(std430, binding = 5) readonly buffer MeshEdgeFaces { uint mesh_edge_faces[]; };
// Two DrawArraysIndirectCommand over the same records: 6 and 3 vertices per record.
layout(std430, binding = 6) buffer Commands {
    uint six_vertex_count;
    uint six_instance_count;
    uint six_first_vertex;
    uint six_base_instance;
    uint three_vertex_count;
    uint three_instance_count;
    uint three_first_vertex;
    uint three_base_instance;
};
layout(std430, binding = 7) writeonly buffer Records { uint records[]; };

// The multiplicity of an edge is how many times the volumes' boundary runs over it once
// the side quads of neighbouring triangles have cancelled: the sum over the triangles on
// it of +1 when the (light-oriented) triangle runs a -> b and -1 when it runs b -> a.
void main() {
    uint e = invocation_index();
    if (e >= u_count) return;
    uvec4 edge = mesh_edges[e];
    int multiplicity = 0;
    for (uint k = 0u; k < edge.w; ++k) {
        uint ref = mesh_edge_faces[edge.z + k];
        int along = (ref & 1u) != 0u ? -1 : 1;
        bool lit = facing[ref >> 1u] != 0u;
        if (u_all_faces != 0u)
            multiplicity += lit ? along : -along;  // back-facing triangles cast reversed
        else if (lit)
            multiplicity += along;
    }
    if (multiplicity == 0) return;
    uint copies = uint(abs(multiplicity));
    uint first = atomicAdd(six_vertex_count, copies * 6u) / 6u;
    atomicAdd(three_vertex_count, copies * 3u);
    uint record = (e << 1u) | (multiplicity < 0 ? 1u : 0u);
    for (uint i = 0u; i < copies; ++i) records[first + i] = record;
}
)";

const char* const kSidesVertex = R"(
layout(std430, binding = 4) readonly buffer MeshEdges { uvec4 mesh_edges[]; };
layout(std430, binding = 7) readonly buffer Records { uint records[]; };
invariant gl_Position;

void main() {
    uint v = uint(gl_VertexID);
    uint record = records[v / u_vertices_per_record];
    uint corner = v % u_vertices_per_record;
    uvec4 edge = mesh_edges[record >> 1u];
    uint which = (record & 1u) != 0u ? kReverse[corner] : kForward[corner];
    vec3 p = mesh_position((which & 1u) != 0u ? edge.y : edge.x);
    gl_Position = to_clip(which >= 2u ? extruded(p) : vec4(p, 1.0));
}
)";

const char* const kCapsVertex = R"(
layout(std430, binding = 1) readonly buffer MeshIndices { uint mesh_indices[]; };
layout(std430, binding = 2) readonly buffer CapRecords { uint cap_records[]; };
invariant gl_Position;

void main() {
    uint v = uint(gl_VertexID);
    uint record = cap_records[v / 3u];
    uint t = record >> 1u;
    uint k = v % 3u;
    bool stored_faces_away = (record & 1u) != 0u;
    // A triangle's volume is capped by the triangle facing the light (near, instance 0) and
    // by its extrusion facing away (far, instance 1): swap two corners where the stored
    // winding is the other one.
    bool far_cap = gl_InstanceID == 1;
    if (stored_faces_away != far_cap && k != 0u) k = 3u - k;
    vec3 p = mesh_position(mesh_indices[3u * t + k]);
    gl_Position = far_cap ? to_clip(extruded(p)) : near_cap(to_clip(vec4(p, 1.0)));
}
)";

const char* const kTriangleVertex = R"(
layout(std430, binding = 1) readonly buffer MeshIndices { uint mesh_indices[]; };
layout(std430, binding = 2) readonly buffer Triangles { uint triangles[]; };
out vec3 v_object;

void main() {
    uint v = uint(gl_VertexID);
    v_object = mesh_position(mesh_indices[3u * triangles[v / 3u] + v % 3u]);
}
)";

const char* const kTriangleGeometry = R"(
layout(triangles) in;
layout(triangle_strip, max_vertices = 24) out;  // 3 side quads of 2 triangles + near and far cap
in vec3 v_object[];
invariant gl_Position;

void emit(vec4 p) {
    gl_Position = p;
    EmitVertex();
}

// Lexicographic order of positions: the same on both triangles of a shared edge, so both
// name its corners lo and hi alike.
bool before(vec3 a, vec3 b) {
    if (a.x != b.x) return a.x < b.x;
    if (a.y != b.y) return a.y < b.y;
    return a.z < b.z;
}

void triangle(vec4 a, vec4 b, vec4 c) {
    emit(a);
    emit(b);
    emit(c);
    EndPrimitive();
}

// The side quad over the directed edge x -> y of a light-oriented triangle. The two triangles
// on an interior edge give it in opposite directions, and their quads must cancel on every
// pixel, also where a surface passes through them (every side quad starts on its surface, and
// near a grazing light it lies within depth precision of the receiver for its whole length).
// Swapping corners to reverse a quad is not enough for that: clipping (the far corners are at
// w = 0) and triangle setup run their arithmetic in vertex order, so a reversed primitive can
// get other clipped vertices, another fan and other rounding of its depth plane, and the pair
// leaves dotted lines of +-1 counts. So every quad is emitted in one canonical order, corners
// lo, hi (kForward of the common code), and only the draw decides its sign: u_side_direction 0
// draws the quads whose edge runs lo -> hi with the counting operations, 1 draws those running
// hi -> lo with front and back operations swapped (VolumeRenderer::draw). Both quads of a pair
// are then the same primitive with the same corners in the same order, rasterized identically.
void side(vec3 x, vec4 x_clip, vec4 x_far, vec3 y, vec4 y_clip, vec4 y_far) {
    bool forward = before(x, y);
    if (forward != (u_side_direction == 0u)) return;
    vec4 lo = forward ? x_clip : y_clip, hi = forward ? y_clip : x_clip;
    vec4 lo_far = forward ? x_far : y_far, hi_far = forward ? y_far : x_far;
    triangle(hi, lo, lo_far);
    if (!extrudes_to_one_point()) triangle(hi, lo_far, hi_far);
}

void main() {
    vec3 p0 = v_object[0], p1 = v_object[1], p2 = v_object[2];
    bool lit = faces_light(p0, p1, p2);
    if (!lit && u_all_faces == 0u) return;
    if (!lit) { vec3 s = p1; p1 = p2; p2 = s; }  // back-facing triangles cast reversed
    // Each position is transformed once, so every primitive emitted from it shares it exactly.
    vec4 c0 = to_clip(vec4(p0, 1.0)), c1 = to_clip(vec4(p1, 1.0)), c2 = to_clip(vec4(p2, 1.0));
    vec4 f0 = to_clip(extruded(p0)), f1 = to_clip(extruded(p1)), f2 = to_clip(extruded(p2));
    side(p0, c0, f0, p1, c1, f1);
    side(p1, c1, f1, p2, c2, f2);
    side(p2, c2, f2, p0, c0, f0);
    if (u_with_caps == 0u || u_side_direction != 0u) return;
    triangle(near_cap(c0), near_cap(c1), near_cap(c2));
    if (!extrudes_to_one_point()) triangle(f0, f2, f1);
}
)";

const char* const kEmptyFragment = R"(
void main() {}
)";

const char* const kLightFragment = R"(
layout(location = 4) uniform vec3 u_light_view;
layout(location = 5) uniform vec3 u_spot_axis;
layout(location = 6) uniform float u_cos_spot;
layout(location = 7) uniform float u_range;
layout(location = 0) out vec4 o_visibility;

// Where the light reaches at all (range, spot cone); the volumes decide the rest. The host's
// depth and the view-space position come from plugin::kGlslScreenFrame, prepended.
void main() {
    float depth = scene_depth(ivec2(gl_FragCoord.xy));
    if (is_background(depth)) {
        o_visibility = vec4(1.0);
        return;
    }
    vec3 from_light = view_position(gl_FragCoord.xy, depth) - u_light_view;
    float lit = 1.0;
    if (u_range > 0.0 && dot(from_light, from_light) > u_range * u_range) lit = 0.0;
    if (u_cos_spot >= -1.0 && dot(from_light, u_spot_axis) < u_cos_spot * length(from_light)) lit = 0.0;
    o_visibility = vec4(lit);
}
)";

const char* const kResolveVertex = R"(
layout(location = 8) uniform float u_far_ndc;

// The full-screen triangle on the far plane: with the depth test it reaches exactly the
// pixels where the host drew something (background pixels keep visibility 1).
void main() {
    vec2 p = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);
    gl_Position = vec4(p, u_far_ndc, 1.0);
}
)";

const char* const kResolveFragment = R"(
layout(location = 0) out vec4 o_visibility;
void main() { o_visibility = vec4(0.0); }
)";

}  // namespace antumbra::volumes::shaders
