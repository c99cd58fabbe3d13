// Shortcuts take the short way round on continuous joints: a Gen3 trajectory that turns joint 1
// the long way, 6 rad from -3.0 to 3.0, becomes the 0.28 rad turn through -pi, and what comes
// after the shortcut moves by the same whole turn (the same poses), so the trajectory stays
// continuous and every consumer's straight-line interpolation follows it.
#include <gtest/gtest.h>

#include <cmath>

#include "armada/baseline/fcl_checker.hpp"
#include "armada/collision/simd_checker.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/shortcut/shortcut_strategies.hpp"
#include "armada/shortcut/shortcutter.hpp"

namespace armada {
namespace {

// gen3_0's joint 1 from -3.0 up through 0 to 3.0 at 1 rad/s (dt 0.1 s), then joint 2 from 0 to
// 0.5; everything else at 0.
Trajectory long_way_round(const Scene& scene) {
  Trajectory t;
  t.dt = 0.1;
  std::vector<double> q(scene.dof(), 0.0);
  for (int k = 0; k <= 60; ++k) {
    q[0] = -3.0 + 0.1 * k;
    t.points.push_back(q);
  }
  for (int k = 1; k <= 5; ++k) {
    q[1] = 0.1 * k;
    t.points.push_back(q);
  }
  return t;
}

TEST(ContinuousShortcuts, EachStrategyTurnsTheShortWayAndTheTailFollows) {
  const Scene scene = load_scene("gen3_three");
  SimdChecker simd(scene);
  FclChecker fcl(scene);
  const Trajectory input = long_way_round(scene);
  ASSERT_TRUE(trajectory_valid(simd, input));
  for (int strategy = 0; strategy < 3; ++strategy) {
    SCOPED_TRACE(strategy);
    WorkingTrajectory w(scene, input, 1.0);
    // From sample 0 (-3.0) to sample 60 (3.0): 0.28 rad the short way.
    const bool applied = strategy == 0   ? try_composite(simd, w, 0, 60)
                         : strategy == 1 ? try_prioritized(simd, w, 0, 0, 60)
                                         : try_path(simd, w, 0, 0, 60);
    ASSERT_TRUE(applied);
    const Trajectory out = w.to_trajectory();
    for (std::size_t k = 1; k < out.points.size(); ++k)
      EXPECT_LT(std::abs(out.points[k][0] - out.points[k - 1][0]), 0.1 + 1e-9) << k;
    const auto& last = out.points.back();
    EXPECT_NEAR(last[0], 3.0 - 2 * M_PI, 1e-9);  // the goal, a turn round
    EXPECT_NEAR(last[1], 0.5, 1e-12);
    EXPECT_TRUE(trajectory_valid(fcl, out));
    if (strategy == 2) continue;  // path keeps b - a steps and then retimes
    EXPECT_LE(out.points.size(), 3u + 5u + 1u);
  }
}

TEST(ContinuousShortcuts, DtsReachesTheShortWayLowerBound) {
  const Scene scene = load_scene("gen3_three");
  SimdChecker simd(scene);
  FclChecker fcl(scene);
  const Trajectory input = long_way_round(scene);
  ShortcutOptions options;
  options.time_budget = 30;  // ends at the lower bound long before
  const ShortcutOutcome r = shortcut_trajectory(simd, input, options);
  ASSERT_EQ(r.status, ShortcutStatus::kSuccess) << r.message;
  // The short way: 0.28 rad on joint 1 and 0.5 rad on joint 2, an L1 step of 0.1 rad: 8 steps
  // (the long way, 6.5 rad, took 65).
  EXPECT_NEAR(r.trajectory.makespan(), 0.8, 1e-9);
  EXPECT_NEAR(std::remainder(r.trajectory.points.back()[0] - 3.0, 2 * M_PI), 0, 1e-9);
  EXPECT_TRUE(trajectory_valid(fcl, r.trajectory));
}

}  // namespace
}  // namespace armada
