// groups_collide (every state of one robot's group against every state of another's) and
// stretches_collide (whole polylines, certified): the SIMD kernel, FCL and the reference agree,
// and a certified "free" holds at dense samples between the states.
#include <gtest/gtest.h>

#include <random>

#include "armada/baseline/fcl_checker.hpp"
#include "armada/collision/simd_checker.hpp"
#include "armada/scene/scene_loader.hpp"
#include "support/reference_checker.hpp"
#include "support/scene_helpers.hpp"

namespace armada {
namespace {

// A panda_two arm turned away from the middle of the cell.
const std::vector<double> kTurned = {1.5, -0.5, 0, -2.0, 0, 1.5, 0};
// Reaching into the middle (two of them collide).
const std::vector<double> kMiddle = {0, 0.4, 0, -2.2, 0, 1.5, 0};

// Configurations near `centre`, `count` of them, up to `spread` rad per joint away.
std::vector<double> group_near(const std::vector<double>& centre, int count, double spread,
                               std::mt19937_64& rng) {
  std::uniform_real_distribution<double> d(-spread, spread);
  std::vector<double> out;
  for (int k = 0; k < count; ++k)
    for (double v : centre) out.push_back(v + d(rng));
  return out;
}

// The smallest reference clearance of robot pair (0, 1) over every pair of the groups.
double group_clearance(test::ReferenceChecker& ref, const std::vector<double>& qa,
                       const std::vector<double>& qb) {
  const Scene& scene = ref.scene();
  const int da = scene.robots()[0].model->dof(), db = scene.robots()[1].model->dof();
  std::vector<double> q(scene.dof());
  double worst = INFINITY;
  for (std::size_t x = 0; x < qa.size() / da; ++x)
    for (std::size_t y = 0; y < qb.size() / db; ++y) {
      std::copy(qa.begin() + x * da, qa.begin() + (x + 1) * da, q.begin());
      std::copy(qb.begin() + y * db, qb.begin() + (y + 1) * db, q.begin() + scene.robots()[1].offset);
      worst = std::min(worst, ref.query_clearance(q.data(), {}, {{0, 1}}));
    }
  return worst;
}

TEST(GroupQueries, BackendsAgreeAwayFromContact) {
  const Scene scene = load_scene("panda_two");
  SimdChecker simd(scene);
  FclChecker fcl(scene);
  test::ReferenceChecker ref(scene);
  std::mt19937_64 rng(3);
  int hits = 0, misses = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int na = 1 + trial % 23, nb = 1 + (trial * 7) % 19;  // across and within lane counts
    // Half the trials with panda1 turned away from panda0's reach: groups that mostly miss.
    const auto qa = group_near(kMiddle, na, 0.4, rng);
    const auto qb = group_near(trial % 2 ? kMiddle : kTurned, nb, 0.4, rng);
    const double c = group_clearance(ref, qa, qb);
    if (std::abs(c) < 1e-4) continue;  // too near contact for single precision to agree
    const bool expected = c <= 0;
    (expected ? hits : misses)++;
    EXPECT_EQ(simd.groups_collide(0, qa.data(), na, 1, qb.data(), nb), expected) << trial;
    EXPECT_EQ(simd.groups_collide(1, qb.data(), nb, 0, qa.data(), na), expected) << trial;
    EXPECT_EQ(fcl.groups_collide(0, qa.data(), na, 1, qb.data(), nb), expected) << trial;
    EXPECT_EQ(ref.groups_collide(0, qa.data(), na, 1, qb.data(), nb), expected) << trial;
  }
  EXPECT_GT(hits, 30);
  EXPECT_GT(misses, 30);
  EXPECT_FALSE(simd.groups_collide(0, kReach.data(), 1, 0, kReach.data(), 1));  // a == b
}

TEST(GroupQueries, DisabledPairsNeverCollide) {
  Scene scene = load_scene("panda_two");
  scene.set_robot_pair_enabled(0, 1, false);
  SimdChecker simd(scene);
  FclChecker fcl(scene);
  EXPECT_FALSE(simd.groups_collide(0, kReach.data(), 1, 1, kReach.data(), 1));
  EXPECT_FALSE(fcl.groups_collide(0, kReach.data(), 1, 1, kReach.data(), 1));
  EXPECT_FALSE(simd.stretches_collide(0, kReach.data(), 1, 1, kReach.data(), 1));
}

// Certified: "free" means free at every pair of states on the two polylines (checked at 12 x 12
// points per pair of lines), and a stretch pair whose vertices collide is never free.
TEST(GroupQueries, CertifiedStretchesAreFreeBetweenTheirStates) {
  const Scene scene = load_scene("panda_two");
  SimdChecker simd(scene);
  FclChecker fcl(scene);
  test::ReferenceChecker ref(scene);
  std::mt19937_64 rng(9);
  int free = 0, collide = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const int na = 2 + trial % 3, nb = 1 + trial % 4;
    const auto qa = group_near(kMiddle, na, 0.3, rng);
    const auto qb = group_near(trial % 2 ? kMiddle : kTurned, nb, 0.3, rng);
    for (CollisionChecker* c : {static_cast<CollisionChecker*>(&simd),
                                static_cast<CollisionChecker*>(&fcl)}) {
      const bool hit = c->stretches_collide(0, qa.data(), na, 1, qb.data(), nb);
      (hit ? collide : free)++;
      if (hit) continue;
      // Dense samples along both polylines.
      std::vector<double> da, db;
      const int dof = 7;
      const auto densify = [&](const std::vector<double>& q, int n, std::vector<double>& out) {
        if (n == 1) {
          out = q;
          return;
        }
        for (int l = 0; l + 1 < n; ++l)
          for (int s = 0; s <= 11; ++s)
            for (int j = 0; j < dof; ++j)
              out.push_back(q[l * dof + j] + s / 11.0 * (q[(l + 1) * dof + j] - q[l * dof + j]));
      };
      densify(qa, na, da);
      densify(qb, nb, db);
      EXPECT_GE(group_clearance(ref, da, db), -1e-6) << c->backend_name() << " trial " << trial;
    }
    if (group_clearance(ref, qa, qb) < -1e-4) {
      EXPECT_TRUE(simd.stretches_collide(0, qa.data(), na, 1, qb.data(), nb));
      EXPECT_TRUE(fcl.stretches_collide(0, qa.data(), na, 1, qb.data(), nb));
    }
  }
  EXPECT_GT(free, 20);
  EXPECT_GT(collide, 20);
}

TEST(GroupQueries, DiscreteStretchesCheckOnlyTheirStates) {
  const Scene scene = load_scene("panda_two");
  SimdChecker simd(scene);
  simd.set_discrete(true);
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 50; ++trial) {
    const auto qa = group_near(kReach, 3, 0.5, rng);
    const auto qb = group_near(kReach, 2, 0.5, rng);
    EXPECT_EQ(simd.stretches_collide(0, qa.data(), 3, 1, qb.data(), 2),
              simd.groups_collide(0, qa.data(), 3, 1, qb.data(), 2));
  }
}

}  // namespace
}  // namespace armada
