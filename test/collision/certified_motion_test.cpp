// Certified motion checks (checker.hpp): collisions between the states a discrete check visits
// are caught, free motions close to an obstacle are still accepted (the parts are refined), and
// whatever a backend certifies is free at every state a dense reference check visits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "armada/baseline/fcl_checker.hpp"
#include "armada/collision/simd_checker.hpp"
#include "armada/scene/scene_loader.hpp"
#include "support/reference_checker.hpp"
#include "support/scene_helpers.hpp"

namespace armada {
namespace {

std::vector<double> lerp(const std::vector<double>& a, const std::vector<double>& b, double t) {
  std::vector<double> q(a.size());
  for (size_t j = 0; j < a.size(); ++j) q[j] = a[j] + t * (b[j] - a[j]);
  return q;
}

// The smallest reference clearance at `points` evenly spaced states of a -> b, ends included.
double dense_clearance(test::ReferenceChecker& ref, const std::vector<double>& a,
                       const std::vector<double>& b, int points) {
  double c = INFINITY;
  for (int k = 0; k <= points; ++k)
    c = std::min(c, ref.signed_clearance(lerp(a, b, static_cast<double>(k) / points).data()));
  return c;
}

// One Panda turning its first joint by 0.4 rad; a small ball just outside the sphere that
// reaches furthest from that axis, at the middle of the turn, `gap` metres from its surface
// (negative: overlapping). Neither end state is near the ball.
struct Turn {
  Scene scene;
  std::vector<double> a, b;
};
Turn turn_past_ball(double gap) {
  const Scene shipped = load_scene("panda_single");
  Turn t{Scene("turn", {shipped.robots()[0]}, {}, {}), {}, {}};
  t.a = {0.0, 0.3, 0.0, -1.2, 0.0, 1.8, 0.8};
  t.b = t.a;
  t.b[0] += 0.4;
  test::ReferenceChecker ref(t.scene);
  Eigen::Vector4d far = Eigen::Vector4d::Zero();
  for (const auto& s : ref.robot_spheres(0, lerp(t.a, t.b, 0.5).data()))
    if (std::hypot(s.x(), s.y()) + s.w() > std::hypot(far.x(), far.y()) + far.w()) far = s;
  const Eigen::Vector3d out = Eigen::Vector3d(far.x(), far.y(), 0).normalized();
  const double r = 0.003;
  const Eigen::Vector3d centre = far.head<3>() + (far.w() + gap + r) * out;
  t.scene.add_obstacle(sphere_obstacle("ball", centre, r));
  return t;
}

class CertifiedMotion : public ::testing::TestWithParam<std::string> {};

TEST_P(CertifiedMotion, CatchesACollisionBetweenTheDiscreteStates) {
  Turn t = turn_past_ball(-0.001);
  test::ReferenceChecker ref(t.scene);
  ASSERT_GT(ref.signed_clearance(t.a.data()), 0);
  ASSERT_GT(ref.signed_clearance(t.b.data()), 0);
  ASSERT_LT(dense_clearance(ref, t.a, t.b, 400), 0);
  auto c = make_backend(GetParam(), t.scene);
  c->set_discrete(true);
  c->set_resolution(0.4);  // one state: b
  EXPECT_TRUE(c->motion_valid(t.a, t.b)) << "the discrete check cannot see the ball";
  c->set_discrete(false);
  EXPECT_FALSE(c->motion_valid(t.a, t.b));
  EXPECT_FALSE(c->robot_motion_valid(0, t.a.data(), t.b.data()));
  // The checker is exact again afterwards.
  EXPECT_TRUE(c->valid(t.b)) << "margins left on";
  EXPECT_TRUE(c->valid_batch(t.b.data(), 1)) << "margins left on";
}

TEST_P(CertifiedMotion, AcceptsAFreeMotionThatPassesCloserThanTheFirstMargins) {
  Turn t = turn_past_ball(0.002);
  test::ReferenceChecker ref(t.scene);
  ASSERT_GT(dense_clearance(ref, t.a, t.b, 400), 0.0015);
  auto c = make_backend(GetParam(), t.scene);
  EXPECT_TRUE(c->motion_valid(t.a, t.b));
  EXPECT_TRUE(c->robot_motion_valid(0, t.a.data(), t.b.data()));
  // Coarse parts alone would have refused it: with a 0.1 m sweep step the first margins are
  // 5 cm, and a motion that passes 2 mm from the ball needs finer parts.
  c->set_sweep_step(0.1);
  EXPECT_TRUE(c->motion_valid(t.a, t.b));
}

TEST_P(CertifiedMotion, RefusesAMotionThatComesWithinTheFinestMargin) {
  Turn t = turn_past_ball(0.3 * CollisionChecker::kFinestMargin);
  auto c = make_backend(GetParam(), t.scene);
  EXPECT_FALSE(c->motion_valid(t.a, t.b));
  Turn wide = turn_past_ball(30 * CollisionChecker::kFinestMargin);
  auto w = make_backend(GetParam(), wide.scene);
  EXPECT_TRUE(w->motion_valid(wide.a, wide.b));
}

TEST_P(CertifiedMotion, AMotionThatDoesNotMoveIsItsOneState) {
  Turn t = turn_past_ball(-0.001);
  auto c = make_backend(GetParam(), t.scene);
  EXPECT_TRUE(c->motion_valid(t.a, t.a));
  const auto mid = lerp(t.a, t.b, 0.5);
  EXPECT_FALSE(c->motion_valid(mid, mid));
}

TEST_P(CertifiedMotion, PairsAlongAMotionSeeWhatTheirStatesMiss) {
  // Two Pandas; robot 1 swings its shoulder through where robot 0's hand reaches, with both
  // ends clear: the pair collides between the states.
  const Scene scene = load_scene("panda_two");
  test::ReferenceChecker ref(scene);
  auto c = make_backend(GetParam(), scene);
  std::mt19937_64 rng(21);
  int found = 0, certified_free = 0;
  for (int trial = 0; trial < 4000 && found < 3; ++trial) {
    std::vector<double> a, b;
    for (const auto& r : scene.robots()) {
      const auto qa = random_robot_config(*r.model, rng);
      auto qb = qa;
      for (double& x : qb) x += std::uniform_real_distribution<double>(-0.4, 0.4)(rng);
      a.insert(a.end(), qa.begin(), qa.end());
      b.insert(b.end(), qb.begin(), qb.end());
    }
    const std::vector<RobotPair> pair{{0, 1}};
    if (ref.query_clearance(a.data(), {}, pair) <= 0.005 ||
        ref.query_clearance(b.data(), {}, pair) <= 0.005)
      continue;
    double along = INFINITY;
    for (int k = 0; k <= 200; ++k)
      along = std::min(along, ref.query_clearance(lerp(a, b, k / 200.0).data(), {}, pair));
    c->set_discrete(true);
    c->set_resolution(10);  // b only
    EXPECT_EQ(c->colliding_pairs_along(a.data(), b.data(), pair)[0], 0);
    c->set_discrete(false);
    const bool hit = c->colliding_pairs_along(a.data(), b.data(), pair)[0] != 0;
    if (along < 0) {
      ++found;
      EXPECT_TRUE(hit) << "trial " << trial;
    } else if (!hit) {
      ++certified_free;
    }
  }
  EXPECT_EQ(found, 3) << "no motion colliding only between its ends";
  EXPECT_GT(certified_free, 0);
}

INSTANTIATE_TEST_SUITE_P(Backends, CertifiedMotion, ::testing::Values("simd", "fcl", "reference"),
                         [](const auto& info) { return info.param; });

// Short random motions from valid states, as a planner asks them, on every shipped scene: what
// either backend certifies is free at 64 states along it by the double-precision reference,
// and the backends agree on nearly all.
class CertifiedScenes : public ::testing::TestWithParam<std::string> {};

TEST_P(CertifiedScenes, WhatIsCertifiedIsFreeAllAlong) {
  const Scene scene = load_scene(GetParam());
  test::ReferenceChecker ref(scene);
  SimdChecker simd(scene);
  FclChecker fcl(scene);
  fcl.set_rake_lanes(simd.lanes());
  std::mt19937_64 rng(5);
  int certified = 0, disagree = 0, motions = 0;
  double worst = INFINITY;
  while (motions < 100) {
    std::vector<double> a, b;
    for (const auto& r : scene.robots()) {
      const auto qa = random_robot_config(*r.model, rng);
      auto qb = qa;
      for (size_t j = 0; j < qa.size(); ++j) {
        const auto& jl = r.model->joints[j];
        qb[j] = std::clamp(qa[j] + std::uniform_real_distribution<double>(-0.5, 0.5)(rng),
                           jl.lower, jl.upper);
      }
      a.insert(a.end(), qa.begin(), qa.end());
      b.insert(b.end(), qb.begin(), qb.end());
    }
    if (!simd.valid(a)) continue;
    ++motions;
    const bool ours = simd.motion_valid(a, b), theirs = fcl.motion_valid(a, b);
    disagree += ours != theirs;
    if (ours || theirs) {
      ++certified;
      worst = std::min(worst, dense_clearance(ref, a, b, 64));
    }
  }
  EXPECT_GT(certified, 10);
  EXPECT_GE(worst, -1e-6) << "a certified motion passes through collision";
  EXPECT_LE(disagree, 3);
}

INSTANTIATE_TEST_SUITE_P(Shipped, CertifiedScenes,
                         ::testing::Values("panda_two", "panda_two_rod", "panda_four",
                                           "panda_four_bins", "panda_single"));

}  // namespace
}  // namespace armada
