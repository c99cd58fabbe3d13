// convex_overlap (attachments against obstacles and each other) against FCL's signed distance
// in double, for every pair of shape kinds. Pairs are placed at a chosen distance from contact,
// from 2 mm apart to 2 mm overlapping, in random orientations, eight different pairs per call
// (one per lane). The test must call every overlapping pair a contact (it is conservative)
// and pairs further apart than its slack free (it is tight; see the bound below).
#include "armada/collision/convex.hpp"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "armada/baseline/fcl_geometry.hpp"
#include "armada/collision/simd_checker.hpp"
#include "armada/scene/scene.hpp"

namespace armada::collision {
namespace {

using simd::kLanes;

// Float rounding of poses and sizes: distances within this of a boundary may go either way.
constexpr double kFloatTol = 2e-6;

struct ShapeCase {
  ShapeType type;
  Eigen::Vector3d half;  // box half extents; half[2] = half length for cylinders and capsules
  double r = 0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

std::shared_ptr<fcl::CollisionGeometryd> fcl_shape(const ShapeCase& c) {
  Shape s;
  s.type = c.type;
  s.size = 2 * c.half;
  s.radius = c.r;
  s.length = 2 * c.half[2];
  return fcl_geometry(s);
}

// Unsigned (FCL's signed distance runs EPA, which asserts on some of these pairs).
double fcl_distance(const ShapeCase& a, const ShapeCase& b) {
  const fcl::CollisionObjectd oa(fcl_shape(a), fcl::Transform3d(a.pose.matrix()));
  const fcl::CollisionObjectd ob(fcl_shape(b), fcl::Transform3d(b.pose.matrix()));
  fcl::DistanceRequestd request;
  request.distance_tolerance = 1e-10;
  fcl::DistanceResultd result;
  fcl::distance(&oa, &ob, request, result);
  return result.min_distance;
}

bool fcl_collide(const ShapeCase& a, const ShapeCase& b) {
  const fcl::CollisionObjectd oa(fcl_shape(a), fcl::Transform3d(a.pose.matrix()));
  const fcl::CollisionObjectd ob(fcl_shape(b), fcl::Transform3d(b.pose.matrix()));
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(&oa, &ob, request, result);
  return result.isCollision();
}

ShapeCase random_shape(ShapeType type, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  ShapeCase s;
  s.type = type;
  s.half.setZero();
  switch (type) {
    case ShapeType::kSphere:
      s.r = 0.01 + 0.2 * u(rng);
      break;
    case ShapeType::kBox:
      for (int i = 0; i < 3; ++i) s.half[i] = 0.005 + 0.3 * u(rng);
      break;
    case ShapeType::kCylinder:
    case ShapeType::kCapsule:
      // Half of them the shipped rods' size (r 1 cm, 30 cm long).
      if (u(rng) < 0.5) {
        s.r = 0.01;
        s.half[2] = 0.15;
      } else {
        s.r = 0.005 + 0.1 * u(rng);
        s.half[2] = 0.01 + 0.3 * u(rng);
      }
      break;
  }
  Eigen::Vector4d q;
  std::normal_distribution<double> n(0, 1);
  for (int i = 0; i < 4; ++i) q[i] = n(rng);
  s.pose.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  return s;
}

// Moves b along `dir` from a's centre to where FCL says the pair is `target` apart. Overlaps
// (target < 0) are the touching position moved back by |target|: the pair then overlaps,
// by at most |target|.
bool place_at(const ShapeCase& a, ShapeCase& b, const Eigen::Vector3d& dir, double target) {
  auto move = [&](double t) { b.pose.translation() = a.pose.translation() + t * dir; };
  double lo = 0, hi = 2.0;
  move(hi);
  if (fcl_collide(a, b)) return false;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    move(mid);
    (fcl_collide(a, b) ? lo : hi) = mid;
  }
  const double touch = hi;
  if (target < 0) {
    move(touch + target);
    return true;
  }
  lo = touch;
  hi = 2.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    move(mid);
    (fcl_distance(a, b) < target ? lo : hi) = mid;
  }
  move(0.5 * (lo + hi));
  return true;
}

// Lane l of `s` takes shape c.
void set_lane(ConvexLanes& s, int l, const ShapeCase& c, float (&buf)[20][kLanes]) {
  const Eigen::Matrix3d& r = c.pose.linear();
  for (int k = 0; k < 3; ++k) buf[k][l] = static_cast<float>(c.pose.translation()[k]);
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) buf[3 + 3 * i + k][l] = static_cast<float>(r(k, i));
  const bool axis = c.type == ShapeType::kCylinder || c.type == ShapeType::kCapsule;
  for (int i = 0; i < 3; ++i)
    buf[12 + i][l] = static_cast<float>(c.type == ShapeType::kBox ? c.half[i]
                                        : axis && i == 2          ? c.half[2]
                                                                  : 0.0);
  buf[15][l] = static_cast<float>(c.type == ShapeType::kCylinder ? c.r : 0.0);
  buf[16][l] = static_cast<float>(c.type == ShapeType::kCylinder ? 0.0 : c.r);
  s.axis_bits = c.type == ShapeType::kBox ? 7 : axis ? 4 : 0;
  s.has_disk = c.type == ShapeType::kCylinder;
  s.has_ball = c.type == ShapeType::kSphere || c.type == ShapeType::kCapsule;
}
void load_lanes(ConvexLanes& s, const float (&buf)[20][kLanes]) {
  for (int k = 0; k < 3; ++k) s.c[k] = Vf::load(buf[k]);
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) s.u[i][k] = Vf::load(buf[3 + 3 * i + k]);
  for (int i = 0; i < 3; ++i) s.e[i] = Vf::load(buf[12 + i]);
  s.disk = Vf::load(buf[15]);
  s.ball = Vf::load(buf[16]);
}

