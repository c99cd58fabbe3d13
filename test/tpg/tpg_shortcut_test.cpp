// TPG shortcutting: it removes what a straight line at the velocity limit can, never raises the
// makespan, and refuses a shortcut that would cross another arm the graph does not keep away.
#include <gtest/gtest.h>

#include "armada/collision/simd_checker.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/tpg/build.hpp"
#include "armada/tpg/tpg_shortcut.hpp"
#include "support/scene_helpers.hpp"
#include "support/tpg_checks.hpp"

namespace armada {
namespace {

const std::vector<double> kAway = {1.5, -0.5, 0, -2.0, 0, 1.5, 0};
const std::vector<double> kMiddle = {0, 0.4, 0, -2.2, 0, 1.5, 0};

std::vector<double> both(const Scene& scene, const std::vector<double>& a,
                         const std::vector<double>& b) {
  std::vector<double> q(scene.dof());
  return with_robot(scene, with_robot(scene, q, 0, a), 1, b);
}

// panda0 steps out toward the middle and back (a detour: no need for it), panda1 stays away.
TEST(TpgShortcut, RemovesADetour) {
  const Scene scene = load_scene("panda_two");
  SimdChecker simd(scene);
  test::ReferenceChecker ref(scene);
  std::vector<double> half(7);
  for (int j = 0; j < 7; ++j) half[j] = kAway[j] + 0.05 * (kMiddle[j] - kAway[j]);
  Trajectory t;
  t.dt = 0.1;
  t.points = {both(scene, kAway, kAway), both(scene, half, kAway), both(scene, kAway, kAway)};
  // panda1 moves a little so that its start and end differ from panda0's stretch.
  TpgBuildOutcome b = build_tpg({&simd}, t, {});
  ASSERT_EQ(b.status, TpgBuildStatus::kSuccess) << b.message;
  ASSERT_EQ(b.graph.node_count(0), 3);
  TpgShortcutOptions o;
  o.time_budget = 1e9;
  o.max_attempts = 200;
  const TpgShortcutStats s = shortcut_tpg(simd, b.graph, o);
  EXPECT_GE(s.accepted, 1u);
  EXPECT_NEAR(s.makespan_before, 0.2, 1e-9);
  EXPECT_NEAR(s.makespan_after, 0.1, 1e-9);
  EXPECT_EQ(b.graph.node_count(0), 2);
  EXPECT_EQ(b.graph.nodes[0].front(), kAway);
  EXPECT_EQ(b.graph.nodes[0].back(), kAway);
  expect_invariant(ref, b.graph);
}

// panda0 goes around the middle while panda1 sits in it for the whole plan: the straight line
// through the middle would meet panda1, which the graph cannot order (it never leaves).
TEST(TpgShortcut, RefusesALineThroughAnArmThatStays) {
  const Scene scene = load_scene("panda_two");
  SimdChecker simd(scene);
  test::ReferenceChecker ref(scene);
  // Around: turned away, up and over, to the mirrored turn.
  const std::vector<double> up = {0, -1.2, 0, -2.6, 0, 1.5, 0};
  std::vector<double> other = kAway;
  other[0] = -1.5;
  std::vector<std::vector<double>> path0;
  for (const auto& [from, to] : {std::pair{kAway, up}, std::pair{up, other}})
    for (int s = 0; s < 15; ++s) {
      std::vector<double> q(7);
      for (int j = 0; j < 7; ++j) q[j] = from[j] + s / 15.0 * (to[j] - from[j]);
      path0.push_back(q);
    }
  path0.push_back(other);
  Trajectory t;
  t.dt = 0.1;
  for (const auto& q : path0) t.points.push_back(both(scene, q, kMiddle));
  if (!trajectory_valid(simd, t)) GTEST_SKIP() << "premise: the way around is free";
  std::vector<double> straight_mid(7);
  for (int j = 0; j < 7; ++j) straight_mid[j] = (kAway[j] + other[j]) / 2;
  ASSERT_FALSE(simd.valid(both(scene, straight_mid, kMiddle))) << "premise: the line meets it";
  TpgBuildOutcome b = build_tpg({&simd}, t, {});
  ASSERT_EQ(b.status, TpgBuildStatus::kSuccess) << b.message;
  TpgShortcutOptions o;
  o.time_budget = 1e9;
  o.max_attempts = 500;
  const TpgShortcutStats s = shortcut_tpg(simd, b.graph, o);
  EXPECT_LE(s.makespan_after, s.makespan_before + 1e-9);
  expect_invariant(ref, b.graph);
  // Whatever it shortened, panda0 still never passes through the middle.
  for (const auto& q : b.graph.nodes[0]) EXPECT_TRUE(simd.valid(both(scene, q, kMiddle)));
}

}  // namespace
}  // namespace armada
