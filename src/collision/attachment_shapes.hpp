#pragma once
// Internal: attached objects' exact shapes in the convex form both kernels test them in
// against obstacles and other attachments.
#include "armada/collision/convex.hpp"
#include "simd_robot.hpp"

namespace armada::collision {

// How close two convex shapes may come before convex_overlap calls them in contact; the value
// SimdChecker::kConvexSlack documents.
inline constexpr float kConvexSlack = 5e-5f;

// An attachment's exact shape at its per-lane pose (centre c, axes[k] = local axis k).
inline ConvexLanes convex_of(const ExactShape& e, const Vf* c, const Vf (*axes)[3]) {
  ConvexLanes s;
  for (int k = 0; k < 3; ++k) {
    s.c[k] = c[k];
    for (int i = 0; i < 3; ++i) s.u[i][k] = axes[i][k];
  }
  switch (e.type) {
    case ShapeType::kBox:
      s.axis_bits = 7;
      for (int k = 0; k < 3; ++k) s.e[k] = Vf(e.half[k]);
      break;
    case ShapeType::kSphere:
      s.ball = Vf(e.r);
      s.has_ball = true;
      break;
    case ShapeType::kCylinder:
    case ShapeType::kCapsule:
      s.axis_bits = 4;
      s.e[2] = Vf(e.half[2]);
      s.has_disk = e.type == ShapeType::kCylinder;
      s.has_ball = !s.has_disk;
      (s.has_disk ? s.disk : s.ball) = Vf(e.r);
      break;
  }
  return s;
}
// The same from a pose stored as row-major 3x4 floats (single-configuration kernels).
inline ConvexLanes convex_of(const ExactShape& e, const float* m) {
  const Vf c[3] = {Vf(m[3]), Vf(m[7]), Vf(m[11])};
  Vf axes[3][3];
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) axes[i][k] = Vf(m[k * 4 + i]);
  return convex_of(e, c, axes);
}

}  // namespace armada::collision
