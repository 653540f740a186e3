// GLSL of the hybrid plugin: the silhouette footprint in light space (the edge map), the
// classification of every pixel into lit / shadowed / unsure from the shadow map, the
// stencil marking of the unsure pixels, and the unsure mask as a debug output.
// docs/hybrid.md gives the argument for why every pixel the map could get wrong is unsure.
#pragma once

namespace antumbra::hybrid::shaders {

// Pixel classes in the class image (r8ui, one texel per viewport pixel).
enum PixelClass : unsigned { kLit = 0, kShadowed = 1, kUnsure = 2 };

// Uniform locations of the edge-footprint program.
enum EdgeUniform : int {
    kClipFromObject = 0,  // mat4, light clip from the instance's object space (double-formed)
    kHalfWidth = 1,       // float, texels: how far around each silhouette edge texels are marked
    kMapResolution = 2,   // int
    kMinW = 3             // float, perspective maps: clip w below which an edge is cut off
};

// Uniform locations of the classification program (besides plugin::kGlslScreenFrame's).
enum ClassifyUniform : int {
    kLightFromClip = 10,  // mat4, light clip (cube maps: light-relative world) from camera clip (formed in double)
    kResolution = 11,     // int, map texels per side
    kMargin = 14,         // float, the classification margin (scales every tolerance)
    kDepthUlpAbs = 15,    // float, the host depth's quantum (fixed point)
    kDepthUlpRel = 16,    // float, the host depth's relative quantum (floating point)
    kTileSize = 17,       // int, pixels
    kTilesX = 18,         // int
    kOutsideIsLit = 19,   // int, 1: outside the map is outside the spot cone (left as the light pass made it)
    kNoMap = 20,          // int, 1: no map for this light: every surface is unsure
    kNearFar = 21,        // vec2, the map's near and far planes (cube maps: near plane, far distance)
    kViewWRow = 22,       // vec4, row 3 of inverse(projection)
    kValidFaces = 23,     // int, cube maps: bit f set where face f was drawn (or holds no caster)
    kCubeStore = 24,      // vec2, cube maps: stored = distance / far * x + y
    kLayer = 25           // int, the cell-bound pass: the cube face (layer) it computes
};

// Texture and buffer units.
enum Unit : int {
    kMapUnit = 2,    // the shadow map's depth (texelFetch)
    kEdgeUnit = 3,   // the edge map (r8)
    kCellsUnit = 4,  // the cell bounds (r32f, texelFetch)
    kClassImage = 0, // image unit of the class image
    kTilesBinding = 0  // SSBO: one uint per screen tile, 1 where a pixel is unsure
};

extern const char* const kEdgeVertex;       // after volumes::shaders::kVolumeCommon
extern const char* const kEdgeFragment;
extern const char* const kLinearDepth;       // the map's linear depth (after the PERSPECTIVE/CUBE/REVERSED defines)
extern const char* const kMapDeclarations;   // the map sampler, MAP_AT/TEXEL_AT, u_resolution (after the defines)
extern const char* const kBlockCurvature;    // after kMapDeclarations and kLinearDepth: a cell's 4x4 block bound
extern const char* const kCellBoundsFragment; // after kBlockCurvature: one fragment per map cell
extern const char* const kClassifyFragment; // after plugin::kGlslScreenFrame, kMapDeclarations, kLinearDepth and
                                            // kBlockCurvature (and shadow::kGlslCubeFaceCoords for CUBE)
extern const char* const kMarkFragment;     // discard unless unsure (the stencil marks the rest)
extern const char* const kMaskFragment;     // debug output: 1 where unsure, 0 elsewhere

}  // namespace antumbra::hybrid::shaders
