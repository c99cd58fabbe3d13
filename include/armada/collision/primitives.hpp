#pragma once
// Sphere-versus-primitive overlap tests, lane-wise. The robot side is always a batch of sphere
// centres (one per lane); the obstacle side is one primitive given in the same frame, stored
// as plain floats and broadcast. Each test is exact for its primitive and returns the lanes in
// contact (touching counts as contact). No branches: lanes are the unit of thought.
#include "armada/simd/vector.hpp"

namespace armada::collision {

using simd::Mask;
using simd::Vf;

struct SphereBatch {
  Vf x, y, z;
  Vf r;
};

// Obstacles in a robot's base frame, laid out for broadcasting.
struct SphereObstacle {
  float x, y, z, r;
};
struct BoxObstacle {
  float cx, cy, cz;
  float axes[3][3];  // rows: the box's local x, y, z axes in the frame
  float half[3];
};
// Cylinders and capsules: centre, unit axis, half length along it, radius.
struct AxisObstacle {
  float cx, cy, cz;
  float ax, ay, az;
  float half_length, r;
};

inline Vf squared(Vf v) { return v * v; }

inline Mask sphere_sphere(const SphereBatch& s, Vf x, Vf y, Vf z, Vf r) {
  const Vf d2 = fma(s.x - x, s.x - x, fma(s.y - y, s.y - y, squared(s.z - z)));
  return d2 <= squared(s.r + r);
}

inline Mask sphere_vs(const SphereBatch& s, const SphereObstacle& o) {
  return sphere_sphere(s, Vf(o.x), Vf(o.y), Vf(o.z), Vf(o.r));
}

// Distance from the centre to the box (zero inside), compared with the radius.
inline Mask sphere_vs(const SphereBatch& s, const BoxObstacle& b) {
  const Vf dx = s.x - Vf(b.cx), dy = s.y - Vf(b.cy), dz = s.z - Vf(b.cz);
  Vf d2(0.0f);
  for (int i = 0; i < 3; ++i) {
    const Vf local = fma(dx, Vf(b.axes[i][0]), fma(dy, Vf(b.axes[i][1]), dz * Vf(b.axes[i][2])));
    const Vf outside = max(abs(local) - Vf(b.half[i]), Vf(0.0f));
    d2 = fma(outside, outside, d2);
  }
  return d2 <= squared(s.r);
}

// Solid cylinder: radial and axial excess combine as the distance to the nearest rim or face.
inline Mask sphere_vs_cylinder(const SphereBatch& s, const AxisObstacle& c) {
  const Vf dx = s.x - Vf(c.cx), dy = s.y - Vf(c.cy), dz = s.z - Vf(c.cz);
  const Vf along = fma(dx, Vf(c.ax), fma(dy, Vf(c.ay), dz * Vf(c.az)));
  const Vf ex = fnma(along, Vf(c.ax), dx), ey = fnma(along, Vf(c.ay), dy),
           ez = fnma(along, Vf(c.az), dz);
  const Vf radial_out = max(sqrt(fma(ex, ex, fma(ey, ey, ez * ez))) - Vf(c.r), Vf(0.0f));
  const Vf axial_out = max(abs(along) - Vf(c.half_length), Vf(0.0f));
  return fma(radial_out, radial_out, axial_out * axial_out) <= squared(s.r);
}

// Capsule: distance to the clamped closest point of its segment.
inline Mask sphere_vs_capsule(const SphereBatch& s, const AxisObstacle& c) {
  const Vf dx = s.x - Vf(c.cx), dy = s.y - Vf(c.cy), dz = s.z - Vf(c.cz);
  const Vf along = fma(dx, Vf(c.ax), fma(dy, Vf(c.ay), dz * Vf(c.az)));
  const Vf t = min(max(along, Vf(-c.half_length)), Vf(c.half_length));
  const Vf ex = fnma(t, Vf(c.ax), dx), ey = fnma(t, Vf(c.ay), dy), ez = fnma(t, Vf(c.az), dz);
  return fma(ex, ex, fma(ey, ey, ez * ez)) <= squared(s.r + Vf(c.r));
}

}  // namespace armada::collision