class ConvexOverlap : public ::testing::TestWithParam<std::pair<ShapeType, ShapeType>> {};

TEST_P(ConvexOverlap, ConservativeAndTightAgainstFcl) {
  const auto [ta, tb] = GetParam();
  std::mt19937_64 rng(static_cast<unsigned>(ta) * 31 + static_cast<unsigned>(tb) + 5);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> n(0, 1);
  const double slack = SimdChecker::kConvexSlack;
  int batches = 0, missed = 0, loose = 0, overlapping = 0, apart = 0;
  double worst_loose = 0;
  while (batches < 200) {
    ShapeCase as[kLanes], bs[kLanes];
    double targets[kLanes];
    bool ok = true;
    for (int l = 0; l < kLanes && ok; ++l) {
      as[l] = random_shape(ta, rng);
      bs[l] = random_shape(tb, rng);
      as[l].pose.translation() =
          Eigen::Vector3d(u(rng), u(rng), u(rng)) - Eigen::Vector3d(0.5, 0.5, 0);
      const Eigen::Vector3d dir = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
      // A quarter at the edges: just beyond the slack, just overlapping, within the slack
      // (either answer is right there); the rest spread over +-2 mm.
      const double pick = u(rng);
      targets[l] = pick < 0.1    ? slack + 10 * kFloatTol
                   : pick < 0.2  ? -10 * kFloatTol
                   : pick < 0.25 ? 0.5 * slack
                                 : (4 * u(rng) - 2) * 1e-3;
      ok = place_at(as[l], bs[l], dir, targets[l]);
      // FCL's collide() must agree on the side of contact, else the case is unusable.
      if (ok && std::abs(targets[l]) > 10 * kFloatTol)
        ok = fcl_collide(as[l], bs[l]) == (targets[l] < 0);
    }
    if (!ok) continue;
    ++batches;
    ConvexLanes a, b;
    float abuf[20][kLanes], bbuf[20][kLanes];
    for (int l = 0; l < kLanes; ++l) {
      set_lane(a, l, as[l], abuf);
      set_lane(b, l, bs[l], bbuf);
    }
    load_lanes(a, abuf);
    load_lanes(b, bbuf);
    const simd::LaneBits hit = convex_overlap(a, b, static_cast<float>(slack), simd::kAllLanes);
    for (int l = 0; l < kLanes; ++l) {
      const bool contact = (hit >> l) & 1;
      if (targets[l] < -kFloatTol) {
        ++overlapping;
        if (!contact) ++missed;
      } else if (targets[l] > slack + kFloatTol) {
        ++apart;
        if (contact) {
          ++loose;
          worst_loose = std::max(worst_loose, targets[l]);
        }
      }
    }
  }
  std::printf(
      "[convex] %s-%s: %d overlapping (%d called free), %d apart beyond the slack (%d "
      "called contact, worst %.3g m)\n",
      shape_name(ta), shape_name(tb), overlapping, missed, apart, loose, worst_loose);
  EXPECT_EQ(missed, 0) << "an overlapping pair was called free";
  // Tight: contact beyond the slack only where the search runs out of iterations, which in
  // 36,000 such pairs (600 batches per kind of pair) happened once, 0.07 mm apart.
  EXPECT_LE(loose * 200, apart) << "more than 0.5% of pairs apart beyond the slack called contact";
  EXPECT_LE(worst_loose, 2 * slack) << "a pair more than twice the slack apart called contact";
  EXPECT_GT(overlapping, 100);
  EXPECT_GT(apart, 100);
}

std::vector<std::pair<ShapeType, ShapeType>> all_pairs() {
  const ShapeType kinds[] = {ShapeType::kSphere, ShapeType::kBox, ShapeType::kCylinder,
                             ShapeType::kCapsule};
  std::vector<std::pair<ShapeType, ShapeType>> out;
  for (ShapeType a : kinds)
    for (ShapeType b : kinds) out.emplace_back(a, b);
  return out;
}

INSTANTIATE_TEST_SUITE_P(EveryShapePair, ConvexOverlap, ::testing::ValuesIn(all_pairs()),
                         [](const auto& info) {
                           return std::string(shape_name(info.param.first)) + "_" +
                                  shape_name(info.param.second);
                         });

}  // namespace
}  // namespace armada::collision
