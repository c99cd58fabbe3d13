// The lane-wise sphere-versus-primitive tests and the lane-wise sine/cosine against analytic
// answers. Every batch fills all simd::kLanes lanes with different cases, so a lane mix-up, a
// wrong region of a box or cylinder, or a strict instead of a non-strict comparison shows up as
// a wrong bit in a known lane.
#include "armada/collision/primitives.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "armada/simd/trig.hpp"

namespace armada::collision {
namespace {

using simd::kLanes;

// Margin for cases whose answer is only known in double precision (rotated obstacles): just
// inside by this much is a contact, just outside is free.
constexpr double kMargin = 1e-4;
constexpr double kPi = 3.14159265358979323846;

struct Probe {
  Eigen::Vector3d c;
  double r;
  bool contact;
  std::string what;
};

// The two answers on either side of a boundary at distance d (in double precision).
void add_margin_pair(std::vector<Probe>& ps, const Eigen::Vector3d& c, double d,
                     const std::string& what) {
  ps.push_back({c, d + kMargin, true, what + " (just inside)"});
  ps.push_back({c, d - kMargin, false, what + " (just outside)"});
}

Vf lane_values(const std::vector<float>& v) {
  alignas(64) float lanes[kLanes];
  for (int l = 0; l < kLanes; ++l) lanes[l] = v[l];
  return Vf::load(lanes);
}

// Probes first..first+kLanes-1 (cycling) in lanes 0..kLanes-1.
SphereBatch batch_of(const std::vector<Probe>& ps, size_t first) {
  std::vector<float> x, y, z, r;
  for (int l = 0; l < kLanes; ++l) {
    const Probe& p = ps[(first + l) % ps.size()];
    x.push_back(static_cast<float>(p.c.x()));
    y.push_back(static_cast<float>(p.c.y()));
    z.push_back(static_cast<float>(p.c.z()));
    r.push_back(static_cast<float>(p.r));
  }
  return {lane_values(x), lane_values(y), lane_values(z), lane_values(r)};
}

// Runs `test(batch, first)` over all probes, kLanes at a time, and checks every lane's bit.
template <class Test>
void expect_lanes(const std::vector<Probe>& ps, Test test) {
  ASSERT_GE(ps.size(), static_cast<size_t>(std::min(kLanes, 8))) << "too few cases to fill lanes";
  bool saw_contact = false, saw_free = false;
  for (size_t first = 0; first < ps.size(); first += kLanes) {
    const simd::LaneBits bits = simd::bits(test(batch_of(ps, first), first));
    EXPECT_EQ(bits & ~simd::kAllLanes, 0u);
    for (int l = 0; l < kLanes; ++l) {
      const size_t i = (first + l) % ps.size();
      const bool got = (bits >> l) & 1u;
      EXPECT_EQ(got, ps[i].contact) << "lane " << l << ", case " << i << ": " << ps[i].what;
      saw_contact |= got;
      saw_free |= !got;
    }
  }
  EXPECT_TRUE(saw_contact && saw_free) << "a batch should mix both answers";
}

// A non-trivial rotation (no axis aligned with the frame).
Eigen::Matrix3d tilted(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// ---------------------------------------------------------------------------------------------
// Spheres.

TEST(PrimitiveSphere, AnalyticDistancesLaneByLane) {
  const SphereObstacle o{0.25f, -0.5f, 1.0f, 0.25f};
  const Eigen::Vector3d c(0.25, -0.5, 1.0);
  // Offsets whose lengths are exact in float: 0.75, 0.625 (3-4-5), 0.875 (2-3-6-7).
  const std::vector<Probe> ps = {
      {c + Eigen::Vector3d(0.75, 0, 0), 0.5, true, "touching along x"},
      {c + Eigen::Vector3d(0.7578125, 0, 0), 0.5, false, "separated by 2^-7 along x"},
      {c + Eigen::Vector3d(0, -0.75, 0), 0.4921875, false, "radius 2^-7 short along -y"},
      {c + Eigen::Vector3d(0.375, 0.5, 0), 0.375, true, "touching, 3-4-5 in the xy plane"},
      {c + Eigen::Vector3d(0.375, 0.5, 0), 0.3671875, false, "3-4-5, radius 2^-7 short"},
      {c + Eigen::Vector3d(-0.25, 0.375, -0.75), 0.625, true, "touching, 2-3-6-7 in 3D"},
      {c + Eigen::Vector3d(-0.25, 0.375, -0.75), 0.6171875, false, "2-3-6-7, 2^-7 short"},
      {c, 0.0625, true, "concentric, smaller"},
      {c + Eigen::Vector3d(0.0625, 0, 0.125), 0.0, true, "a point inside"},
      {c + Eigen::Vector3d(0, 0, 0.25), 0.0, true, "a point on the surface"},
      {c + Eigen::Vector3d(0, 0, 0.2578125), 0.0, false, "a point just off the surface"},
      {c + Eigen::Vector3d(2, 2, 2), 0.5, false, "far away"},
      {c + Eigen::Vector3d(0.5, 0.5, 0.5), 2.0, true, "swallows the obstacle"},
      {c + Eigen::Vector3d(-0.5, 0, 0), 0.25, true, "touching along -x"},
      {c + Eigen::Vector3d(-0.5, 0, 0), 0.2421875, false, "2^-7 short along -x"},
      {c + Eigen::Vector3d(0, 0.25, 0.25), 0.125, true, "overlapping diagonally"},
  };
  expect_lanes(ps, [&](const SphereBatch& s, size_t) { return sphere_vs(s, o); });
  expect_lanes(ps, [&](const SphereBatch& s, size_t) {
    return sphere_sphere(s, Vf(o.x), Vf(o.y), Vf(o.z), Vf(o.r));
  });
}

TEST(PrimitiveSphere, PerLaneObstacles) {
  // sphere_sphere takes the other side in lanes too: each lane its own pair.
  struct Pair {
    Eigen::Vector4d a, b;  // centre, radius
    bool contact;
  };
  const std::vector<Pair> pairs = {
      {{0, 0, 0, 0.25}, {0.5, 0, 0, 0.25}, true},
      {{0, 0, 0, 0.25}, {0.5, 0, 0, 0.24}, false},
      {{1, 1, 1, 0.5}, {1, 1.875, 1, 0.375}, true},
      {{1, 1, 1, 0.5}, {1, 1.875, 1, 0.37}, false},
      {{-1, 0, 2, 0.125}, {-1, 0, 2, 0.0}, true},
      {{0, 0, 0, 0.0}, {0.375, 0.5, 0, 0.625}, true},
      {{0, 0, 0, 0.0}, {0.375, 0.5, 0, 0.62}, false},
      {{3, 0, 0, 1}, {0, 0, 0, 1}, false},
      {{0, 0, 0, 1}, {0, 0, 2, 1}, true},
      {{0, 0, 0, 1}, {0, 0, -2.0078125, 1}, false},
  };
  for (size_t first = 0; first < pairs.size(); first += kLanes) {
    std::vector<float> v[8];
    for (int l = 0; l < kLanes; ++l) {
      const Pair& p = pairs[(first + l) % pairs.size()];
      for (int k = 0; k < 4; ++k) {
        v[k].push_back(static_cast<float>(p.a[k]));
        v[4 + k].push_back(static_cast<float>(p.b[k]));
      }
    }
    const SphereBatch s{lane_values(v[0]), lane_values(v[1]), lane_values(v[2]), lane_values(v[3])};
    const simd::LaneBits bits = simd::bits(sphere_sphere(s, lane_values(v[4]), lane_values(v[5]),
                                                         lane_values(v[6]), lane_values(v[7])));
    for (int l = 0; l < kLanes; ++l) {
      const size_t i = (first + l) % pairs.size();
      EXPECT_EQ(((bits >> l) & 1u) != 0, pairs[i].contact) << "lane " << l << ", pair " << i;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Boxes.

BoxObstacle box_obstacle(const Eigen::Vector3d& c, const Eigen::Matrix3d& rot,
                         const Eigen::Vector3d& half) {
  BoxObstacle b{};
  b.cx = static_cast<float>(c.x());
  b.cy = static_cast<float>(c.y());
  b.cz = static_cast<float>(c.z());
  for (int i = 0; i < 3; ++i) {
    for (int d = 0; d < 3; ++d) b.axes[i][d] = static_cast<float>(rot(d, i));  // column i
    b.half[i] = static_cast<float>(half[i]);
  }
  return b;
}

// The box test as the kernels run it for boxes that share an orientation: the batch turned
// into the box's axes first, the box centre along them.
Mask turned_vs_box(const SphereBatch& s, const BoxObstacle& b) {
  Vf t[3], c[3], half[3];
  for (int k = 0; k < 3; ++k) {
    const Vf a0(b.axes[k][0]), a1(b.axes[k][1]), a2(b.axes[k][2]);
    t[k] = fma(s.x, a0, fma(s.y, a1, s.z * a2));
    c[k] = Vf(b.axes[k][0] * b.cx + b.axes[k][1] * b.cy + b.axes[k][2] * b.cz);
    half[k] = Vf(b.half[k]);
  }
  return sphere_vs_aligned_box(t, s.r, c, half);
}

TEST(PrimitiveBox, AxisAlignedRegionsExact) {
  const Eigen::Vector3d c(0.5, -0.25, 1.0), h(0.25, 0.5, 0.125);
  const BoxObstacle box = box_obstacle(c, Eigen::Matrix3d::Identity(), h);
  // Points relative to the box centre; every coordinate and excess is a dyadic rational.
  auto at = [&](double x, double y, double z) -> Eigen::Vector3d {
    return c + Eigen::Vector3d(x, y, z);
  };
  const std::vector<Probe> ps = {
      {c, 0.01, true, "centre"},
      {at(0.2, -0.4, 0.1), 0.0, true, "a point inside"},
      {at(0.25, 0.5, 0.125), 0.0, true, "a point on the corner"},
      // Face regions: one excess.
      {at(0.375, 0.1, 0.05), 0.125, true, "+x face, touching"},
      {at(0.375, 0.1, 0.05), 0.0625, false, "+x face, 1/16 short"},
      {at(0.0, -0.625, 0.0), 0.125, true, "-y face, touching"},
      {at(0.0, -0.6328125, 0.0), 0.125, false, "-y face, separated by 2^-7"},
      {at(0.1, 0.2, 0.375), 0.25, true, "+z face, touching"},
      // Edge regions: two excesses, the distance is their hypotenuse (3-4-5: 0.625).
      {at(0.625, 1.0, 0.0), 0.625, true, "x-y edge, touching"},
      // Each excess alone (0.375, 0.5) is within 0.5: a per-axis test would call this a contact.
      {at(0.625, 1.0, 0.0), 0.5, false, "x-y edge, both excesses within r, distance not"},
      {at(-0.625, 0.0, -0.625), 0.625, true, "x-z edge, touching (0.375, 0.5)"},
      {at(-0.625, 0.0, -0.625), 0.6171875, false, "x-z edge, 2^-7 short"},
      // Corner regions: the distance is sqrt of the three squared excesses (2-3-6-7: 0.875).
      {at(0.5, 0.875, 0.875), 0.875, true, "corner, touching (0.25, 0.375, 0.75)"},
      {at(0.5, 0.875, 0.875), 0.8, false, "corner, every excess within r, distance not"},
      {at(-0.5, -0.875, -0.875), 0.875, true, "opposite corner, touching"},
      {at(-0.5, -0.875, -0.875), 0.8671875, false, "opposite corner, 2^-7 short"},
      {at(2.0, 2.0, 2.0), 0.5, false, "far away"},
  };
  expect_lanes(ps, [&](const SphereBatch& s, size_t) { return sphere_vs(s, box); });
  expect_lanes(ps, [&](const SphereBatch& s, size_t) { return sphere_vs_box(s, lanes(box)); });
  expect_lanes(ps, [&](const SphereBatch& s, size_t) { return sphere_vs_box(s, lanes_of(box)); });
  expect_lanes(ps, [&](const SphereBatch& s, size_t) { return turned_vs_box(s, box); });
}

// Probes around a box given by centre, rotation and half extents, with distances known in double.
std::vector<Probe> box_probes(const Eigen::Vector3d& c, const Eigen::Matrix3d& rot,
                              const Eigen::Vector3d& h) {
  std::vector<Probe> ps;
  auto world = [&](double x, double y, double z) {
    return Eigen::Vector3d(c + rot * Eigen::Vector3d(x, y, z));
  };
  ps.push_back({world(0.5 * h.x(), -0.5 * h.y(), 0.9 * h.z()), 0.0, true, "a point inside"});
  ps.push_back(
      {world(-0.9 * h.x(), 0.9 * h.y(), -0.9 * h.z()), 1e-3, true, "inside near a corner"});
  add_margin_pair(ps, world(h.x() + 0.1, 0.2 * h.y(), -0.3 * h.z()), 0.1, "+x face");
  add_margin_pair(ps, world(-0.4 * h.x(), -(h.y() + 0.05), 0.6 * h.z()), 0.05, "-y face");
  add_margin_pair(ps, world(0.1 * h.x(), 0.7 * h.y(), h.z() + 0.2), 0.2, "+z face");
  // Edges: two excesses (0.06, 0.08) -> 0.1; each alone is within r - kMargin.
  add_margin_pair(ps, world(h.x() + 0.06, h.y() + 0.08, 0.3 * h.z()), 0.1, "x-y edge");
  add_margin_pair(ps, world(-0.2 * h.x(), -(h.y() + 0.06), -(h.z() + 0.08)), 0.1, "y-z edge");
  // Corners: sqrt(0.02^2 + 0.03^2 + 0.06^2) = 0.07.
  add_margin_pair(ps, world(-(h.x() + 0.02), h.y() + 0.03, -(h.z() + 0.06)), 0.07, "corner");
  add_margin_pair(ps, world(h.x() + 0.06, -(h.y() + 0.03), h.z() + 0.02), 0.07, "other corner");
  return ps;
}

TEST(PrimitiveBox, RotatedBoxRegionsWithMargin) {
  const Eigen::Vector3d c(0.3, -0.7, 0.45), h(0.2, 0.35, 0.05);
  const Eigen::Matrix3d rot = tilted(0.9, Eigen::Vector3d(1, -2, 3));
  const BoxObstacle box = box_obstacle(c, rot, h);
  const std::vector<Probe> ps = box_probes(c, rot, h);
  expect_lanes(ps, [&](const SphereBatch& s, size_t) { return sphere_vs(s, box); });
  expect_lanes(ps, [&](const SphereBatch& s, size_t) { return sphere_vs_box(s, lanes(box)); });
  expect_lanes(ps, [&](const SphereBatch& s, size_t) { return turned_vs_box(s, box); });

  // Rotated by 90 degrees about z the box's x extent lies along the frame's y axis: a probe
  // beyond the local +x face sits at +y in the frame.
  const Eigen::Matrix3d quarter = tilted(kPi / 2, Eigen::Vector3d::UnitZ());
  const BoxObstacle turned = box_obstacle(c, quarter, h);
  const std::vector<Probe> qs = box_probes(c, quarter, h);
  expect_lanes(qs, [&](const SphereBatch& s, size_t) { return sphere_vs(s, turned); });
  const std::vector<Probe> frame_y = {
      {c + Eigen::Vector3d(0, h.x() + 0.1, 0), 0.1 + kMargin, true, "+y of frame, local +x face"},
      {c + Eigen::Vector3d(0, h.x() + 0.1, 0), 0.1 - kMargin, false, "+y of frame, outside"},
      {c + Eigen::Vector3d(h.x() + 0.1, 0, 0), 0.0, true, "+x of frame: inside (local -y)"},
      {c + Eigen::Vector3d(h.y() + 0.1, 0, 0), 0.1 - kMargin, false, "+x of frame, outside"},
      {c + Eigen::Vector3d(h.y() + 0.1, 0, 0), 0.1 + kMargin, true, "+x of frame, inside"},
      {c + Eigen::Vector3d(-(h.y() + 0.06), -(h.x() + 0.08), 0), 0.1 + kMargin, true, "edge"},
      {c + Eigen::Vector3d(-(h.y() + 0.06), -(h.x() + 0.08), 0), 0.1 - kMargin, false, "edge"},
      {c + Eigen::Vector3d(0, 0, h.z() + 0.1), 0.1 - kMargin, false, "+z, outside"},
  };
  expect_lanes(frame_y, [&](const SphereBatch& s, size_t) { return sphere_vs(s, turned); });
  expect_lanes(frame_y, [&](const SphereBatch& s, size_t) { return turned_vs_box(s, turned); });
}

TEST(PrimitiveBox, PerLaneBoxes) {
  // BoxLanes: every lane its own box pose (as attached boxes move with the arm); the probe of
  // each lane is placed relative to that lane's box only.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Probe> ps;
  std::vector<Eigen::Vector3d> centres;
  std::vector<Eigen::Matrix3d> rots;
  const Eigen::Vector3d h(0.1, 0.2, 0.3);
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d c(u(rng), u(rng), u(rng));
    const Eigen::Matrix3d rot = tilted(0.5 + k, Eigen::Vector3d(u(rng), u(rng), u(rng)));
    for (const Probe& p : box_probes(c, rot, h)) {
      ps.push_back(p);
      centres.push_back(c);
      rots.push_back(rot);
    }
  }
  auto box_lanes = [&](size_t first) {
    BoxLanes b;
    std::vector<float> v[15];
    for (int l = 0; l < kLanes; ++l) {
      const size_t i = (first + l) % ps.size();
      for (int d = 0; d < 3; ++d) {
        v[d].push_back(static_cast<float>(centres[i][d]));
        v[3 + d].push_back(static_cast<float>(h[d]));
        for (int a = 0; a < 3; ++a) v[6 + 3 * a + d].push_back(static_cast<float>(rots[i](d, a)));
      }
    }
    for (int d = 0; d < 3; ++d) {
      b.c[d] = lane_values(v[d]);
      b.half[d] = lane_values(v[3 + d]);
      for (int a = 0; a < 3; ++a) b.axes[a][d] = lane_values(v[6 + 3 * a + d]);
    }
    return b;
  };
  expect_lanes(
      ps, [&](const SphereBatch& s, size_t first) { return sphere_vs_box(s, box_lanes(first)); });
}

// ---------------------------------------------------------------------------------------------
// Cylinders and capsules.

AxisObstacle axis_obstacle(const Eigen::Vector3d& c, const Eigen::Vector3d& a, double half,
                           double r) {
  return {static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z()),
          static_cast<float>(a.x()), static_cast<float>(a.y()), static_cast<float>(a.z()),
          static_cast<float>(half),  static_cast<float>(r)};
}

TEST(PrimitiveCylinder, AxisAlignedRegionsExact) {
  const Eigen::Vector3d c(0.25, 0.5, -0.5);
  const AxisObstacle cyl = axis_obstacle(c, Eigen::Vector3d::UnitZ(), 0.5, 0.25);
  auto at = [&](double x, double y, double z) -> Eigen::Vector3d {
    return c + Eigen::Vector3d(x, y, z);
  };
  const std::vector<Probe> ps = {
      {c, 0.0, true, "centre"},
      {at(0.125, -0.125, 0.375), 0.0, true, "a point inside"},
      {at(0.25, 0.0, 0.5), 0.0, true, "a point on the rim"},
      // Side: radial excess only.
      {at(0.375, 0.0, 0.25), 0.125, true, "side, touching"},
      {at(0.375, 0.0, 0.25), 0.0625, false, "side, 1/16 short"},
      {at(-0.375, -0.5, -0.125), 0.375, true, "side, 3-4-5 radial 0.625, touching"},
      {at(-0.375, -0.5, -0.125), 0.3671875, false, "side, 3-4-5, 2^-7 short"},
      // Faces: axial excess only.
      {at(0.125, 0.0, 0.75), 0.25, true, "+ face, touching"},
      {at(0.125, 0.0, 0.75), 0.125, false, "+ face, short"},
      {at(0.0, -0.2, -0.625), 0.125, true, "- face, touching"},
      {at(0.0, -0.2, -0.6328125), 0.125, false, "- face, separated by 2^-7"},
      // Rim: radial excess 0.375 and axial excess 0.5 -> 0.625. Each alone is within 0.5.
      {at(0.625, 0.0, 1.0), 0.625, true, "rim, touching"},
      {at(0.625, 0.0, 1.0), 0.5, false, "rim, both excesses within r, distance not"},
      {at(0.375, 0.5, -1.0), 0.625, true, "- rim, radial 0.625 -> excess 0.375, axial 0.5"},
      {at(0.375, 0.5, -1.0), 0.6171875, false, "- rim, 2^-7 short"},
      {at(0.0, 0.0, 2.0), 0.5, false, "far along the axis"},
  };
  expect_lanes(ps, [&](const SphereBatch& s, size_t) { return sphere_vs_cylinder(s, cyl); });
  expect_lanes(ps, [&](const SphereBatch& s, size_t) { return sphere_vs_cylinder(s, lanes(cyl)); });
}

// A unit vector perpendicular to unit a, and a third completing the frame.
std::pair<Eigen::Vector3d, Eigen::Vector3d> perpendiculars(const Eigen::Vector3d& a) {
  const Eigen::Vector3d u = a.unitOrthogonal();
  return {u, a.cross(u)};
}

std::vector<Probe> cylinder_probes(const Eigen::Vector3d& c, const Eigen::Vector3d& a, double h,
                                   double r) {
  const auto uv = perpendiculars(a);
  const Eigen::Vector3d u = uv.first, v = uv.second;
  auto at = [&](double along, double radial, double angle) {
    return Eigen::Vector3d(c + along * a + radial * (std::cos(angle) * u + std::sin(angle) * v));
  };
  std::vector<Probe> ps;
  ps.push_back({at(0.9 * h, 0.9 * r, 1.0), 0.0, true, "a point inside"});
  add_margin_pair(ps, at(0.3 * h, r + 0.05, 0.4), 0.05, "side");
  add_margin_pair(ps, at(-0.8 * h, r + 0.12, 2.5), 0.12, "side, other end");
  add_margin_pair(ps, at(h + 0.07, 0.6 * r, 4.0), 0.07, "+ face");
  add_margin_pair(ps, at(-(h + 0.03), 0.2 * r, 5.0), 0.03, "- face");
  // Rim: radial excess 0.06, axial 0.08 -> 0.1; each alone within r - kMargin.
  add_margin_pair(ps, at(h + 0.08, r + 0.06, 0.2), 0.1, "+ rim");
  add_margin_pair(ps, at(-(h + 0.06), r + 0.08, 3.3), 0.1, "- rim");
  return ps;
}

std::vector<Probe> capsule_probes(const Eigen::Vector3d& c, const Eigen::Vector3d& a, double h,
                                  double r) {
  const auto uv = perpendiculars(a);
  const Eigen::Vector3d u = uv.first, v = uv.second;
  auto at = [&](double along, double radial, double angle) {
    return Eigen::Vector3d(c + along * a + radial * (std::cos(angle) * u + std::sin(angle) * v));
  };
  std::vector<Probe> ps;
  ps.push_back({at(h + 0.5 * r, 0.5 * r, 1.0), 0.0, true, "a point inside the cap"});
  add_margin_pair(ps, at(0.4 * h, r + 0.05, 0.7), 0.05, "side");
  add_margin_pair(ps, at(-0.95 * h, r + 0.02, 2.0), 0.02, "side near the - end");
  // End caps: distance to the segment's end point.
  add_margin_pair(ps, at(h + r + 0.04, 0.0, 0.0), 0.04, "+ cap on the axis");
  // 0.08 off the - cap in the direction (-0.6 along, 0.8 radial) from the end point.
  add_margin_pair(ps, at(-(h + 0.6 * (r + 0.08)), 0.8 * (r + 0.08), 4.0), 0.08,
                  "- cap off the axis");
  // Where a cylinder's rim would be: the cap is rounder (distance to the end point minus r).
  const double ax = 0.08, rad = r + 0.06;
  add_margin_pair(ps, at(h + ax, rad, 5.5), std::hypot(ax, rad) - r, "+ cap, rim region");
  return ps;
}

TEST(PrimitiveCylinder, TiltedAxisRegionsWithMargin) {
  const Eigen::Vector3d c(-0.2, 0.4, 0.6), a = Eigen::Vector3d(1, 2, -2).normalized();
  const double h = 0.3, r = 0.1;
  const AxisObstacle cyl = axis_obstacle(c, a, h, r);
  const std::vector<Probe> ps = cylinder_probes(c, a, h, r);
  expect_lanes(ps, [&](const SphereBatch& s, size_t) { return sphere_vs_cylinder(s, cyl); });
  expect_lanes(ps, [&](const SphereBatch& s, size_t) { return sphere_vs_cylinder(s, lanes(cyl)); });
}

// Lane l holds obstacle (first + l) of `obs`, cycling.
AxisLanes per_lane(const std::vector<AxisObstacle>& obs, size_t first) {
  std::vector<float> v[8];
  for (int l = 0; l < kLanes; ++l) {
    const AxisObstacle& o = obs[(first + l) % obs.size()];
    const float f[8] = {o.cx, o.cy, o.cz, o.ax, o.ay, o.az, o.half_length, o.r};
    for (int k = 0; k < 8; ++k) v[k].push_back(f[k]);
  }
  return AxisLanes{{lane_values(v[0]), lane_values(v[1]), lane_values(v[2])},
                   {lane_values(v[3]), lane_values(v[4]), lane_values(v[5])},
                   lane_values(v[6]),
                   lane_values(v[7])};
}

TEST(PrimitiveCylinder, PerLaneCylinders) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Probe> ps;
  std::vector<AxisObstacle> obs;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d c(u(rng), u(rng), u(rng));
    const Eigen::Vector3d a = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const double h = 0.2 + 0.1 * k, r = 0.1 + 0.05 * k;
    for (const Probe& p : cylinder_probes(c, a, h, r)) {
      ps.push_back(p);
      obs.push_back(axis_obstacle(c, a, h, r));
    }
  }
  expect_lanes(ps, [&](const SphereBatch& s, size_t first) {
    return sphere_vs_cylinder(s, per_lane(obs, first));
  });
}

TEST(PrimitiveCapsule, AxisAlignedRegionsExact) {
  const Eigen::Vector3d c(-0.5, 0.25, 0.5);
  const AxisObstacle cap = axis_obstacle(c, Eigen::Vector3d::UnitX(), 0.5, 0.25);
  auto at = [&](double x, double y, double z) -> Eigen::Vector3d {
    return c + Eigen::Vector3d(x, y, z);
  };
  const std::vector<Probe> ps = {
      {c, 0.0, true, "centre"},
      {at(0.625, 0.125, 0.0), 0.0, true, "a point inside the + cap"},
      {at(0.75, 0.0, 0.0), 0.0, true, "the tip of the + cap"},
      {at(0.7578125, 0.0, 0.0), 0.0, false, "just beyond the tip"},
      // Side: distance to the axis.
      {at(0.25, 0.375, 0.0), 0.125, true, "side, touching"},
      {at(0.25, 0.0, -0.375), 0.0625, false, "side, 1/16 short"},
      // End caps on the axis: along 0.875 -> 0.375 from the end point.
      {at(0.875, 0.0, 0.0), 0.125, true, "+ cap on axis, touching"},
      {at(-0.875, 0.0, 0.0), 0.0625, false, "- cap on axis, short"},
      // Caps off the axis, 3-4-5 from the end point: 0.625 = 0.25 + 0.375.
      {at(0.875, 0.5, 0.0), 0.375, true, "+ cap off axis, touching"},
      {at(0.875, 0.5, 0.0), 0.3671875, false, "+ cap off axis, 2^-7 short"},
      {at(-0.875, 0.0, -0.5), 0.375, true, "- cap off axis, touching"},
      {at(-0.875, 0.0, -0.5), 0.3671875, false, "- cap off axis, 2^-7 short"},
      // Off the axis beyond the end: the distance is to the end point, sqrt(0.25^2 + 0.375^2)
      // - 0.25 = 0.2007, not the radial 0.375 - 0.25 of an unclamped (infinite) capsule.
      {at(0.75, 0.0, 0.375), 0.2, false, "cap region, 7e-4 short"},
      {at(0.75, 0.0, 0.375), 0.2015, true, "cap region, 8e-4 inside"},
      {at(0.0, 0.0, 0.75), 0.5, true, "above the middle, touching"},
      {at(3.0, 0.0, 0.0), 1.0, false, "far along the axis"},
  };
  expect_lanes(ps, [&](const SphereBatch& s, size_t) { return sphere_vs_capsule(s, cap); });
  expect_lanes(ps, [&](const SphereBatch& s, size_t) { return sphere_vs_capsule(s, lanes(cap)); });
}

TEST(PrimitiveCapsule, TiltedAxisRegionsWithMargin) {
  const Eigen::Vector3d c(0.7, -0.1, 0.3), a = Eigen::Vector3d(-3, 1, 2).normalized();
  const double h = 0.25, r = 0.08;
  const AxisObstacle cap = axis_obstacle(c, a, h, r);
  const std::vector<Probe> ps = capsule_probes(c, a, h, r);
  expect_lanes(ps, [&](const SphereBatch& s, size_t) { return sphere_vs_capsule(s, cap); });
  expect_lanes(ps, [&](const SphereBatch& s, size_t) { return sphere_vs_capsule(s, lanes(cap)); });
}

TEST(PrimitiveCapsule, PerLaneCapsules) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Probe> ps;
  std::vector<AxisObstacle> obs;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d c(u(rng), u(rng), u(rng));
    const Eigen::Vector3d a = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const double h = 0.15 + 0.1 * k, r = 0.05 + 0.04 * k;
    for (const Probe& p : capsule_probes(c, a, h, r)) {
      ps.push_back(p);
      obs.push_back(axis_obstacle(c, a, h, r));
    }
  }
  expect_lanes(ps, [&](const SphereBatch& s, size_t first) {
    return sphere_vs_capsule(s, per_lane(obs, first));
  });
}

