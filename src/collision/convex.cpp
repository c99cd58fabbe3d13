// The separating-axis search of convex.hpp: support functions, closest-point projections onto
// the shapes' cores, and the rim search for cylinders, all lane-wise.
#include "armada/collision/convex.hpp"

#include <initializer_list>

#include "armada/simd/trig.hpp"

namespace armada::collision {
namespace {

struct Vec3Lanes {
  Vf v[3];
};

Vf dot3(const Vf* a, const Vf* b) {
  return fma(a[0], b[0], fma(a[1], b[1], a[2] * b[2]));
}

// Half the width of the shape's projection onto n (n need not be unit).
Vf support_radius(const ConvexLanes& s, const Vf* n) {
  Vf rho(0.0f);
  for (int i = 0; i < 3; ++i)
    if (s.axis_bits & (1 << i)) rho = fma(s.e[i], abs(dot3(s.u[i], n)), rho);
  const Vf n2 = dot3(n, n);
  if (s.has_disk) {
    const Vf along = dot3(s.u[2], n);
    rho = fma(s.disk, sqrt(max(fnma(along, along, n2), Vf(0.0f))), rho);
  }
  return s.has_ball ? fma(s.ball, sqrt(n2), rho) : rho;
}

// Lanes in which n separates a and b (d = b.c - a.c).
Mask separates(const ConvexLanes& a, const ConvexLanes& b, const Vf* d, const Vf* n) {
  return support_radius(a, n) + support_radius(b, n) < abs(dot3(n, d));
}

// n and n with its component along each shape axis removed. Near contact the direction between
// two nearest points is known only to float precision over a tiny gap; where the contact is on
// an edge (a box edge, a cylinder's side line) the projections lose the error that costs most,
// the part along the edge.
Mask separates_family(const ConvexLanes& a, const ConvexLanes& b, const Vf* d, const Vf* n) {
  Mask apart = separates(a, b, d, n);
  for (const ConvexLanes* s : {&a, &b})
    for (int i = 0; i < 3; ++i) {
      if (!(s->axis_bits & (1 << i))) continue;
      const Vf* u = s->u[i];
      const Vf along = dot3(u, n);
      const Vf m[3] = {fnma(along, u[0], n[0]), fnma(along, u[1], n[1]), fnma(along, u[2], n[2])};
      apart = apart | separates(a, b, d, m);
    }
  return apart;
}

// Scales v to length at most r (r >= 0).
void clamp_length(Vf* v, Vf r) {
  const Vf len = sqrt(dot3(v, v));
  const Vf scale = min(Vf(1.0f), r / max(len, Vf(1e-30f)));
  for (int k = 0; k < 3; ++k) v[k] = v[k] * scale;
}

// The point of the shape's core (the shape without its ball) closest to x. A ball only adds
// its radius to every distance, so the closest points are sought between the cores: a
// sphere's core is its centre, and a point's closest point is found in one step.
Vec3Lanes project_core(const ConvexLanes& s, const Vf* x) {
  Vf rel[3] = {x[0] - s.c[0], x[1] - s.c[1], x[2] - s.c[2]};
  Vf core[3] = {s.c[0], s.c[1], s.c[2]};
  for (int i = 0; i < 3; ++i) {
    if (!(s.axis_bits & (1 << i))) continue;
    const Vf t = min(max(dot3(s.u[i], rel), -s.e[i]), s.e[i]);
    for (int k = 0; k < 3; ++k) core[k] = fma(t, s.u[i][k], core[k]);
  }
  if (s.has_disk) {
    Vf rest[3] = {x[0] - core[0], x[1] - core[1], x[2] - core[2]};
    const Vf along = dot3(s.u[2], rest);
    for (int k = 0; k < 3; ++k) rest[k] = fnma(along, s.u[2][k], rest[k]);
    clamp_length(rest, s.disk);
    for (int k = 0; k < 3; ++k) core[k] = core[k] + rest[k];
  }
  return {{core[0], core[1], core[2]}};
}

// A cylinder's rim against another shape: the rim point nearest the other's core, by a coarse
// scan of each rim circle and a golden-section search around the best sample. Alternating
// projections crawl when the nearest point of a cylinder lies on its rim (the curve turns
// under them); this finds it directly. Returns the lanes the direction from that point to
// the other shape separates.
Mask rim_separates(const ConvexLanes& cyl, const ConvexLanes& other, const Vf* d) {
  // A unit vector perpendicular to the axis, and a second one completing the basis.
  const Vf* w = cyl.u[2];
  const Mask use_y = Vf(0.9f) < abs(w[0]);
  const Vf hx = select(use_y, Vf(0.0f), Vf(1.0f)), hy = select(use_y, Vf(1.0f), Vf(0.0f));
  Vf p[3] = {hy * w[2], -(hx * w[2]), fnma(hy, w[0], hx * w[1])};  // h x w
  const Vf inv = Vf(1.0f) / sqrt(dot3(p, p));
  for (int k = 0; k < 3; ++k) p[k] = p[k] * inv;
  const Vf q[3] = {fnma(w[2], p[1], w[1] * p[2]), fnma(w[0], p[2], w[2] * p[0]),
                   fnma(w[1], p[0], w[0] * p[1])};  // w x p
  Mask apart = simd::none_mask();
  for (const float side : {-1.0f, 1.0f}) {
    Vf centre[3];
    for (int k = 0; k < 3; ++k) centre[k] = fma(Vf(side) * cyl.e[2], w[k], cyl.c[k]);
    auto point = [&](Vf angle, Vf* out) {
      const simd::SinCos sc = simd::sincos(angle);
      for (int k = 0; k < 3; ++k)
        out[k] = fma(cyl.disk * sc.cos, p[k], fma(cyl.disk * sc.sin, q[k], centre[k]));
    };
    auto gap2 = [&](Vf angle) {
      Vf x[3];
      point(angle, x);
      const Vec3Lanes y = project_core(other, x);
      const Vf n[3] = {y.v[0] - x[0], y.v[1] - x[1], y.v[2] - x[2]};
      return dot3(n, n);
    };
    constexpr int kSamples = 12;
    const float step = 6.2831853f / kSamples;
    Vf best_angle(0.0f), best = gap2(Vf(0.0f));
    for (int i = 1; i < kSamples; ++i) {
      const Vf angle(step * static_cast<float>(i));
      const Vf g = gap2(angle);
      const Mask better = g < best;
      best = select(better, g, best);
      best_angle = select(better, angle, best_angle);
    }
    // Golden section over the two sample intervals around the best sample.
    constexpr float kPhi = 0.618034f;
    Vf lo = best_angle - Vf(step), hi = best_angle + Vf(step);
    Vf c1 = hi - Vf(kPhi) * (hi - lo), c2 = lo + Vf(kPhi) * (hi - lo);
    Vf f1 = gap2(c1), f2 = gap2(c2);
    for (int it = 0; it < 28; ++it) {
      const Mask left = f1 < f2;  // keep [lo, c2], else [c1, hi]
      hi = select(left, c2, hi);
      lo = select(left, lo, c1);
      const Vf next = select(left, hi - Vf(kPhi) * (hi - lo), lo + Vf(kPhi) * (hi - lo));
      const Vf f = gap2(next);
      const Vf old_c1 = c1, old_f1 = f1;
      c1 = select(left, next, c2);
      f1 = select(left, f, f2);
      c2 = select(left, old_c1, next);
      f2 = select(left, old_f1, f);
    }
    Vf x[3];
    point(Vf(0.5f) * (lo + hi), x);
    const Vec3Lanes y = project_core(other, x);
    const Vf n[3] = {y.v[0] - x[0], y.v[1] - x[1], y.v[2] - x[2]};
    apart = apart | separates_family(cyl, other, d, n);
  }
  return apart;
}

constexpr int kIterations = 64;

}  // namespace

simd::LaneBits convex_overlap(const ConvexLanes& a, const ConvexLanes& b, float slack,
                              simd::LaneBits active) {
  const Vf d[3] = {b.c[0] - a.c[0], b.c[1] - a.c[1], b.c[2] - a.c[2]};
  Mask apart = simd::none_mask();
  for (int i = 0; i < 3; ++i)
    if (a.axis_bits & (1 << i)) apart = apart | separates(a, b, d, a.u[i]);
  for (int j = 0; j < 3; ++j)
    if (b.axis_bits & (1 << j)) apart = apart | separates(a, b, d, b.u[j]);
  for (int i = 0; i < 3; ++i) {
    if (!(a.axis_bits & (1 << i))) continue;
    for (int j = 0; j < 3; ++j) {
      if (!(b.axis_bits & (1 << j))) continue;
      const Vf* p = a.u[i];
      const Vf* q = b.u[j];
      const Vf n[3] = {fnma(p[2], q[1], p[1] * q[2]), fnma(p[0], q[2], p[2] * q[0]),
                       fnma(p[1], q[0], p[0] * q[1])};
      apart = apart | separates(a, b, d, n);
    }
  }
  simd::LaneBits open = active & ~simd::bits(apart);
  simd::LaneBits near = 0;
  Vec3Lanes x{{a.c[0], a.c[1], a.c[2]}};
  const Vf reach = a.ball + b.ball + Vf(slack);
  bool rims_done = !a.has_disk && !b.has_disk;
  for (int it = 0; it < kIterations && (open & ~near); ++it) {
    if (it == 8 && !rims_done) {
      // Still undecided after a few steps: the rims are the likely reason.
      if (a.has_disk) apart = apart | rim_separates(a, b, d);
      if (b.has_disk) apart = apart | rim_separates(b, a, d);
      open &= ~simd::bits(apart);
      rims_done = true;
      if (!(open & ~near)) break;
    }
    Vec3Lanes y = project_core(b, x.v);
    const Vec3Lanes from = x;
    x = project_core(a, y.v);
    Vf n[3] = {y.v[0] - x.v[0], y.v[1] - x.v[1], y.v[2] - x.v[2]};
    Vf gap2 = dot3(n, n);
    // Where the steps crawl along a narrow wedge, a longer step along the last one helps.
    if (it >= 2) {
      Vf jump[3];
      for (int k = 0; k < 3; ++k) jump[k] = fma(Vf(4.0f), x.v[k] - from.v[k], from.v[k]);
      const Vec3Lanes xj = project_core(a, jump);
      const Vec3Lanes yj = project_core(b, xj.v);
      const Vf nj[3] = {yj.v[0] - xj.v[0], yj.v[1] - xj.v[1], yj.v[2] - xj.v[2]};
      const Vf gj = dot3(nj, nj);
      const Mask take = gj < gap2;
      for (int k = 0; k < 3; ++k) {
        x.v[k] = select(take, xj.v[k], x.v[k]);
        n[k] = select(take, nj[k], n[k]);
      }
      gap2 = select(take, gj, gap2);
    }
    apart = apart | separates_family(a, b, d, n);
    near |= simd::bits(gap2 <= reach * reach);
    open &= ~simd::bits(apart);
  }
  return open;
}

}  // namespace armada::collision
