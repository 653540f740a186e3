// How far a secondary ray's origin leaves its surface, and how far short of a light a
// segment ray stops, so that rays neither hit the surface they start on nor the emitter
// they end on, at any coordinate magnitude.
#ifndef ANTUMBRA_REFERENCE_ROBUST_OFFSET_HPP
#define ANTUMBRA_REFERENCE_ROBUST_OFFSET_HPP

namespace antumbra::reference {

// Embree intersects in single precision, in the local frame (world minus the scene's
// reference origin). Its error in the distance to a triangle, and the rounding of our
// double surface point and of the triangle's vertices to float, are all a few float ulps
// of the largest coordinate involved, i.e. proportional to that magnitude, never a fixed
// length (the idea of Waechter & Binder, "A Fast and Robust Method for Avoiding
// Self-Intersection", Ray Tracing Gems ch. 6). So the offset is
//     epsilon = 2^-18 * max(magnitude, 2^-8 * scene_extent)
// where magnitude is the largest absolute local coordinate of the point and of the
// triangle it lies on: 32 to 64 float ulps of that magnitude, well above those few ulps.
// The floor keeps the offset above float noise for points whose triangle happens to sit
// at the local origin, relative to how large the scene's coordinates are.
double surface_offset(double local_magnitude, double scene_extent);

}  // namespace antumbra::reference

#endif
