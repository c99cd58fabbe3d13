#pragma once
// Convex shape against convex shape, lane-wise: attached objects against obstacles and against
// each other, where neither side is made of spheres.
//
// Every shape we hold is a Minkowski sum: a core box (half extents e along axes u; a segment
// for cylinders and capsules, a point for spheres) plus a disk perpendicular to u[2]
// (cylinders) plus a ball (spheres, capsules). That gives one support function and one
// closest-point projection for all four kinds, with no per-lane branches.
//
// The test is a separating-axis search. An axis n separates A and B when the gap between their
// projections, |n.(cB - cA)| - rhoA(n) - rhoB(n), is positive; any such axis proves the shapes
// apart, so the test can only err towards contact. Candidates: the shapes' own axes and their
// cross products (exact for two boxes and for a cylinder's side against a box edge), then the
// directions between the points that alternating projections onto A and B produce. Those
// points converge to a closest pair, so the direction converges to the best axis; and since
// they lie in A and B, their distance bounds the true distance from above. Where the nearest
// point of a cylinder is on its rim, the projections crawl; a search along each rim circle finds
// it directly. A lane stops when an axis separates (free) or when its pair of points is within
// `slack` (contact: the shapes are at most `slack` apart). A lane still open after the
// iteration cap counts as contact.
#include "armada/collision/primitives.hpp"

namespace armada::collision {

struct ConvexLanes {
  Vf c[3];
  Vf u[3][3];          // u[i]: local axis i, unit; read only where axis_bits has bit i
  Vf e[3];             // core half extents along u (the same)
  Vf disk = Vf(0.0f);  // disk radius, perpendicular to u[2]
  Vf ball = Vf(0.0f);  // ball radius
  // Uniform over the lanes: which axes carry extent, whether the disk and ball terms exist.
  int axis_bits = 0;
  bool has_disk = false, has_ball = false;
};

// Lanes of `active` in which a and b touch or come within `slack` of touching; every other
// lane of `active` is apart (but for the rare pair the search leaves open at its iteration
// cap, which counts as contact).
simd::LaneBits convex_overlap(const ConvexLanes& a, const ConvexLanes& b, float slack,
                              simd::LaneBits active);

// Shapes in the frame of the obstacle cache, broadcast over the lanes.
inline ConvexLanes convex_of(const BoxObstacle& o) {
  ConvexLanes s;
  s.c[0] = Vf(o.cx);
  s.c[1] = Vf(o.cy);
  s.c[2] = Vf(o.cz);
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) s.u[i][k] = Vf(o.axes[i][k]);
    s.e[i] = Vf(o.half[i]);
  }
  s.axis_bits = 7;
  return s;
}
inline ConvexLanes convex_of(const SphereObstacle& o) {
  ConvexLanes s;
  s.c[0] = Vf(o.x);
  s.c[1] = Vf(o.y);
  s.c[2] = Vf(o.z);
  s.ball = Vf(o.r);
  s.has_ball = true;
  return s;
}
// Cylinders (disk) and capsules (ball) share the axis layout.
inline ConvexLanes convex_of(const AxisObstacle& o, bool cylinder) {
  ConvexLanes s;
  s.c[0] = Vf(o.cx);
  s.c[1] = Vf(o.cy);
  s.c[2] = Vf(o.cz);
  s.u[2][0] = Vf(o.ax);
  s.u[2][1] = Vf(o.ay);
  s.u[2][2] = Vf(o.az);
  s.e[2] = Vf(o.half_length);
  s.axis_bits = 4;
  s.has_disk = cylinder;
  s.has_ball = !cylinder;
  (cylinder ? s.disk : s.ball) = Vf(o.r);
  return s;
}

}  // namespace armada::collision
