// Accessibility of planes in closed form (docs/accuracy.md, "Ambient occlusion"; derived in
// tests/reference/test_ambient_occlusion.cpp), with the radius r finite.
#pragma once

namespace ssaotest {

// A point of one plane at distance d from a perpendicular plane:
// 1 - (acos a - a sqrt(1 - a^2)) / pi, a = min(1, d / r).
double beside_wall(double d, double r);
// A point of one plane at distances d1, d2 from two planes perpendicular to it and to
// each other (a room's corner): by Nusselt's analogy, 1 - |{x <= -a} u {y <= -b}| / pi
// over the unit disc, a = d1 / r, b = d2 / r. Integrated numerically (exact to 1e-6);
// 1/4 at the corner itself, beside_wall() far from one of the planes.
double in_corner(double d1, double d2, double r);

}  // namespace ssaotest
