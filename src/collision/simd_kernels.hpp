#pragma once
// Internal: the FK_CC_Multi kernels. Every function works on whole batches (one configuration
// per lane); a "hit" is the mask of lanes in collision.
#include <vector>

#include "armada/simd/trig.hpp"
#include "attachment_shapes.hpp"
#include "simd_robot.hpp"

namespace armada::collision {

inline constexpr float SingleFar = 1e30f;

// A rigid transform per lane: rotation row-major r[0..8], translation t[0..2].
struct Frame {
  Vf r[9];
  Vf t[3];
};

// Forward kinematics of one robot, steps [from, to): frames from + 1 .. to, from those before.
// q holds the robot's joints, one Vf per joint; frames needs steps + 1 entries.
inline void compute_frames_between(const CompiledRobot& cr, const Vf* q, Frame* frames, size_t from,
                                   size_t to) {
  for (size_t j = from; j < to; ++j) {
    const FkStepF& st = cr.steps[j];
    const Frame& p = frames[st.parent];
    Frame& f = frames[j + 1];
    const Vf* m = st.lanes;
    for (int row = 0; row < 3; ++row) {
      const Vf a = p.r[row * 3], b = p.r[row * 3 + 1], c = p.r[row * 3 + 2];
      for (int col = 0; col < 3; ++col)
        f.r[row * 3 + col] = fma(a, m[col], fma(b, m[4 + col], c * m[8 + col]));
      f.t[row] = fma(a, m[3], fma(b, m[7], fma(c, m[11], p.t[row])));
    }
    const Vf v = st.mimic ? fma(st.multiplier_lanes, q[st.joint], st.offset_lanes) : q[st.joint];
    if (st.prismatic) {
      for (int row = 0; row < 3; ++row) f.t[row] = fma(v, f.r[row * 3 + 2], f.t[row]);
    } else {
      const simd::SinCos sc = simd::sincos(v);
      for (int row = 0; row < 3; ++row) {
        const Vf x = f.r[row * 3], y = f.r[row * 3 + 1];
        f.r[row * 3] = fma(sc.cos, x, sc.sin * y);
        f.r[row * 3 + 1] = fnma(sc.sin, x, sc.cos * y);
      }
    }
  }
}

inline void set_base_frame(Frame& base) {
  for (int i = 0; i < 9; ++i) base.r[i] = Vf(i % 4 == 0 ? 1.0f : 0.0f);
  for (int i = 0; i < 3; ++i) base.t[i] = Vf(0.0f);
}

// The pose of every frame.
inline void compute_frames(const CompiledRobot& cr, const Vf* q, Frame* frames) {
  set_base_frame(frames[0]);
  compute_frames_between(cr, q, frames, 0, cr.steps.size());
}

inline void place_point(const Frame& f, SphereBuffer& out, size_t i, float lx, float ly, float lz) {
  const Vf px(lx), py(ly), pz(lz);
  out.x[i] = fma(f.r[0], px, fma(f.r[1], py, fma(f.r[2], pz, f.t[0])));
  out.y[i] = fma(f.r[3], px, fma(f.r[4], py, fma(f.r[5], pz, f.t[1])));
  out.z[i] = fma(f.r[6], px, fma(f.r[7], py, fma(f.r[8], pz, f.t[2])));
}

// Part bounds and exact shapes in the base frame: everything but the spheres themselves,
// which place_part adds when a test needs them.
inline void place_bounds(const CompiledRobot& cr, const Frame* frames, SphereBuffer& out) {
  const size_t n = cr.sx.size();
  for (size_t p = 0; p < cr.parts.size(); ++p) {
    const Part& part = cr.parts[p];
    const Frame& f = frames[part.frame];
    place_point(f, out, n + p, part.bound[0], part.bound[1], part.bound[2]);
    if (part.exact < 0) continue;
    const float* m = cr.exact[part.exact].m;
    ShapePose& sp = out.shapes[part.exact];
    for (int row = 0; row < 3; ++row) {
      const Vf a = f.r[row * 3], b = f.r[row * 3 + 1], c = f.r[row * 3 + 2];
      sp.c[row] = fma(a, Vf(m[3]), fma(b, Vf(m[7]), fma(c, Vf(m[11]), f.t[row])));
      for (int k = 0; k < 3; ++k)
        sp.axes[k][row] = fma(a, Vf(m[k]), fma(b, Vf(m[4 + k]), c * Vf(m[8 + k])));
    }
  }
}

// One part's bound (its frame computed).
inline void place_bound(const CompiledRobot& cr, const Frame* frames, int p, SphereBuffer& out) {
  const Part& part = cr.parts[p];
  place_point(frames[part.frame], out, cr.sx.size() + p, part.bound[0], part.bound[1],
              part.bound[2]);
}

inline void place_part(const CompiledRobot& cr, const Frame* frames, int p, SphereBuffer& out) {
  const Part& part = cr.parts[p];
  const Frame& f = frames[part.frame];
  for (int s = part.first; s < part.first + part.count; ++s)
    place_point(f, out, s, cr.sx[s], cr.sy[s], cr.sz[s]);
}

// Base frame -> world frame for robot-robot checks: one point, bounds and shapes, one part.
inline void point_to_world(const float* m, const SphereBuffer& in, SphereBuffer& out, size_t i) {
  const Vf x = in.x[i], y = in.y[i], z = in.z[i];
  out.x[i] = fma(Vf(m[0]), x, fma(Vf(m[1]), y, fma(Vf(m[2]), z, Vf(m[3]))));
  out.y[i] = fma(Vf(m[4]), x, fma(Vf(m[5]), y, fma(Vf(m[6]), z, Vf(m[7]))));
  out.z[i] = fma(Vf(m[8]), x, fma(Vf(m[9]), y, fma(Vf(m[10]), z, Vf(m[11]))));
}

[[gnu::always_inline]] inline SphereBatch sphere_at(const CompiledRobot& cr, const SphereBuffer& b,
                                                    int s) {
  return {b.x[s], b.y[s], b.z[s], cr.sphere_r[s]};
}
[[gnu::always_inline]] inline SphereBatch bound_at(const CompiledRobot& cr, const SphereBuffer& b,
                                                   int part) {
  const size_t i = cr.sx.size() + part;
  return {b.x[i], b.y[i], b.z[i], cr.bound_r[part]};
}

inline void grow(LaneBox& box, const SphereBatch& s) {
  box.lo[0] = min(box.lo[0], s.x - s.r);
  box.lo[1] = min(box.lo[1], s.y - s.r);
  box.lo[2] = min(box.lo[2], s.z - s.r);
  box.hi[0] = max(box.hi[0], s.x + s.r);
  box.hi[1] = max(box.hi[1], s.y + s.r);
  box.hi[2] = max(box.hi[2], s.z + s.r);
}
inline LaneBox empty_box() {
  LaneBox box;
  for (int i = 0; i < 3; ++i) {
    box.lo[i] = Vf(SingleFar);
    box.hi[i] = Vf(-SingleFar);
  }
  return box;
}
// Per lane, the box around a robot's moving parts (their bounds), in the buffer's frame.
inline LaneBox moving_parts_box(const CompiledRobot& cr, const SphereBuffer& b) {
  LaneBox box = empty_box();
  for (const int p : cr.moving_parts) grow(box, bound_at(cr, b, p));
  return box;
}
// The same over every part (robot-robot checks, world frame).
inline LaneBox parts_box(const CompiledRobot& cr, const SphereBuffer& b) {
  LaneBox box = empty_box();
  for (size_t p = 0; p < cr.parts.size(); ++p) grow(box, bound_at(cr, b, static_cast<int>(p)));
  return box;
}
inline void bounds_to_world(const CompiledRobot& cr, const SphereBuffer& in, SphereBuffer& out) {
  const float* m = cr.base;
  for (size_t p = 0; p < cr.parts.size(); ++p) point_to_world(m, in, out, cr.sx.size() + p);
  out.box = parts_box(cr, out);
  for (size_t e = 0; e < in.shapes.size(); ++e) {
    const ShapePose& a = in.shapes[e];
    ShapePose& b = out.shapes[e];
    for (int row = 0; row < 3; ++row) {
      const Vf r0(m[row * 4]), r1(m[row * 4 + 1]), r2(m[row * 4 + 2]);
      b.c[row] = fma(r0, a.c[0], fma(r1, a.c[1], fma(r2, a.c[2], Vf(m[row * 4 + 3]))));
      for (int k = 0; k < 3; ++k)
        b.axes[k][row] = fma(r0, a.axes[k][0], fma(r1, a.axes[k][1], r2 * a.axes[k][2]));
    }
  }
}

inline void part_to_world(const CompiledRobot& cr, const SphereBuffer& in, SphereBuffer& out,
                          int p) {
  const Part& part = cr.parts[p];
  for (int s = part.first; s < part.first + part.count; ++s) point_to_world(cr.base, in, out, s);
}

// The spheres of part `pa` against a per-lane test; see parts_hit for the stopping rule.
template <class Test>
inline simd::LaneBits spheres_hit(const CompiledRobot& ra, const SphereBuffer& a, int pa,
                                  const SphereBatch& bound_b, Test test, bool all_lanes,
                                  simd::LaneBits active) {
  const Part& part_a = ra.parts[pa];
  Mask hit = simd::none_mask();
  for (int i = part_a.first; i < part_a.first + part_a.count; ++i) {
    const SphereBatch s = sphere_at(ra, a, i);
    if (!any(sphere_sphere(s, bound_b.x, bound_b.y, bound_b.z, bound_b.r))) continue;
    hit = hit | test(s);
    const simd::LaneBits h = simd::bits(hit) & active;
    if (h != 0 && (!all_lanes || h == active)) return h;
  }
  return simd::bits(hit) & active;
}

inline ConvexLanes convex_of(const CompiledRobot& cr, const SphereBuffer& b, int part) {
  const int e = cr.parts[part].exact;
  return convex_of(cr.exact[e], b.shapes[e].c, b.shapes[e].axes);
}

// The spheres of part `pa` against the exact shape of attachment part `pb`.
inline simd::LaneBits spheres_vs_exact(const CompiledRobot& ra, const SphereBuffer& a, int pa,
                                       const CompiledRobot& rb, const SphereBuffer& b, int pb,
                                       const SphereBatch& bound_b, bool all_lanes,
                                       simd::LaneBits active) {
  const ExactShape& e = rb.exact[rb.parts[pb].exact];
  const ShapePose& p = b.shapes[rb.parts[pb].exact];
  // The part's bound against the shape first: a thin rod's own bound is far bigger than the
  // rod, so this settles most parts with one test.
  auto run = [&](auto test) -> simd::LaneBits {
    if (!(simd::bits(test(bound_at(ra, a, pa))) & active)) return 0;
    return spheres_hit(ra, a, pa, bound_b, test, all_lanes, active);
  };
  switch (e.type) {
    case ShapeType::kSphere:
      return run(
          [&](const SphereBatch& s) { return sphere_sphere(s, p.c[0], p.c[1], p.c[2], Vf(e.r)); });
    case ShapeType::kBox: {
      BoxLanes box;
      for (int i = 0; i < 3; ++i) {
        box.c[i] = p.c[i];
        box.half[i] = Vf(e.half[i]);
        for (int d = 0; d < 3; ++d) box.axes[i][d] = p.axes[i][d];
      }
      return run([&](const SphereBatch& s) { return sphere_vs_box(s, box); });
    }
    case ShapeType::kCylinder:
    case ShapeType::kCapsule: {
      const AxisLanes ax{{p.c[0], p.c[1], p.c[2]},
                         {p.axes[2][0], p.axes[2][1], p.axes[2][2]},
                         Vf(e.half[2]),
                         Vf(e.r)};
      if (e.type == ShapeType::kCylinder)
        return run([&](const SphereBatch& s) { return sphere_vs_cylinder(s, ax); });
      return run([&](const SphereBatch& s) { return sphere_vs_capsule(s, ax); });
    }
  }
  return 0;
}

// Lanes in which the bounds of two parts touch: the callers' first test of a part pair, made
// before they place the parts' spheres.
inline Mask bounds_meet(const CompiledRobot& ra, const SphereBuffer& a, int pa,
                        const CompiledRobot& rb, const SphereBuffer& b, int pb) {
  const SphereBatch ba = bound_at(ra, a, pa), bb = bound_at(rb, b, pb);
  return sphere_sphere(ba, bb.x, bb.y, bb.z, bb.r);
}

// Lanes in which two parts touch, given the lanes where their bounds do (`bounds`). Stops as
// soon as any lane hits, unless `all_lanes`, in which case it stops only once every lane in
// `active` hits. Link spheres meet an attachment's exact shape; two attachments meet shape to
// shape (convex_overlap).
inline simd::LaneBits parts_hit(const CompiledRobot& ra, const SphereBuffer& a, int pa,
                                const CompiledRobot& rb, const SphereBuffer& b, int pb, Mask bounds,
                                bool all_lanes, simd::LaneBits active) {
  const SphereBatch bound_b = bound_at(rb, b, pb);
  const SphereBatch bound_a = bound_at(ra, a, pa);
  active &= simd::bits(bounds);
  if (!active) return 0;
  if (ra.parts[pa].exact >= 0 && rb.parts[pb].exact >= 0) {
    // a's cover against b's shape first: the lanes it clears are clear.
    const simd::LaneBits covered = spheres_vs_exact(ra, a, pa, rb, b, pb, bound_b, true, active);
    return covered
               ? convex_overlap(convex_of(ra, a, pa), convex_of(rb, b, pb), kConvexSlack, covered)
               : 0;
  }
  if (rb.parts[pb].exact >= 0)
    return spheres_vs_exact(ra, a, pa, rb, b, pb, bound_b, all_lanes, active);
  if (ra.parts[pa].exact >= 0)
    return spheres_vs_exact(rb, b, pb, ra, a, pa, bound_a, all_lanes, active);
  const Part& part_b = rb.parts[pb];
  return spheres_hit(
      ra, a, pa, bound_b,
      [&](const SphereBatch& s) {
        Mask hit = simd::none_mask();
        for (int j = part_b.first; j < part_b.first + part_b.count; ++j)
          hit = hit | sphere_sphere(s, b.x[j], b.y[j], b.z[j], rb.sphere_r[j]);
        return hit;
      },
      all_lanes, active);
}

// Does the sphere reach the box, in any lane?
inline bool touches(const SphereBatch& s, const LaneBox& box) {
  const Vf dx = max(max(box.lo[0] - s.x, s.x - box.hi[0]), Vf(0.0f));
  const Vf dy = max(max(box.lo[1] - s.y, s.y - box.hi[1]), Vf(0.0f));
  const Vf dz = max(max(box.lo[2] - s.z, s.z - box.hi[2]), Vf(0.0f));
  return any(fma(dx, dx, fma(dy, dy, dz * dz)) <= squared(s.r));
}
// Part bounds turned into one box orientation's axes (`o`): t[3p..3p+2] for moving part p.
inline void turn_bounds(const CompiledRobot& cr, const SphereBuffer& b, const BoxAxes& o, Vf* t) {
  const Vf a[3][3] = {{Vf(o.axes[0][0]), Vf(o.axes[0][1]), Vf(o.axes[0][2])},
                      {Vf(o.axes[1][0]), Vf(o.axes[1][1]), Vf(o.axes[1][2])},
                      {Vf(o.axes[2][0]), Vf(o.axes[2][1]), Vf(o.axes[2][2])}};
  for (const int p : cr.moving_parts) {
    const SphereBatch s = bound_at(cr, b, p);
    for (int k = 0; k < 3; ++k) t[3 * p + k] = fma(s.x, a[k][0], fma(s.y, a[k][1], s.z * a[k][2]));
  }
}

inline bool overlaps(const LaneBox& a, const Aabb& b) {
  Mask m = (Vf(b.lo[0]) <= a.hi[0]) & (a.lo[0] <= Vf(b.hi[0]));
  m = m & (Vf(b.lo[1]) <= a.hi[1]) & (a.lo[1] <= Vf(b.hi[1]));
  m = m & (Vf(b.lo[2]) <= a.hi[2]) & (a.lo[2] <= Vf(b.hi[2]));
  return any(m);
}

// Lanes in which two per-lane boxes overlap.
inline simd::LaneBits overlap_lanes(const LaneBox& a, const LaneBox& b) {
  Mask m = (b.lo[0] <= a.hi[0]) & (a.lo[0] <= b.hi[0]);
  m = m & (b.lo[1] <= a.hi[1]) & (a.lo[1] <= b.hi[1]);
  m = m & (b.lo[2] <= a.hi[2]) & (a.lo[2] <= b.hi[2]);
  return simd::bits(m);
}

// Lanes in which a part touches one obstacle of the cache; its callers have found its bound
// touching the obstacle in some lane.
template <class Obstacle, class Test>
inline simd::LaneBits part_obstacle_hit(const CompiledRobot& cr, const SphereBuffer& buf, int part,
                                        const Obstacle& o, Test test, simd::LaneBits active) {
  const Part& p = cr.parts[part];
  Mask hit = simd::none_mask();
  for (int s = p.first; s < p.first + p.count; ++s) {
    hit = hit | test(sphere_at(cr, buf, s), o);
    if (simd::bits(hit) & active) break;
  }
  return simd::bits(hit) & active;
}

// Lanes of `near` in which some sphere of the part (an attachment's cover) touches the obstacle:
// every such lane, not just the first, since the others are taken as clear.
template <class Obstacle, class Test>
inline simd::LaneBits cover_lanes(const CompiledRobot& cr, const SphereBuffer& buf, int part,
                                  const Obstacle& o, Test test, Mask near) {
  const simd::LaneBits want = simd::bits(near);
  const Part& p = cr.parts[part];
  Mask hit = simd::none_mask();
  for (int s = p.first; s < p.first + p.count; ++s) {
    hit = hit | test(sphere_at(cr, buf, s), o);
    if ((simd::bits(hit) & want) == want) break;
  }
  return simd::bits(hit) & want;
}

}  // namespace armada::collision
