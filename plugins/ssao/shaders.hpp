// The GLSL of the ssao plugin's passes, each appended to lib/shadow's kGlslScreenFrame
// (host depth, view-space positions, normals, noise) and kGridTexel (the AO grid's packed
// texel, and where a pass writes: the grid with GRID_OUTPUT 1, else the host's output):
//
//   kOcclusionPass  occlusion on the AO grid (full or half resolution): one of the four
//                   methods with one of the four halo treatments, chosen by the defines
//                   METHOD (0 crytek, 1 hemisphere, 2 thesis_disc, 3 horizon) and HALO
//                   (0 none, 1 attenuate, 2 range_discard, 3 two_layer). Writes
//                   accessibility and view depth per grid pixel.
//   kBlurPass       the depth-aware bilateral blur on the AO grid, in one 2D pass.
//   kResolvePass    the half-resolution grid brought to the host's pixels: bilinear
//                   weights times depth similarity. With OUTLINE_PASS 1 it also marks the
//                   pixels whose grid pixels lie off their surface, which the occlusion
//                   pass then computes again at full resolution (the outline pass).
//   kReceiverNormal normal_at(): the receiver's normal (HOST_NORMALS 1: the host's, else
//                   reconstructed), for the occlusion pass and the marking resolve.
//
// The design and the reasons behind each choice: docs/ssao.md.
#pragma once

namespace ssao {

extern const char* const kGridTexel;
extern const char* const kReceiverNormal;
extern const char* const kOcclusionPass;
extern const char* const kBlurPass;
extern const char* const kResolvePass;

// Texture units, after kGlslScreenFrame's 0 (depth) and 1 (normals).
constexpr int kUnitSecondLayer = 2;
constexpr int kUnitGrid = 3;
// The outline pass averages several turns of the pattern at each pixel it computes again,
// standing in for the blur or quad filter of the grid pixels around it: enough turns for
// about this many samples a pixel, at most kMaxOutlineRotations. The disc needs fewer than
// horizon, whose few slices scatter more (halo scene, corner, 16 samples, blur 2, two
// turns instead of four: disc 0.0256 -> 0.0262, horizon 0.0371 -> 0.0399); past them more
// turns cost the pass's time and buy nothing (docs/ssao.md, "Session 6").
constexpr int kOutlineSamplesDisc = 32;
constexpr int kOutlineSamplesHorizon = 64;
constexpr int kMaxOutlineRotations = 4;
// The most samples a kernel holds (the `samples` parameter's maximum).
constexpr int kMaxSamples = 64;

}  // namespace ssao
