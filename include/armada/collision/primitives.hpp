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

inline Vf squared(Vf v) {
  return v * v;
}

// The same primitives with per-lane parameters: attached objects move with the arm, so their
// pose differs from lane to lane.
struct BoxLanes {
  Vf c[3];
  Vf axes[3][3];  // axes[i] = the box's local axis i
  Vf half[3];
};
struct AxisLanes {
  Vf c[3];
  Vf a[3];
  Vf half_length, r;
};

inline BoxLanes lanes(const BoxObstacle& b) {
  BoxLanes l;
  l.c[0] = Vf(b.cx);
  l.c[1] = Vf(b.cy);
  l.c[2] = Vf(b.cz);
  for (int i = 0; i < 3; ++i) {
    for (int d = 0; d < 3; ++d) l.axes[i][d] = Vf(b.axes[i][d]);
    l.half[i] = Vf(b.half[i]);
  }
  return l;
}
inline AxisLanes lanes(const AxisObstacle& o) {
  return {
      {Vf(o.cx), Vf(o.cy), Vf(o.cz)}, {Vf(o.ax), Vf(o.ay), Vf(o.az)}, Vf(o.half_length), Vf(o.r)};
}

// Broadcast once, outside the loops that test many spheres against one obstacle.
inline BoxLanes lanes_of(const BoxObstacle& b) {
  return lanes(b);
}
inline AxisLanes lanes_of(const AxisObstacle& o) {
  return lanes(o);
}
inline const SphereObstacle& lanes_of(const SphereObstacle& o) {
  return o;
}

inline Mask sphere_sphere(const SphereBatch& s, Vf x, Vf y, Vf z, Vf r) {
  const Vf d2 = fma(s.x - x, s.x - x, fma(s.y - y, s.y - y, squared(s.z - z)));
  return d2 <= squared(s.r + r);
}

inline Mask sphere_vs(const SphereBatch& s, const SphereObstacle& o) {
  return sphere_sphere(s, Vf(o.x), Vf(o.y), Vf(o.z), Vf(o.r));
}

// Distance from the centre to the box (zero inside), compared with the radius.
inline Mask sphere_vs_box(const SphereBatch& s, const BoxLanes& b) {
  const Vf dx = s.x - b.c[0], dy = s.y - b.c[1], dz = s.z - b.c[2];
  Vf d2(0.0f);
  for (int i = 0; i < 3; ++i) {
    const Vf local = fma(dx, b.axes[i][0], fma(dy, b.axes[i][1], dz * b.axes[i][2]));
    const Vf outside = max(abs(local) - b.half[i], Vf(0.0f));
    d2 = fma(outside, outside, d2);
  }
  return d2 <= squared(s.r);
}
// The same with the sphere's centre given along the box's axes (`t`), and the box's centre
// `c` too: what is left once a batch has been turned into the box's orientation.
inline Mask sphere_vs_aligned_box(const Vf t[3], Vf r, const Vf c[3], const Vf half[3]) {
  const Vf ox = max(abs(t[0] - c[0]) - half[0], Vf(0.0f));
  const Vf oy = max(abs(t[1] - c[1]) - half[1], Vf(0.0f));
  const Vf oz = max(abs(t[2] - c[2]) - half[2], Vf(0.0f));
  return fma(ox, ox, fma(oy, oy, oz * oz)) <= squared(r);
}
inline Mask sphere_vs(const SphereBatch& s, const BoxObstacle& b) {
  return sphere_vs_box(s, lanes(b));
}

// Solid cylinder: radial and axial excess combine as the distance to the nearest rim or face.
inline Mask sphere_vs_cylinder(const SphereBatch& s, const AxisLanes& c) {
  const Vf dx = s.x - c.c[0], dy = s.y - c.c[1], dz = s.z - c.c[2];
  const Vf along = fma(dx, c.a[0], fma(dy, c.a[1], dz * c.a[2]));
  const Vf ex = fnma(along, c.a[0], dx), ey = fnma(along, c.a[1], dy), ez = fnma(along, c.a[2], dz);
  const Vf radial_out = max(sqrt(fma(ex, ex, fma(ey, ey, ez * ez))) - c.r, Vf(0.0f));
  const Vf axial_out = max(abs(along) - c.half_length, Vf(0.0f));
  return fma(radial_out, radial_out, axial_out * axial_out) <= squared(s.r);
}
inline Mask sphere_vs_cylinder(const SphereBatch& s, const AxisObstacle& c) {
  return sphere_vs_cylinder(s, lanes(c));
}

// Capsule: distance to the clamped closest point of its segment.
inline Mask sphere_vs_capsule(const SphereBatch& s, const AxisLanes& c) {
  const Vf dx = s.x - c.c[0], dy = s.y - c.c[1], dz = s.z - c.c[2];
  const Vf along = fma(dx, c.a[0], fma(dy, c.a[1], dz * c.a[2]));
  const Vf t = min(max(along, -c.half_length), c.half_length);
  const Vf ex = fnma(t, c.a[0], dx), ey = fnma(t, c.a[1], dy), ez = fnma(t, c.a[2], dz);
  return fma(ex, ex, fma(ey, ey, ez * ez)) <= squared(s.r + c.r);
}
inline Mask sphere_vs_capsule(const SphereBatch& s, const AxisObstacle& c) {
  return sphere_vs_capsule(s, lanes(c));
}

// Each obstacle kind's sphere test on its lanes, as a function object, for loops written once
// for every kind (cylinders and capsules share AxisLanes, so an overload could not choose).
struct SphereTest {
  Mask operator()(const SphereBatch& s, const SphereObstacle& o) const { return sphere_vs(s, o); }
};
struct BoxTest {
  Mask operator()(const SphereBatch& s, const BoxLanes& o) const { return sphere_vs_box(s, o); }
};
struct CylinderTest {
  Mask operator()(const SphereBatch& s, const AxisLanes& o) const {
    return sphere_vs_cylinder(s, o);
  }
};
struct CapsuleTest {
  Mask operator()(const SphereBatch& s, const AxisLanes& o) const {
    return sphere_vs_capsule(s, o);
  }
};

}  // namespace armada::collision