// ---------------------------------------------------------------------------------------------
// Trigonometry.

TEST(TrigSincos, MatchesStdOnHundredThousandValues) {
  constexpr int kCount = 100000;
  const double span = 4 * kPi;
  std::vector<float> xs;
  xs.reserve(kCount + 64);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-span, span);
  // Evenly spaced, then random, then the quadrant boundaries k*pi/4 and their neighbours.
  for (int i = 0; i < kCount / 2; ++i)
    xs.push_back(static_cast<float>(-span + 2 * span * i / (kCount / 2 - 1)));
  while (static_cast<int>(xs.size()) < kCount) xs.push_back(static_cast<float>(u(rng)));
  for (int k = -16; k <= 16; ++k) {
    const float b = static_cast<float>(k * kPi / 4);
    xs.push_back(b);
    xs.push_back(std::nextafter(b, 1e9f));
    xs.push_back(std::nextafter(b, -1e9f));
  }
  xs.push_back(0.0f);
  xs.push_back(-0.0f);
  while (xs.size() % kLanes) xs.push_back(1.0f);

  double max_sin = 0, max_cos = 0;
  float worst_sin = 0, worst_cos = 0;
  alignas(64) float s[kLanes], c[kLanes];
  for (size_t i = 0; i < xs.size(); i += kLanes) {
    const simd::SinCos sc = simd::sincos(Vf::load(&xs[i]));
    sc.sin.store(s);
    sc.cos.store(c);
    for (int l = 0; l < kLanes; ++l) {
      const double x = xs[i + l];
      const double es = std::abs(s[l] - std::sin(x)), ec = std::abs(c[l] - std::cos(x));
      if (es > max_sin) {
        max_sin = es;
        worst_sin = xs[i + l];
      }
      if (ec > max_cos) {
        max_cos = ec;
        worst_cos = xs[i + l];
      }
    }
  }
  EXPECT_LT(max_sin, 5e-7) << "worst at x = " << worst_sin;
  EXPECT_LT(max_cos, 5e-7) << "worst at x = " << worst_cos;
}

TEST(TrigSincos, SignsAndSwapsPerQuadrantLaneByLane) {
  // One lane per octant point: catches a wrong quadrant bit or a sine/cosine swap.
  std::vector<float> xs;
  for (int k = -8; k < 8; ++k) xs.push_back(static_cast<float>((k + 0.5) * kPi / 4));
  for (size_t first = 0; first < xs.size(); first += kLanes) {
    std::vector<float> lanes;
    for (int l = 0; l < kLanes; ++l) lanes.push_back(xs[(first + l) % xs.size()]);
    const simd::SinCos sc = simd::sincos(lane_values(lanes));
    alignas(64) float s[kLanes], c[kLanes];
    sc.sin.store(s);
    sc.cos.store(c);
    for (int l = 0; l < kLanes; ++l) {
      EXPECT_NEAR(s[l], std::sin(static_cast<double>(lanes[l])), 5e-7) << "x = " << lanes[l];
      EXPECT_NEAR(c[l], std::cos(static_cast<double>(lanes[l])), 5e-7) << "x = " << lanes[l];
    }
  }
}

}  // namespace
}  // namespace armada::collision
