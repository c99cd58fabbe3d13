#include "single_kernels.hpp"

#include <algorithm>

#include "attachment_shapes.hpp"

namespace armada::collision {
namespace {

using simd::kLanes;

constexpr float kFar = SingleBuffer::kFar;

// Lanes 0..n-1 on, the rest off.
inline Mask first_lanes(int n) {
  alignas(64) static const float iota[16] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
  return Vf::load(iota) < Vf(static_cast<float>(n));
}

inline SphereBatch load_spheres(const SingleBuffer& b, const SingleLayout& l, int at) {
  return {Vf::load(&b.x[at]), Vf::load(&b.y[at]), Vf::load(&b.z[at]), Vf::load(&l.r[at])};
}

// An exact attached shape, posed by 12 floats, tested against sphere lanes.
Mask sphere_vs_exact(const SphereBatch& s, const ExactShape& e, const float* m) {
  switch (e.type) {
    case ShapeType::kSphere:
      return sphere_sphere(s, Vf(m[3]), Vf(m[7]), Vf(m[11]), Vf(e.r));
    case ShapeType::kBox: {
      BoxLanes box;
      for (int i = 0; i < 3; ++i) {
        box.c[i] = Vf(m[i * 4 + 3]);
        box.half[i] = Vf(e.half[i]);
        for (int d = 0; d < 3; ++d) box.axes[i][d] = Vf(m[d * 4 + i]);
      }
      return sphere_vs_box(s, box);
    }
    case ShapeType::kCylinder:
    case ShapeType::kCapsule: {
      const AxisLanes ax{
          {Vf(m[3]), Vf(m[7]), Vf(m[11])}, {Vf(m[2]), Vf(m[6]), Vf(m[10])}, Vf(e.half[2]), Vf(e.r)};
      return e.type == ShapeType::kCylinder ? sphere_vs_cylinder(s, ax) : sphere_vs_capsule(s, ax);
    }
  }
  return simd::none_mask();
}

// The spheres of part pa (in lanes) against the exact shape of attachment part pb.
bool spheres_vs_exact(const CompiledRobot& ra, const SingleLayout& la, const SingleBuffer& a,
                      int pa, const CompiledRobot& rb, const SingleBuffer& b, int pb) {
  const Part& part = ra.parts[pa];
  const int e = rb.parts[pb].exact;
  for (int g = 0; g < part.count; g += kLanes) {
    const Mask hit =
        sphere_vs_exact(load_spheres(a, la, part.first + g), rb.exact[e], &b.shapes[e * 12]);
    if (any(hit & first_lanes(part.count - g))) return true;
  }
  return false;
}

// Two attachments, shape to shape; the one configuration is broadcast, lane 0 answers. a's
// cover against b's shape first: if the cover is clear, so is the shape inside it.
bool shapes_touch(const CompiledRobot& ra, const SingleLayout& la, const SingleBuffer& a, int pa,
                  const CompiledRobot& rb, const SingleBuffer& b, int pb) {
  if (!spheres_vs_exact(ra, la, a, pa, rb, b, pb)) return false;
  const int ea = ra.parts[pa].exact, eb = rb.parts[pb].exact;
  return convex_overlap(convex_of(ra.exact[ea], &a.shapes[12 * ea]),
                        convex_of(rb.exact[eb], &b.shapes[12 * eb]), kConvexSlack, 1) != 0;
}

bool parts_touch(const CompiledRobot& ra, const SingleLayout& la, const SingleBuffer& a, int pa,
                 const CompiledRobot& rb, const SingleLayout& lb, const SingleBuffer& b, int pb) {
  if (ra.parts[pa].exact >= 0 && rb.parts[pb].exact >= 0)
    return shapes_touch(ra, la, a, pa, rb, b, pb);
  if (rb.parts[pb].exact >= 0) return spheres_vs_exact(ra, la, a, pa, rb, b, pb);
  if (ra.parts[pa].exact >= 0) return spheres_vs_exact(rb, lb, b, pb, ra, a, pa);
  // The part with fewer spheres is broadcast, the other in lanes.
  const bool swap = ra.parts[pa].count > rb.parts[pb].count;
  const Part& one = swap ? rb.parts[pb] : ra.parts[pa];
  const Part& many = swap ? ra.parts[pa] : rb.parts[pb];
  const SingleBuffer& ob = swap ? b : a;
  const SingleBuffer& mb = swap ? a : b;
  const SingleLayout& ol = swap ? lb : la;
  const SingleLayout& ml = swap ? la : lb;
  const int many_part = static_cast<int>(&many - (swap ? ra.parts.data() : rb.parts.data()));
  const float mx = mb.bx[many_part], my = mb.by[many_part], mz = mb.bz[many_part];
  const float mr = ml.br[many_part];
  for (int s = one.first; s < one.first + one.count; ++s) {
    // Skip spheres that miss the other part's bound altogether.
    const float dx = ob.x[s] - mx, dy = ob.y[s] - my, dz = ob.z[s] - mz, reach = ol.r[s] + mr;
    if (dx * dx + dy * dy + dz * dz > reach * reach) continue;
    const Vf x(ob.x[s]), y(ob.y[s]), z(ob.z[s]), r(ol.r[s]);
    for (int g = 0; g < many.count; g += kLanes) {
      const Mask hit = sphere_sphere(load_spheres(mb, ml, many.first + g), x, y, z, r);
      if (any(hit & first_lanes(many.count - g))) return true;
    }
  }
  return false;
}

// Part bounds of `b` touching part i's bound, as bits over b's parts, within `partners`.
std::uint64_t touching_bounds(const SingleBuffer& a, const SingleLayout& la, int i,
                              const CompiledRobot& rb, const SingleLayout& lb,
                              const SingleBuffer& b, std::uint64_t partners) {
  std::uint64_t bits = 0;
  const Vf x(a.bx[i]), y(a.by[i]), z(a.bz[i]), r(la.br[i]);
  const int parts = static_cast<int>(rb.parts.size());
  for (int g = 0; g < parts; g += kLanes) {
    if (!(partners >> g)) break;
    const SphereBatch bounds{Vf::load(&b.bx[g]), Vf::load(&b.by[g]), Vf::load(&b.bz[g]),
                             Vf::load(&lb.br[g])};
    bits |= static_cast<std::uint64_t>(simd::bits(sphere_sphere(bounds, x, y, z, r))) << g;
  }
  return bits & partners;
}

// `near_b`: parts of b worth testing at all (the robot-robot cull below; all for self).
bool parts_collide(const CompiledRobot& ra, const SingleLayout& la, const SingleBuffer& a,
                   const CompiledRobot& rb, const SingleLayout& lb, const SingleBuffer& b,
                   const std::vector<std::uint64_t>& partners, std::uint64_t near_a,
                   std::uint64_t near_b) {
  for (size_t i = 0; i < ra.parts.size(); ++i) {
    if (!(partners[i] & near_b) || !((near_a >> i) & 1)) continue;
    std::uint64_t bits =
        touching_bounds(a, la, static_cast<int>(i), rb, lb, b, partners[i] & near_b);
    while (bits) {
      const int j = __builtin_ctzll(bits);
      bits &= bits - 1;
      if (parts_touch(ra, la, a, static_cast<int>(i), rb, lb, b, j)) return true;
    }
  }
  return false;
}

// The box around the bounds of the parts [first, last).
template <class It>
Aabb bounds_box(const SingleLayout& l, const SingleBuffer& b, It first, It last) {
  Aabb box{{kFar, kFar, kFar}, {-kFar, -kFar, -kFar}};
  for (It it = first; it != last; ++it) {
    const int p = *it;
    const float c[3] = {b.bx[p], b.by[p], b.bz[p]};
    for (int i = 0; i < 3; ++i) {
      box.lo[i] = std::min(box.lo[i], c[i] - l.br[p]);
      box.hi[i] = std::max(box.hi[i], c[i] + l.br[p]);
    }
  }
  return box;
}

// out = p * m for row-major 3x4 rigid transforms; one 4-float row of m per SSE register.
void compose(const float* p, const float* m, float* out) {
  const __m128 m0 = _mm_loadu_ps(m), m1 = _mm_loadu_ps(m + 4), m2 = _mm_loadu_ps(m + 8);
  const __m128 translation_only = _mm_castsi128_ps(_mm_set_epi32(-1, 0, 0, 0));
  for (int r = 0; r < 3; ++r) {
    const float* row = p + 4 * r;
    __m128 acc = _mm_and_ps(_mm_set1_ps(row[3]), translation_only);
    acc = _mm_fmadd_ps(_mm_set1_ps(row[0]), m0, acc);
    acc = _mm_fmadd_ps(_mm_set1_ps(row[1]), m1, acc);
    acc = _mm_fmadd_ps(_mm_set1_ps(row[2]), m2, acc);
    _mm_storeu_ps(out + 4 * r, acc);
  }
}

}  // namespace

void SingleLayout::build(const CompiledRobot& cr) {
  const size_t n = cr.sx.size();
  lx.assign(n + kLanes, kFar);
  ly.assign(n + kLanes, kFar);
  lz.assign(n + kLanes, kFar);
  r.assign(n + kLanes, 0.0f);
  std::copy(cr.sx.begin(), cr.sx.end(), lx.begin());
  std::copy(cr.sy.begin(), cr.sy.end(), ly.begin());
  std::copy(cr.sz.begin(), cr.sz.end(), lz.begin());
  std::copy(cr.sr.begin(), cr.sr.end(), r.begin());
  br.assign(cr.parts.size() + kLanes, 0.0f);
  for (size_t p = 0; p < cr.parts.size(); ++p) br[p] = cr.parts[p].bound[3];
  all_parts.resize(cr.parts.size());
  for (size_t p = 0; p < all_parts.size(); ++p) all_parts[p] = static_cast<int>(p);
  moving = 0;
  for (const int p : cr.moving_parts) moving |= std::uint64_t{1} << p;
  self_partners.assign(cr.parts.size(), 0);
  for (const auto& [i, j] : cr.self_pairs) self_partners[i] |= std::uint64_t{1} << j;
}

void single_frames(const CompiledRobot& cr, const float* q, std::vector<float>& frames) {
  const int steps = static_cast<int>(cr.steps.size());
  alignas(64) float s[kLanes], c[kLanes], lanes[kLanes];
  frames.resize(12 * (steps + 1));
  float* f = frames.data();
  std::fill(f, f + 12, 0.0f);
  f[0] = f[5] = f[10] = 1.0f;
  auto value = [&](const FkStepF& st) {
    return st.mimic ? st.multiplier * q[st.joint] + st.offset : q[st.joint];
  };
  for (int j0 = 0; j0 < steps; j0 += kLanes) {
    // Sine and cosine of up to eight joints in one go.
    for (int l = 0; l < kLanes; ++l) lanes[l] = j0 + l < steps ? value(cr.steps[j0 + l]) : 0.0f;
    const simd::SinCos sc = simd::sincos(Vf::load(lanes));
    sc.sin.store(s);
    sc.cos.store(c);
    for (int j = j0; j < std::min(steps, j0 + kLanes); ++j) {
      const FkStepF& st = cr.steps[j];
      float* out = f + 12 * (j + 1);
      compose(f + 12 * st.parent, st.m, out);
      if (st.prismatic) {
        for (int r = 0; r < 3; ++r) out[r * 4 + 3] += lanes[j - j0] * out[r * 4 + 2];
      } else {
        const float sn = s[j - j0], cs = c[j - j0];
        for (int r = 0; r < 3; ++r) {
          const float x = out[r * 4], y = out[r * 4 + 1];
          out[r * 4] = cs * x + sn * y;
          out[r * 4 + 1] = cs * y - sn * x;
        }
      }
    }
  }
}

void single_place(const CompiledRobot& cr, const SingleLayout& layout,
                  const std::vector<float>& frames, SingleBuffer& out) {
  // Parts in ascending order: a group's overhang into the next part is rewritten by it, and
  // the last one's lands in the far-away padding, computed from far-away local centres.
  for (size_t p = 0; p < cr.parts.size(); ++p) {
    const Part& part = cr.parts[p];
    const float* m = &frames[12 * part.frame];
    for (int g = 0; g < part.count; g += kLanes) {
      const int at = part.first + g;
      const Vf lx = Vf::load(&layout.lx[at]), ly = Vf::load(&layout.ly[at]),
               lz = Vf::load(&layout.lz[at]);
      fma(Vf(m[0]), lx, fma(Vf(m[1]), ly, fma(Vf(m[2]), lz, Vf(m[3])))).store(&out.x[at]);
      fma(Vf(m[4]), lx, fma(Vf(m[5]), ly, fma(Vf(m[6]), lz, Vf(m[7])))).store(&out.y[at]);
      fma(Vf(m[8]), lx, fma(Vf(m[9]), ly, fma(Vf(m[10]), lz, Vf(m[11])))).store(&out.z[at]);
    }
    const float* c = part.bound;
    out.bx[p] = m[0] * c[0] + m[1] * c[1] + m[2] * c[2] + m[3];
    out.by[p] = m[4] * c[0] + m[5] * c[1] + m[6] * c[2] + m[7];
    out.bz[p] = m[8] * c[0] + m[9] * c[1] + m[10] * c[2] + m[11];
    if (part.exact >= 0) compose(m, cr.exact[part.exact].m, &out.shapes[12 * part.exact]);
  }
}

void single_to_world(const CompiledRobot& cr, const SingleLayout& layout, const SingleBuffer& in,
                     SingleBuffer& out) {
  const float* m = cr.base;
  auto transform = [&](const std::vector<float>& x, const std::vector<float>& y,
                       const std::vector<float>& z, std::vector<float>& ox, std::vector<float>& oy,
                       std::vector<float>& oz) {
    for (size_t g = 0; g + kLanes <= x.size(); g += kLanes) {
      const Vf vx = Vf::load(&x[g]), vy = Vf::load(&y[g]), vz = Vf::load(&z[g]);
      fma(Vf(m[0]), vx, fma(Vf(m[1]), vy, fma(Vf(m[2]), vz, Vf(m[3])))).store(&ox[g]);
      fma(Vf(m[4]), vx, fma(Vf(m[5]), vy, fma(Vf(m[6]), vz, Vf(m[7])))).store(&oy[g]);
      fma(Vf(m[8]), vx, fma(Vf(m[9]), vy, fma(Vf(m[10]), vz, Vf(m[11])))).store(&oz[g]);
    }
  };
  transform(in.x, in.y, in.z, out.x, out.y, out.z);
  transform(in.bx, in.by, in.bz, out.bx, out.by, out.bz);
  for (size_t e = 0; e < cr.exact.size(); ++e) compose(m, &in.shapes[12 * e], &out.shapes[12 * e]);
  out.box = bounds_box(layout, out, layout.all_parts.begin(), layout.all_parts.end());
}

bool single_self_collides(const CompiledRobot& cr, const SingleLayout& layout,
                          const SingleBuffer& b) {
  return parts_collide(cr, layout, b, cr, layout, b, layout.self_partners, ~std::uint64_t{0},
                       ~std::uint64_t{0});
}

bool single_env_collides(const CompiledRobot& cr, const SingleLayout& layout,
                         const SingleBuffer& b) {
  const ObstacleCache& c = cr.obstacles;
  if (!c.static_hits.empty()) return true;
  // The box around the moving parts' bounds: obstacles outside it are skipped whole.
  const Aabb arm = bounds_box(layout, b, cr.moving_parts.begin(), cr.moving_parts.end());
  auto outside = [&](const Aabb& o) {
    return o.lo[0] > arm.hi[0] || o.hi[0] < arm.lo[0] || o.lo[1] > arm.hi[1] ||
           o.hi[1] < arm.lo[1] || o.lo[2] > arm.hi[2] || o.hi[2] < arm.lo[2];
  };
  const int parts = static_cast<int>(cr.parts.size());
  // Per obstacle: the moving parts' bounds in lanes first (`bounds_near(o, shape)` gives their
  // test, per group of lanes), then the spheres of those that touch; attachments shape to
  // shape (`solid` gives the obstacle's convex form).
  auto against = [&](const auto& list, const std::vector<Aabb>& boxes, auto test, auto bounds_near,
                     auto solid) {
    for (size_t o = 0; o < list.size(); ++o) {
      if (outside(boxes[o])) continue;
      const auto shape = lanes_of(list[o]);
      const auto near = bounds_near(o, shape);
      for (int g = 0; g < parts; g += kLanes) {
        std::uint64_t bits = simd::bits(near(g)) & (layout.moving >> g);
        while (bits) {
          const Part& part = cr.parts[g + __builtin_ctzll(bits)];
          bits &= bits - 1;
          bool touches = false;  // the link's spheres, or the attachment's cover
          for (int k = 0; k < part.count && !touches; k += kLanes)
            touches = any(test(load_spheres(b, layout, part.first + k), shape) &
                          first_lanes(part.count - k));
          if (!touches) continue;
          // A cover contains its shape; only a touching cover needs the shape itself.
          if (part.exact < 0 ||
              convex_overlap(convex_of(cr.exact[part.exact], &b.shapes[12 * part.exact]),
                             solid(list[o]), kConvexSlack, 1))
            return true;
        }
      }
    }
    return false;
  };
  auto bounds_near = [&](auto test) {
    return [&, test](size_t, const auto& shape) {
      return [&, test, shape](int g) {
        return test(SphereBatch{Vf::load(&b.bx[g]), Vf::load(&b.by[g]), Vf::load(&b.bz[g]),
                                Vf::load(&layout.br[g])},
                    shape);
      };
    };
  };
  // Boxes: the bounds turned into the box's orientation (see ObstacleCache), kept while the
  // next box shares it.
  alignas(64) float turned[3][64];
  int turned_for = -1;
  auto box_bounds_near = [&](size_t o, const BoxLanes&) {
    const int k = c.box_orientation[o];
    if (k != turned_for) {
      const BoxAxes& a = c.box_orientations[k];
      for (int g = 0; g < parts; g += kLanes) {
        const Vf x = Vf::load(&b.bx[g]), y = Vf::load(&b.by[g]), z = Vf::load(&b.bz[g]);
        for (int i = 0; i < 3; ++i)
          fma(x, Vf(a.axes[i][0]), fma(y, Vf(a.axes[i][1]), z * Vf(a.axes[i][2])))
              .store(&turned[i][g]);
      }
      turned_for = k;
    }
    const AlignedBox& a = c.aligned_boxes[o];
    const Vf centre[3] = {Vf(a.c[0]), Vf(a.c[1]), Vf(a.c[2])};
    const Vf half[3] = {Vf(a.half[0]), Vf(a.half[1]), Vf(a.half[2])};
    return [&, centre, half](int g) {
      const Vf t[3] = {Vf::load(&turned[0][g]), Vf::load(&turned[1][g]), Vf::load(&turned[2][g])};
      return sphere_vs_aligned_box(t, Vf::load(&layout.br[g]), centre, half);
    };
  };
  const BoxTest box;
  const SphereTest sphere;
  const CylinderTest cylinder;
  const CapsuleTest capsule;
  auto solid = [](const auto& o) { return convex_of(o); };
  auto solid_cylinder = [](const AxisObstacle& o) { return convex_of(o, true); };
  auto solid_capsule = [](const AxisObstacle& o) { return convex_of(o, false); };
  return against(c.boxes, c.box_aabbs, box, box_bounds_near, solid) ||
         against(c.spheres, c.sphere_aabbs, sphere, bounds_near(sphere), solid) ||
         against(c.cylinders, c.cylinder_aabbs, cylinder, bounds_near(cylinder), solid_cylinder) ||
         against(c.capsules, c.capsule_aabbs, capsule, bounds_near(capsule), solid_capsule);
}

bool single_pair_collides(const CompiledRobot& ra, const SingleLayout& la, const SingleBuffer& a,
                          const CompiledRobot& rb, const SingleLayout& lb, const SingleBuffer& b,
                          const std::vector<std::uint64_t>& partners) {
  // Each robot's box over its part bounds (single_to_world's); parts outside the other's box
  // meet nothing of it, and two boxes apart end the test.
  for (int i = 0; i < 3; ++i)
    if (a.box.lo[i] > b.box.hi[i] || b.box.lo[i] > a.box.hi[i]) return false;
  auto near_mask = [](const CompiledRobot& cr, const SingleLayout& l, const SingleBuffer& buf,
                      const Aabb& box) {
    std::uint64_t bits = 0;
    for (size_t p = 0; p < cr.parts.size(); ++p) {
      const float c[3] = {buf.bx[p], buf.by[p], buf.bz[p]};
      float d2 = 0;
      for (int i = 0; i < 3; ++i) {
        const float out = std::max({box.lo[i] - c[i], c[i] - box.hi[i], 0.0f});
        d2 += out * out;
      }
      if (d2 <= l.br[p] * l.br[p]) bits |= std::uint64_t{1} << p;
    }
    return bits;
  };
  const std::uint64_t near_a = near_mask(ra, la, a, b.box);
  if (!near_a) return false;
  const std::uint64_t near_b = near_mask(rb, lb, b, a.box);
  return parts_collide(ra, la, a, rb, lb, b, partners, near_a, near_b);
}

}  // namespace armada::collision
