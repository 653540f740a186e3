// GLSL of the volumes plugin. Every stage that places volume geometry shares one transform
// (kVolumeCommon) with `invariant gl_Position`, so a cap vertex and the side-quad vertex at
// the same mesh position land on the same clip-space point bit for bit: caps and sides meet
// without cracks, which the stencil count depends on.
#pragma once

namespace antumbra::volumes::shaders {

// Uniform locations shared by the volume programs (explicit, so no lookups per draw).
enum VolumeUniform : int {
    kModelView = 0,         // mat4, camera-relative (view * model formed in double)
    kProjection = 1,        // mat4, the host's projection
    kLight = 2,             // vec4, object space: position (w = 1) or travel direction (w = 0)
    kCapNudge = 3,          // float, NDC depth added to near caps (times w), away from the camera
    kAllFaces = 4,          // uint, 1: every triangle casts (oriented toward the light); 0: light-facing only
    kVerticesPerRecord = 5, // uint, 6 (two triangles per side quad) or 3 (one triangle to a point at infinity)
    kExtrusion = 6,         // float, 0: extrude to infinity; > 0: object-space length of a finite extrusion
    kCount = 7,             // uint, items of a compute dispatch
    kWithCaps = 8,          // uint, per-triangle volumes: emit near and far caps (z-fail)
    kSideDirection = 9      // uint, per-triangle volumes: 0 emits the side quads whose edge runs in
                            // canonical order, 1 the others (drawn in canonical order, swapped ops)
};

// Uniform locations of the full-screen passes (the light pass also has the unlocated
// uniforms of plugin::kGlslScreenFrame, which plugin::ScreenFrame sets).
enum ScreenUniform : int {
    kLightView = 4,    // vec3, light position in view space
    kSpotAxis = 5,     // vec3, spot axis in view space
    kCosSpot = 6,      // float, cosine of the spot half-angle; < -1 = no cone
    kRange = 7,        // float, light range; 0 = unlimited
    kFarNdc = 8        // float, NDC z of the far plane (resolve triangle)
};

// Storage buffer bindings.
enum Binding : int {
    kPositions = 0,   // the mesh's float[3] positions (the library's buffer)
    kIndices = 1,     // the mesh's uint[3] triangles (the library's buffer)
    kTriangles = 2,   // plugin: ids of the non-degenerate triangles
    kFacing = 3,      // plugin: per triangle, 1 when it faces the light
    kEdges = 4,       // the mesh's uvec4 edges (the library's buffer)
    kEdgeFaces = 5,   // the mesh's face references (the library's buffer)
    kCommand = 6,     // plugin: the indirect draw commands of the side quads and caps
    kRecords = 7,     // plugin: one record per side quad: edge << 1 | reversed
    kCapRecordsOut = 7,  // plugin, classify pass: one record per cap triangle
    kCapRecordsIn = 2    // plugin, caps draw: the same records (the slot of the triangle list)
};

extern const char* const kVolumeCommon;       // prepended to every volume stage
extern const char* const kComputeCommon;      // and to compute stages after it (64 per group)
extern const char* const kClassifyCompute;    // facing of every listed triangle, cap records
extern const char* const kSilhouetteCompute;  // multiplicities -> side-quad records
extern const char* const kSidesVertex;        // side quads from records (vertex pulling)
extern const char* const kCapsVertex;         // near caps (instance 0) and far caps (instance 1) from records
extern const char* const kTriangleVertex;     // per-triangle volumes: object positions to the GS
extern const char* const kTriangleGeometry;   // per-triangle volumes: sides and caps of each triangle
extern const char* const kEmptyFragment;      // counting writes no colour
extern const char* const kLightFragment;      // spot cone and range from the host depth (after kGlslScreenFrame)
extern const char* const kResolveVertex;      // full-screen triangle at the far plane
extern const char* const kResolveFragment;    // 0 where the count is not zero

}  // namespace antumbra::volumes::shaders
